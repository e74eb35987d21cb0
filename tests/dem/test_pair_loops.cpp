// The two forms of the pair loop (skipping the pairs that do not touch; evaluating every listed
// pair with SIMD selects) give the same forces and springs, and the SIMD form gives the same
// bits however the pairs are split between threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "ContactLaw.hpp"
#include "PairForce.hpp"

namespace rheodrum {
namespace {

constexpr double d = 3e-3, lz = 12 * d;

// Beads jittered about a loose cubic lattice (spacing 0.99 d, so most neighbours touch and
// others sit inside the skin), crossing the periodic face; random velocities and spins; springs
// random, some so long that the contact slides.
struct PairState {
  ParticleData pd;
  NeighbourList nl{d, 0.3 * d, lz};

  PairState() {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const int side = 6, layers = 12;
    pd.resize(static_cast<std::size_t>(side * side * layers));
    std::size_t n = 0;
    for (int a = 0; a < side; ++a)
      for (int b = 0; b < side; ++b)
        for (int c = 0; c < layers; ++c, ++n) {
          pd.position.set(n, Vec3{0.99 * d * a + 0.02 * d * u(rng), 0.99 * d * b + 0.02 * d * u(rng),
                                  std::fmod(d * c + 0.02 * d * u(rng) + lz, lz)});
          pd.velocity.set(n, Vec3{u(rng), u(rng), u(rng)});
          pd.angular_velocity.set(n, Vec3{300 * u(rng), 300 * u(rng), 300 * u(rng)});
        }
    nl.build(pd.position);
    for (auto& s : nl.springs()) s = Vec3{1e-4 * u(rng), 1e-4 * u(rng), 1e-4 * u(rng)};
  }
};

ContactLaw glass_law() {
  PairParameters p;
  p.kn = 4e5;
  p.cn = 2.0;
  p.kt = 1.1e5;
  p.ct = 0.5;
  p.mu = 0.3;
  return ContactLaw(p, true, 5e-6);
}

struct PairResult {
  PairForceBuffers out;
  std::vector<Vec3> springs;
};

template <class Loop>
PairResult run(const Loop& loop, const std::vector<std::int64_t>& bounds) {
  PairState s;
  PairResult r;
  r.out.force.resize(s.nl.pair_count());
  r.out.n_cross_ft.resize(s.nl.pair_count());
  for (std::size_t t = 0; t + 1 < bounds.size(); ++t) loop(s, r.out, bounds[t], bounds[t + 1]);
  r.springs = s.nl.springs();
  return r;
}

TEST(PairLoops, SimdAndSkippingLoopsAgree) {
  if (!cpu_has_simd_pair_loop()) GTEST_SKIP() << "this CPU has no AVX2/FMA: only the skipping loop runs here";
  const ContactLaw law = glass_law();
  const PairLoopInput in{0.5 * d, 0.05 * d};
  const auto n = static_cast<std::int64_t>(PairState().nl.pair_count());
  const PairResult skip = run(
      [&](PairState& s, PairForceBuffers& out, std::int64_t a, std::int64_t b) {
        pair_forces_skipping(s.pd, s.nl, law, in, a, b, out);
      },
      {0, n});
  const PairResult simd = run(
      [&](PairState& s, PairForceBuffers& out, std::int64_t a, std::int64_t b) {
        pair_forces_simd(s.pd, s.nl, law, in, a, b, out);
      },
      {0, n});

  const PairState s;
  int touching = 0, sliding = 0, sticking = 0;
  for (std::int64_t k = 0; k < n; ++k) {
    const Vec3 f = skip.out.force[k];
    const Vec3 b = pair_separation(ParticleArrays(s.pd), lz, s.nl.first()[k], s.nl.partner()[k]);
    if (!(dot(b, b) < d * d)) {  // not touching: exact zeros in both, history over
      EXPECT_EQ(norm(f), 0.0) << "pair " << k;
      EXPECT_EQ(norm(simd.out.force[k]), 0.0) << "pair " << k;
      EXPECT_EQ(norm(simd.springs[k]), 0.0) << "pair " << k;
      continue;
    }
    ++touching;
    const double scale = norm(f) + 1e-12;  // a separating contact may carry no force
    EXPECT_LT(norm(simd.out.force[k] - f), 1e-12 * scale) << "pair " << k;
    EXPECT_LT(norm(simd.out.n_cross_ft[k] - skip.out.n_cross_ft[k]), 1e-12 * scale) << "pair " << k;
    EXPECT_LT(norm(simd.springs[k] - skip.springs[k]), 1e-12 * norm(skip.springs[k]) + 1e-20) << "pair " << k;
    // Both branches of the Coulomb law must be exercised: |f_t| = |n × f_t| against μ f_n.
    const double fn = dot(f, (1.0 / norm(b)) * b), ft = norm(skip.out.n_cross_ft[k]);
    const double cone = law.parameters().mu * fn;
    sliding += fn > 0 && ft > (1 - 1e-9) * cone;
    sticking += fn > 0 && ft < 0.99 * cone;
  }
  EXPECT_GT(touching, n / 4) << "the state should hold many contacts";
  EXPECT_GT(sliding, touching / 10) << "the state should hold sliding contacts";
  EXPECT_GT(sticking, touching / 10) << "the state should hold sticking contacts";
}

TEST(PairLoops, SimdLoopGivesTheSameBitsForAnySplitBetweenThreads) {
  if (!cpu_has_simd_pair_loop()) GTEST_SKIP() << "this CPU has no AVX2/FMA";
  const ContactLaw law = glass_law();
  const PairLoopInput in{0.5 * d, 0.05 * d};
  const auto n = static_cast<std::int64_t>(PairState().nl.pair_count());
  const auto loop = [&](PairState& s, PairForceBuffers& out, std::int64_t a, std::int64_t b) {
    pair_forces_simd(s.pd, s.nl, law, in, a, b, out);
  };
  const PairResult whole = run(loop, {0, n});
  const auto same = [](const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    return std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
  };
  for (std::int64_t cut = 1; cut < n; cut += 11) {
    const PairResult split = run(loop, {0, cut, std::min(cut + 27, n), n});
    ASSERT_TRUE(same(split.out.force, whole.out.force)) << "threads split at pair " << cut;
    ASSERT_TRUE(same(split.out.n_cross_ft, whole.out.n_cross_ft)) << "threads split at pair " << cut;
    ASSERT_TRUE(same(split.springs, whole.springs)) << "threads split at pair " << cut;
  }
}

}  // namespace
}  // namespace rheodrum

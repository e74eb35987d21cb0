// The two forms of the pair loop (skipping the pairs that do not touch; packing the contacts
// and evaluating them with SIMD) give the same forces and springs, the SIMD form gives the same
// bits however the chunks are split between threads, and the chunks let both members of every
// pair receive its force without two chunks of one colour writing the same particle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <thread>

#include "ContactLaw.hpp"
#include "PairForce.hpp"
#include "TestSupport.hpp"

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

using test::same_bits;

// Each listed pair's force and torque (zeros where it does not touch), and the springs after.
struct PairResult {
  std::vector<Vec3> force, torque, springs;
  std::uint32_t pair_before = 0;
};

// Runs loop over particle ranges bounds[t] .. bounds[t+1], as threads would.
template <class Loop>
PairResult run(const Loop& loop, const std::vector<std::size_t>& bounds) {
  PairState s;
  PairForceBuffers out;
  out.prepare(s.nl, s.pd.size(), bounds.size() - 1);
  for (std::size_t t = 0; t + 1 < bounds.size(); ++t) loop(s, out, bounds[t], bounds[t + 1], t);
  PairResult r;
  r.force.assign(s.nl.pair_count(), Vec3{});
  r.torque.assign(s.nl.pair_count(), Vec3{});
  std::size_t contacts = 0;
  for (std::size_t c = 0; c < s.nl.chunk_count(); ++c)
    out.for_contacts_of(c, [&](std::uint32_t m) {
      if (contacts > 0) {
        EXPECT_LT(r.pair_before, out.pair[m]) << "contacts in pair order";
      }
      r.pair_before = out.pair[m];
      ++contacts;
      r.force[out.pair[m]] = out.force[m];
      r.torque[out.pair[m]] = out.torque[m];
    });
  r.springs = s.nl.springs();
  return r;
}

TEST(PairLoops, SimdAndSkippingLoopsAgree) {
  if (!cpu_has_simd()) GTEST_SKIP() << "this CPU is not x86-64-v3: only the skipping loop runs here";
  const ContactLaw law = glass_law();
  const PairLoopInput in{0.5 * d, 0.05 * d};
  const auto n = static_cast<std::int64_t>(PairState().nl.pair_count());
  const std::size_t particles = PairState().pd.size();
  const PairResult skip = run(
      [&](PairState& s, PairForceBuffers& out, std::size_t a, std::size_t b, std::size_t t) {
        pair_forces_skipping(s.pd, s.nl, law, in, a, b, t, out);
      },
      {0, particles});
  const PairResult simd = run(
      [&](PairState& s, PairForceBuffers& out, std::size_t a, std::size_t b, std::size_t t) {
        pair_forces_simd(s.pd, s.nl, law, in, a, b, t, out);
      },
      {0, particles});

  const PairState s;
  int touching = 0, sliding = 0, sticking = 0;
  for (std::int64_t k = 0; k < n; ++k) {
    const Vec3 f = skip.force[k];
    const Vec3 b = pair_separation(ParticleArrays(s.pd), lz, s.nl.first()[k], s.nl.partner()[k]);
    if (!(dot(b, b) < d * d)) {  // not touching: exact zeros in both, history over
      EXPECT_EQ(norm(f), 0.0) << "pair " << k;
      EXPECT_EQ(norm(simd.force[k]), 0.0) << "pair " << k;
      EXPECT_EQ(norm(simd.springs[k]), 0.0) << "pair " << k;
      continue;
    }
    ++touching;
    const double scale = norm(f) + 1e-12;  // a separating contact may carry no force
    EXPECT_LT(norm(simd.force[k] - f), 1e-12 * scale) << "pair " << k;
    EXPECT_LT(norm(simd.torque[k] - skip.torque[k]), 1e-12 * scale * in.radius) << "pair " << k;
    EXPECT_LT(norm(simd.springs[k] - skip.springs[k]), 1e-12 * norm(skip.springs[k]) + 1e-20) << "pair " << k;
    // Both branches of the Coulomb law must be exercised: |f_t| = |torque| / radius against μ f_n.
    const double fn = dot(f, (1.0 / norm(b)) * b), ft = norm(skip.torque[k]) / in.radius;
    const double cone = law.parameters().mu * fn;
    sliding += fn > 0 && ft > (1 - 1e-9) * cone;
    sticking += fn > 0 && ft < 0.99 * cone;
  }
  EXPECT_GT(touching, n / 4) << "the state should hold many contacts";
  EXPECT_GT(sliding, touching / 10) << "the state should hold sliding contacts";
  EXPECT_GT(sticking, touching / 10) << "the state should hold sticking contacts";
}

TEST(PairLoops, SimdLoopGivesTheSameBitsForAnySplitBetweenThreads) {
  if (!cpu_has_simd()) GTEST_SKIP() << "this CPU is not x86-64-v3";
  const ContactLaw law = glass_law();
  const PairLoopInput in{0.5 * d, 0.05 * d};
  const std::size_t particles = PairState().pd.size();
  ASSERT_GE(PairState().nl.chunk_count(), 3u) << "the state should have several chunks";
  const auto loop = [&](PairState& s, PairForceBuffers& out, std::size_t a, std::size_t b, std::size_t t) {
    pair_forces_simd(s.pd, s.nl, law, in, a, b, t, out);
  };
  const PairResult whole = run(loop, {0, particles});
  for (std::size_t cut = 1; cut < particles; cut += 7) {  // through chunks and at their ends
    const PairResult split = run(loop, {0, cut, std::min(cut + 40, particles), particles});
    ASSERT_TRUE(same_bits(split.force, whole.force)) << "threads split at particle " << cut;
    ASSERT_TRUE(same_bits(split.torque, whole.torque)) << "threads split at particle " << cut;
    ASSERT_TRUE(same_bits(split.springs, whole.springs)) << "threads split at particle " << cut;
  }
}

// The chunk invariant the colour-by-colour sums rely on, and the sums themselves: each
// particle receives the force of each of its pairs once, with the sign of its role.
TEST(PairLoops, ChunksAddEveryPairForceToBothMembers) {
  PairState s;
  const auto& chunk = s.nl.chunk_start();
  ASSERT_EQ(chunk.front(), 0u);
  ASSERT_EQ(chunk.back(), s.pd.size());
  const auto chunk_of = [&](std::uint32_t p) {
    return static_cast<std::size_t>(std::upper_bound(chunk.begin(), chunk.end(), p) - chunk.begin()) - 1;
  };
  for (std::size_t k = 0; k < s.nl.pair_count(); ++k) {
    const std::size_t ci = chunk_of(s.nl.first()[k]), cj = chunk_of(s.nl.partner()[k]);
    ASSERT_LT(cj - ci, NeighbourList::chunk_colours) << "pair " << k << ": chunks " << ci << ", " << cj;
  }

  const ContactLaw law = glass_law();
  const PairLoopInput in{0.5 * d, 0.05 * d};
  ThreadRanges ranges;
  ranges.prepare(s.pd.size());
  PairForceBuffers out;
  PairState before;  // the same state: its springs before the loop
  compute_pair_forces(s.pd, s.nl, law, in, out, ranges);
  std::vector<Vec3> f(s.pd.size()), t(s.pd.size());
  for (std::size_t k = 0; k < before.nl.pair_count(); ++k) {  // one contact at a time, the law's own way
    const std::uint32_t i = before.nl.first()[k], j = before.nl.partner()[k];
    const Vec3 b = pair_separation(ParticleArrays(before.pd), lz, i, j);
    if (!(dot(b, b) < d * d)) continue;
    const ContactKinematics c = pair_kinematics(ParticleArrays(before.pd), i, j, b, norm(b), in.radius);
    Vec3 spring = before.nl.springs()[k];
    const ContactForce cf = law.evaluate(c, spring);
    f[i] += cf.force;
    f[j] -= cf.force;
    t[i] += cross(-in.radius * c.n, cf.tangential);
    t[j] += cross(-in.radius * c.n, cf.tangential);
  }
  double scale = 0;
  for (const Vec3& v : f) scale = std::max(scale, norm(v));
  for (std::size_t p = 0; p < s.pd.size(); ++p) {
    EXPECT_LT(norm(out.particle_force[p] - f[p]), 1e-12 * scale) << "particle " << p;
    EXPECT_LT(norm(out.particle_torque[p] - t[p]), 1e-12 * scale * in.radius) << "particle " << p;
  }

  // Two and three threads: the same sums to the bit. Their equal splits cut through chunks, so
  // chunks whose contacts two threads computed are added too.
  for (const int threads : {2, 3}) {
    bool cuts_a_chunk = false;
    for (int cut = 1; cut < threads; ++cut)
      cuts_a_chunk |= !std::binary_search(chunk.begin(), chunk.end(), static_cast<std::uint32_t>(s.pd.size() * cut / threads));
    ASSERT_TRUE(cuts_a_chunk) << threads << " threads split the particles only at chunk ends";
    const int was = omp_get_max_threads();
    omp_set_num_threads(threads);
    PairState again;
    ThreadRanges split;
    split.prepare(again.pd.size());
    PairForceBuffers o;
    compute_pair_forces(again.pd, again.nl, law, in, o, split);
    omp_set_num_threads(was);
    EXPECT_TRUE(same_bits(o.particle_force, out.particle_force)) << threads << " threads";
    EXPECT_TRUE(same_bits(o.particle_torque, out.particle_torque)) << threads << " threads";
  }
}

// The sums of one team of threads on the particle ranges bounds[t] .. bounds[t + 1], whose
// `also` writes the first term of each of its particles' sums (it sets them: the same as adding
// to zero); the last thread, held up, does it long after the others have computed their contacts.
std::vector<Vec3> sums_with_first_terms(const std::vector<std::size_t>& bounds, bool hold_up_last) {
  PairState s;
  const ContactLaw law = glass_law();
  const PairLoopInput in{0.5 * d, 0.05 * d};
  const int was = omp_get_max_threads();
  const int threads = static_cast<int>(bounds.size()) - 1;
  omp_set_num_threads(threads);
  ThreadRanges ranges;
  ranges.split_at(bounds);
  PairForceBuffers out;
  out.prepare(s.nl, s.pd.size(), static_cast<std::size_t>(threads));
  Offence worst;
#pragma omp parallel
  pair_forces_in_team(s.pd, s.nl, law, in, out, ranges, worst, [&](std::size_t begin, std::size_t end) {
    if (hold_up_last && omp_get_thread_num() == omp_get_num_threads() - 1)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    for (std::size_t i = begin; i < end; ++i) out.particle_force[i] = Vec3{1.0, 0.0, 0.0};
    return Offence{};
  });
  omp_set_num_threads(was);
  return out.particle_force;
}

TEST(PairLoops, NoForceReachesAParticleBeforeItsFirstTerm) {
  // A thread adds its last chunk's forces to the next thread's first particles only once that
  // thread has written their first terms: else they would be overwritten here (lost, in the
  // engine, where the wall forces are added to zeroed sums).
  // Ranges that end where chunks do (else the wait for the other thread's part of a chunk's
  // contacts would hide a missing wait for the first terms) and ranges that do not.
  const PairState s;
  const std::size_t n = s.pd.size(), mid = s.nl.chunk_start()[s.nl.chunk_count() / 2];
  const std::vector<Vec3> alone = sums_with_first_terms({0, n}, false);
  for (const auto& bounds : std::vector<std::vector<std::size_t>>{{0, mid, n}, {0, mid - 1, n}, {0, n / 3, mid, n}})
    EXPECT_TRUE(same_bits(sums_with_first_terms(bounds, true), alone)) << bounds.size() - 1 << " threads, "
                                                                       << bounds[1] << " ..";
}

}  // namespace
}  // namespace rheodrum

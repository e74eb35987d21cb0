// The Verlet list holds every pair within cutoff + skin exactly once (first member the lower
// index, partners ascending), also for particles with more neighbours than its first pass has
// room for; and the contact springs follow their pairs across rebuilds and renumbering.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <utility>

#include "NeighbourList.hpp"

namespace rheodrum {
namespace {

constexpr double d = 3e-3, lz = 10 * d;

// A random cloud at about the bed's packing density (overlaps allowed: only distances matter).
VecArray cloud(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  const double side = std::sqrt(static_cast<double>(n) * 0.5236 * d * d * d / 0.6 / lz);
  std::uniform_real_distribution<double> ux(0, side), uz(0, lz);
  VecArray p;
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) p.set(i, Vec3{ux(rng), ux(rng), uz(rng)});
  return p;
}

std::map<std::pair<std::uint32_t, std::uint32_t>, int> brute_force_pairs(const VecArray& p, double rc) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> pairs;
  for (std::uint32_t i = 0; i < p.size(); ++i)
    for (std::uint32_t j = i + 1; j < p.size(); ++j) {
      const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = NeighbourList::min_image(p.z[i] - p.z[j], lz);
      if (dx * dx + dy * dy + dz * dz < rc * rc) pairs[{i, j}] = 1;
    }
  return pairs;
}

std::map<std::pair<std::uint32_t, std::uint32_t>, int> listed_pairs(const NeighbourList& nl) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> pairs;
  for (std::uint32_t i = 0; i + 1 < nl.start().size(); ++i)
    for (std::uint32_t k = nl.start()[i]; k < nl.start()[i + 1]; ++k) {
      EXPECT_EQ(nl.first()[k], i);
      if (k > nl.start()[i]) {
        EXPECT_LT(nl.partner()[k - 1], nl.partner()[k]) << "partners of " << i << " ascend";
      }
      ++pairs[{i, nl.partner()[k]}];
    }
  return pairs;
}

// New particle k is old particle order[k].
VecArray renumbered(const VecArray& p, const std::vector<std::uint32_t>& order) {
  VecArray q;
  q.resize(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) q.set(k, p.get(order[k]));
  return q;
}

// Stored in any order (all 9 rows of cells searched) and in the list's cell order (5 rows).
VecArray in_cell_order(const VecArray& p, double skin) {
  NeighbourList nl(d, skin, lz);
  std::vector<std::uint32_t> order;
  nl.order_by_cells(p, order);
  return renumbered(p, order);
}

TEST(NeighbourList, ListsEveryPairWithinReachOnce) {
  // Skin 0.1 d: a handful of partners each; skin 1.5 d: dozens, beyond the first pass's slots.
  for (const double skin : {0.1 * d, 1.5 * d})
  for (const bool sorted : {false, true}) {
    SCOPED_TRACE(sorted ? "in cell order" : "in random order");
    const VecArray p = sorted ? in_cell_order(cloud(900, 3), skin) : cloud(900, 3);
    NeighbourList nl(d, skin, lz);
    nl.build(p);
    const auto expected = brute_force_pairs(p, d + skin);
    const auto listed = listed_pairs(nl);
    EXPECT_EQ(listed, expected) << "skin " << skin / d << " d";
    std::size_t most = 0;
    for (std::size_t i = 0; i + 1 < nl.start().size(); ++i)
      most = std::max<std::size_t>(most, nl.start()[i + 1] - nl.start()[i]);
    if (skin > d) {
      EXPECT_GT(most, 30u) << "the dense case should overflow the slots";
    }
  }
}

// The binning is parallel (a histogram per thread): the order is the same for any team, and
// a permutation of the particles.
TEST(NeighbourList, CellOrderIsTheSameForAnyNumberOfThreads) {
  const VecArray p = cloud(900, 5);
  const int was = omp_get_max_threads();
  std::vector<std::vector<std::uint32_t>> orders;
  for (const int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    NeighbourList nl(d, 0.1 * d, lz);
    orders.emplace_back();
    nl.order_by_cells(p, orders.back());
  }
  omp_set_num_threads(was);
  std::vector<std::uint32_t> sorted = orders[0];
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::uint32_t> all(p.size());
  std::iota(all.begin(), all.end(), 0u);
  EXPECT_EQ(sorted, all);
  EXPECT_EQ(orders[1], orders[0]);
  EXPECT_EQ(orders[2], orders[0]);
}

// Renumbered as order_by_cells says, the list reuses that binning; given other positions with
// that order, it bins them afresh. Either way the pairs are all there.
TEST(NeighbourList, BuildAfterOrderingByCellsListsEveryPair) {
  const double skin = 0.2 * d;
  const VecArray p = cloud(900, 11);
  NeighbourList nl(d, skin, lz);
  std::vector<std::uint32_t> order;
  nl.order_by_cells(p, order);
  const VecArray q = renumbered(p, order);
  nl.build(q, order);
  EXPECT_EQ(listed_pairs(nl), brute_force_pairs(q, d + skin));

  const VecArray other = cloud(900, 12);  // not the positions ordered
  nl.order_by_cells(q, order);
  nl.build(other, order);
  EXPECT_EQ(listed_pairs(nl), brute_force_pairs(other, d + skin));
}

// A spring that names its pair: the first member's id, the second's, and a sign that turns
// with the pair.
Vec3 spring_of(std::int64_t a, std::int64_t b) {
  const double s = a < b ? 1.0 : -1.0;
  return s * Vec3{static_cast<double>(std::min(a, b)), static_cast<double>(std::max(a, b)), 1.0};
}

TEST(NeighbourList, SpringsFollowTheirPairsAcrossRebuildsAndRenumbering) {
  VecArray p = cloud(600, 5);
  std::vector<std::int64_t> id(p.size());
  std::iota(id.begin(), id.end(), 0);
  NeighbourList nl(d, 0.2 * d, lz);
  nl.build(p);
  const auto label = [&] {
    for (std::uint32_t k = 0; k < nl.pair_count(); ++k)
      nl.springs()[k] = spring_of(id[nl.first()[k]], id[nl.partner()[k]]);
  };
  const auto check = [&](const char* what) {
    std::size_t carried = 0;
    for (std::uint32_t k = 0; k < nl.pair_count(); ++k) {
      const Vec3 s = nl.springs()[k];
      if (s.z == 0) continue;  // a pair new to this list
      ++carried;
      const Vec3 want = spring_of(id[nl.first()[k]], id[nl.partner()[k]]);
      ASSERT_EQ(s.x, want.x) << what << ", pair " << k;
      ASSERT_EQ(s.y, want.y) << what << ", pair " << k;
      ASSERT_EQ(s.z, want.z) << what << ", pair " << k;
    }
    EXPECT_GT(carried, nl.pair_count() / 2) << what << ": most pairs should survive";
  };

  // Move the particles a little and rebuild: pairs kept keep their springs, new ones start at 0.
  label();
  std::mt19937_64 rng(9);
  std::normal_distribution<double> jitter(0, 0.05 * d);
  for (std::size_t i = 0; i < p.size(); ++i) p.set(i, p.get(i) + Vec3{jitter(rng), jitter(rng), 0});
  nl.build(p);
  check("rebuilt");

  // Renumber at random (new particle k is old order[k]) and rebuild.
  label();
  std::vector<std::uint32_t> order(p.size());
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), rng);
  const VecArray q = renumbered(p, order);
  std::vector<std::int64_t> new_id(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) new_id[k] = id[order[k]];
  id = new_id;
  nl.build(q, order);
  check("renumbered");
  EXPECT_EQ(listed_pairs(nl), brute_force_pairs(q, 1.2 * d));
}

}  // namespace
}  // namespace rheodrum

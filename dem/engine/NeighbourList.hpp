#pragma once
// Verlet list built from a cell list, periodic along z, as a half list (i < j) in CSR form.
// It also owns the per-pair contact history (the tangential springs), which survives rebuilds,
// and the chunks that let forces be added to both members of each pair without atomics.
#include <array>
#include <cstdint>
#include <vector>

#include "ParticleData.hpp"

namespace rheodrum {

class NeighbourList {
 public:
  NeighbourList(double cutoff, double skin, double length_z)
      : cutoff_(cutoff), skin_(skin), lz_(length_z) {}

  // True when some particle moved more than skin/2 since the last build (squared: half_skin2).
  bool needs_rebuild(const VecArray& position) const;
  double half_skin2() const { return 0.25 * skin_ * skin_; }
  // The order in which to store the particles for the next build (new particle k = old
  // order[k]): by the cells of its search, x slowest, then y, then z (periodic). Neighbours then
  // sit near each other in memory, the two threads' halves of the beads are the drum's left and
  // right halves, sharing one face (cells along z first would give each half two periodic faces
  // to share; bench/README.md), and the build searches half the cells.
  void order_by_cells(const VecArray& position, std::vector<std::uint32_t>& order);
  // Rebuild the pairs; springs of pairs present before are kept, new pairs start at zero.
  void build(const VecArray& position);
  // The same after the beads were renumbered (new bead k is old bead order[k]): the springs
  // follow their beads; a pair whose members change places as first and second has its spring
  // turned round (it is the first member's view of the contact).
  void build(const VecArray& position, const std::vector<std::uint32_t>& order);

  std::size_t pair_count() const { return pair_j_.size(); }
  std::size_t rebuild_count() const { return rebuilds_; }
  // Changes whenever the pairs do (a build or a restore): what derived lists are keyed on.
  std::size_t generation() const { return generation_; }
  double skin() const { return skin_; }

  // Pairs of particle i (as first member) are start()[i] .. start()[i+1].
  const std::vector<std::uint32_t>& start() const { return start_; }
  const std::vector<std::uint32_t>& partner() const { return pair_j_; }
  // The first member of each pair (the i whose range holds it), for loops over pairs.
  const std::vector<std::uint32_t>& first() const { return pair_i_; }
  std::vector<Vec3>& springs() { return springs_; }
  const std::vector<Vec3>& springs() const { return springs_; }

  // Chunks: consecutive ranges of particles, chunk c = chunk_start()[c] .. [c+1], such that the
  // second member of every pair of chunk c lies in chunks c .. c + chunk_colours - 1. Chunks of
  // one colour (c mod chunk_colours) therefore add forces to disjoint particles and can do so in
  // parallel, colour after colour: each particle's sum then has a fixed order, whatever the
  // threads. They follow from the pairs alone (a restored list has the same chunks).
  static constexpr std::size_t chunk_colours = 2;
  const std::vector<std::uint32_t>& chunk_start() const { return chunk_start_; }
  std::size_t chunk_count() const { return chunk_start_.size() - 1; }

  // Checkpoint support: the exact list state, so a resumed run continues bit for bit.
  const VecArray& reference_positions() const { return ref_; }
  void restore(VecArray reference, std::vector<std::uint32_t> start, std::vector<std::uint32_t> partner,
               std::vector<Vec3> springs);

  double length_z() const { return lz_; }
  double min_image_z(double dz) const { return min_image(dz, lz_); }
  // For a period already in hand; as selects, so that loops calling it vectorise.
  static double min_image(double dz, double lz) {
    dz = dz > 0.5 * lz ? dz - lz : dz;
    return dz < -0.5 * lz ? dz + lz : dz;
  }

 private:
  void build_chunks();
  struct CandidateSearch;
  // order: null, or the renumbering (new particle k is old particle (*order)[k]).
  void build_pairs(const VecArray& position, const std::vector<std::uint32_t>* order);
  void count_partners(const CandidateSearch& search, std::size_t n);
  void list_partners(const CandidateSearch& search, std::size_t i, const std::vector<std::uint32_t>* order);
  Vec3 carried_spring(std::uint32_t a, std::uint32_t b) const;
  // Partners a particle's first search pass keeps (and one more slot, written by candidates once
  // they are full).
  static constexpr std::uint32_t candidate_slots = 24;
  void bin(const VecArray& position);  // the cells of the search
  void bin_renumbered(const VecArray& position, const std::vector<std::uint32_t>* order);
  static std::array<double, 4> bounding_box(const VecArray& position);  // x and y: min, max

  double cutoff_, skin_, lz_;
  std::size_t rebuilds_ = 0, generation_ = 0;
  VecArray ref_;
  std::vector<std::uint32_t> start_, pair_j_, pair_i_;
  std::vector<Vec3> springs_;
  std::vector<std::uint32_t> chunk_start_{0};
  // Scratch, kept to avoid allocation on each rebuild.
  std::int64_t nx_ = 0, ny_ = 0, nz_ = 0;  // cells
  std::array<double, 4> box_{};             // of the last binning
  bool binned_for_order_ = false;           // order_by_cells binned, no build since
  std::vector<std::uint32_t> cell_start_, cell_members_, cell_of_, candidates_;
  std::vector<std::uint32_t> cell_scratch_;  // bin's per-thread cell histograms; bin_renumbered's new cells
  std::vector<std::uint32_t> spare_start_, spare_j_, spare_i_;  // the list before last, reused
  std::vector<Vec3> spare_springs_;
};

}  // namespace rheodrum

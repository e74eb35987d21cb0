#include "NeighbourList.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <omp.h>

namespace rheodrum {

bool NeighbourList::needs_rebuild(const VecArray& p) const {
  const std::size_t n = p.size();
  if (ref_.size() != n) return true;
  const double limit2 = half_skin2();
  bool moved = false;
#pragma omp parallel for schedule(static) reduction(|| : moved)
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = p.x[i] - ref_.x[i], dy = p.y[i] - ref_.y[i];
    const double dz = min_image_z(p.z[i] - ref_.z[i]);
    if (dx * dx + dy * dy + dz * dz > limit2) moved = true;
  }
  return moved;
}

std::array<double, 4> NeighbourList::bounding_box(const VecArray& p) {
  const std::size_t n = p.size();
  if (n == 0) return {0, 0, 0, 0};
  double x0 = p.x[0], x1 = p.x[0], y0 = p.y[0], y1 = p.y[0];
#pragma omp parallel for schedule(static) reduction(min : x0, y0) reduction(max : x1, y1)
  for (std::size_t i = 0; i < n; ++i) {
    x0 = std::min(x0, p.x[i]), x1 = std::max(x1, p.x[i]);
    y0 = std::min(y0, p.y[i]), y1 = std::max(y1, p.y[i]);
  }
  return {x0, x1, y0, y1};
}

void NeighbourList::bin(const VecArray& p) {
  const std::size_t n = p.size();
  const double rc = cutoff_ + skin_;
  // The particles' bounding box in x, y; the periodic length in z.
  box_ = bounding_box(p);
  const auto [xmin, xmax, ymin, ymax] = box_;
  const auto cells_along = [rc](double extent) {
    return std::max<std::int64_t>(1, static_cast<std::int64_t>(extent / rc) + 1);
  };
  nx_ = cells_along(xmax - xmin), ny_ = cells_along(ymax - ymin);
  nz_ = static_cast<std::int64_t>(lz_ / rc);
  if (nz_ < 3)
    throw std::invalid_argument("periodic length " + std::to_string(lz_) +
                                " m is shorter than 3 neighbour cutoffs (" + std::to_string(3 * rc) + " m)");
  const double cz = lz_ / static_cast<double>(nz_);
  const std::size_t ncell = static_cast<std::size_t>(nx_ * ny_ * nz_);

  // Counting sort into cells, x slowest, z fastest; members of a cell stay in index order. In
  // parallel: each thread counts its block of particles into a histogram of its own, the
  // histograms become each block's places in each cell (the earlier blocks' first), and each
  // thread puts its particles there: the serial sort's result.
  cell_of_.resize(n);
  cell_start_.resize(ncell + 1);
  cell_members_.resize(n);
  cell_scratch_.resize(ncell * static_cast<std::size_t>(omp_get_max_threads()));
#pragma omp parallel
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num()), team = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t i0 = n * t / team, i1 = n * (t + 1) / team;
    std::uint32_t* place = cell_scratch_.data() + t * ncell;  // this block's count, then next place, per cell
    std::fill(place, place + ncell, 0u);
    for (std::size_t i = i0; i < i1; ++i) {
      const auto ix = std::clamp<std::int64_t>(static_cast<std::int64_t>((p.x[i] - xmin) / rc), 0, nx_ - 1);
      const auto iy = std::clamp<std::int64_t>(static_cast<std::int64_t>((p.y[i] - ymin) / rc), 0, ny_ - 1);
      const auto iz = std::clamp<std::int64_t>(static_cast<std::int64_t>(p.z[i] / cz), 0, nz_ - 1);
      cell_of_[i] = static_cast<std::uint32_t>((ix * ny_ + iy) * nz_ + iz);
      ++place[cell_of_[i]];
    }
#pragma omp barrier
#pragma omp single
    {
      std::uint32_t next = 0;
      for (std::size_t c = 0; c < ncell; ++c) {
        cell_start_[c] = next;
        for (std::size_t b = 0; b < team; ++b) {
          const std::uint32_t count = cell_scratch_[b * ncell + c];
          cell_scratch_[b * ncell + c] = next;
          next += count;
        }
      }
      cell_start_[ncell] = next;
    }
    for (std::size_t i = i0; i < i1; ++i) cell_members_[place[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
  }
}

void NeighbourList::order_by_cells(const VecArray& p, std::vector<std::uint32_t>& order) {
  bin(p);
  order = cell_members_;
  binned_for_order_ = true;
}

void NeighbourList::bin_renumbered(const VecArray& p, const std::vector<std::uint32_t>* order) {
  // Renumbered as order_by_cells said, the same positions fill the same cells, now in order:
  // the cells follow the beads, and the binning need not be done again (bench/README.md). The
  // same bounding box, to the bit, tells the positions are those binned.
  const bool renumbered = binned_for_order_ && order && *order == cell_members_ && bounding_box(p) == box_;
  binned_for_order_ = false;
  if (!renumbered) return bin(p);
  const std::size_t n = p.size();
  cell_scratch_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    cell_scratch_[k] = cell_of_[(*order)[k]];
    cell_members_[k] = static_cast<std::uint32_t>(k);
  }
  cell_of_.swap(cell_scratch_);
}

void NeighbourList::build(const VecArray& p) { build_pairs(p, nullptr); }

void NeighbourList::build(const VecArray& p, const std::vector<std::uint32_t>& order) { build_pairs(p, &order); }

// The cells around particle i as the search visits them, calling f(j, listed) for every particle
// j there, with listed = j > i and within the cutoff (a value, not a branch: which candidates
// pass is unpredictable, and a mispredicted branch per candidate was most of the search). The
// three cells of a row along z are consecutive in the cell order (but where the row wraps round
// the periodic length), so their members are one range: 9 rows per particle instead of 27 cells
// (cells hold about 1.5 beads, so the per-cell bookkeeping was most of the search before), 5 in
// cell order.
struct NeighbourList::CandidateSearch {
  const VecArray& p;
  const NeighbourList& list;
  double rc2;
  // Stored in cell order (order_by_cells), a particle's partners of higher index lie in its own
  // row of cells along z or in the rows after it: half of the 9 rows are searched.
  bool half;

  template <class F>
  void operator()(std::size_t i, F&& f) const {
    const std::int64_t nx = list.nx_, ny = list.ny_, nz = list.nz_;
    const std::int64_t c = list.cell_of_[i];
    const std::int64_t iz = c % nz, iy = (c / nz) % ny, ix = c / (nz * ny);
    // The row's cells iz-1 .. iz+1 as one or two ranges of consecutive cells.
    std::int64_t z0[2] = {iz - 1, 0}, z1[2] = {iz + 1, -1};
    if (iz == 0) z0[0] = 0, z0[1] = nz - 1, z1[1] = nz - 1;
    if (iz == nz - 1) z1[0] = nz - 1, z1[1] = 0;
    const double xi = p.x[i], yi = p.y[i], zi = p.z[i];
    for (std::int64_t dx = half ? 0 : -1; dx <= 1; ++dx) {
      const std::int64_t jx = ix + dx;
      if (jx < 0 || jx >= nx) continue;
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const std::int64_t jy = iy + dy;
        if (jy < 0 || jy >= ny || (half && dx == 0 && dy < 0)) continue;
        const std::size_t row = static_cast<std::size_t>((jx * ny + jy) * nz);
        for (int r = 0; r < 2; ++r)
          for (std::uint32_t m = list.cell_start_[row + z0[r]]; m < list.cell_start_[row + z1[r] + 1]; ++m) {
            const std::uint32_t j = list.cell_members_[m];
            const double ddx = xi - p.x[j], ddy = yi - p.y[j];
            const double ddz = list.min_image_z(zi - p.z[j]);
            f(j, (j > i) & (ddx * ddx + ddy * ddy + ddz * ddz < rc2));
          }
      }
    }
  }
};

void NeighbourList::build_pairs(const VecArray& p, const std::vector<std::uint32_t>* order) {
  const std::size_t n = p.size();
  const double rc = cutoff_ + skin_;
  bin_renumbered(p, order);
  const CandidateSearch search{p, *this, rc * rc, std::is_sorted(cell_of_.begin(), cell_of_.end())};
  // The new list is made in the spare arrays (the old one is read for the springs), then the
  // two are swapped: no allocation per build.
  count_partners(search, n);
  auto& start = spare_start_;
  spare_j_.resize(start[n]);
  spare_i_.resize(start[n]);
  spare_springs_.resize(start[n]);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) list_partners(search, i, order);
  start_.swap(start);
  pair_j_.swap(spare_j_);
  pair_i_.swap(spare_i_);
  springs_.swap(spare_springs_);
  ref_ = p;
  ++rebuilds_;
  ++generation_;
  build_chunks();
}

// One search pass into fixed-size slots per particle (a sphere has few neighbours within 1 + skin
// diameters), a second (list_partners) only for particles that overflow; parallel over i and
// independent of the thread count. The new list's row starts in spare_start_.
void NeighbourList::count_partners(const CandidateSearch& search, std::size_t n) {
  candidates_.resize(n * (candidate_slots + 1));
  auto& start = spare_start_;
  start.assign(n + 1, 0);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t count = 0;
    std::uint32_t* slot = candidates_.data() + i * (candidate_slots + 1);
    search(i, [&](std::uint32_t j, bool listed) {
      slot[std::min(count, candidate_slots)] = j;  // a candidate not listed is overwritten by the next
      count += listed;                              // (beyond the slots: the second pass lists them)
    });
    start[i + 1] = count;
  }
  for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
}

// Particle i's row of the new list, sorted, with each pair's contact history carried over from
// the previous list (when there was one: new particle i was particle (*order)[i] of it).
void NeighbourList::list_partners(const CandidateSearch& search, std::size_t i, const std::vector<std::uint32_t>* order) {
  const auto& start = spare_start_;
  auto& partner = spare_j_;
  const std::uint32_t count = start[i + 1] - start[i];
  if (count <= candidate_slots) {
    std::copy_n(candidates_.data() + i * (candidate_slots + 1), count, partner.begin() + start[i]);
  } else {
    std::uint32_t k = start[i];
    search(i, [&](std::uint32_t j, bool listed) {
      if (listed) partner[k++] = j;
    });
  }
  std::sort(partner.begin() + start[i], partner.begin() + start[i + 1]);
  std::fill(spare_i_.begin() + start[i], spare_i_.begin() + start[i + 1], static_cast<std::uint32_t>(i));
  const bool carry = start_.size() == start.size();
  const auto old_of = [order](std::uint32_t k) { return order ? (*order)[k] : k; };
  for (std::uint32_t m = start[i]; m < start[i + 1]; ++m)
    spare_springs_[m] = carry ? carried_spring(old_of(static_cast<std::uint32_t>(i)), old_of(partner[m])) : Vec3{};
}

// The spring of the previous list's pair (a, b) as a's view, zero for a new pair (each new spring
// written once): a pair's spring is its first member's view, so it turns round where renumbering
// made the members change places.
Vec3 NeighbourList::carried_spring(std::uint32_t a, std::uint32_t b) const {
  const std::uint32_t f = std::min(a, b), g = std::max(a, b);
  const auto begin = pair_j_.begin() + start_[f], end = pair_j_.begin() + start_[f + 1];
  const auto o = std::lower_bound(begin, end, g);
  if (o == end || *o != g) return {};
  const Vec3 s = springs_[static_cast<std::size_t>(o - pair_j_.begin())];
  return a < b ? s : -s;
}

void NeighbourList::restore(VecArray reference, std::vector<std::uint32_t> start,
                            std::vector<std::uint32_t> partner, std::vector<Vec3> springs) {
  if (start.size() != reference.size() + 1 || partner.size() != springs.size() ||
      (start.empty() ? 0 : start.back()) != partner.size())
    throw std::invalid_argument("inconsistent neighbour list in checkpoint");
  ref_ = std::move(reference);
  start_ = std::move(start);
  pair_j_ = std::move(partner);
  springs_ = std::move(springs);
  pair_i_.resize(pair_j_.size());
  for (std::size_t i = 0; i + 1 < start_.size(); ++i)
    std::fill(pair_i_.begin() + start_[i], pair_i_.begin() + start_[i + 1], static_cast<std::uint32_t>(i));
  ++generation_;
  build_chunks();
}

void NeighbourList::build_chunks() {
  // Greedy, from the first particle on: chunk c ends where the pairs of chunk c + 1 - colours
  // end (past its last second member), and holds at least min_chunk particles. In space order a
  // pair's members are at most about two slabs of cells apart, so chunks hold a few hundred
  // beads; in any order the chunks are right, only fewer.
  constexpr std::size_t min_chunk = 32;
  const std::size_t n = start_.size() - 1;
  const auto last_partner = [&](std::size_t c) {  // one past the largest second member of chunk c
    std::uint32_t last = 0;
    for (std::size_t i = chunk_start_[c]; i < chunk_start_[c + 1]; ++i)
      if (start_[i + 1] > start_[i]) last = std::max(last, pair_j_[start_[i + 1] - 1] + 1);  // partners ascend
    return static_cast<std::size_t>(last);
  };
  chunk_start_.assign(1, 0);
  while (chunk_start_.back() < n) {
    const std::size_t c = chunk_start_.size() - 1;  // the chunk whose end is placed now
    std::size_t end = chunk_start_[c] + min_chunk;
    if (c + 1 >= chunk_colours) end = std::max(end, last_partner(c + 1 - chunk_colours));
    chunk_start_.push_back(static_cast<std::uint32_t>(std::min(end, n)));
  }
}

}  // namespace rheodrum

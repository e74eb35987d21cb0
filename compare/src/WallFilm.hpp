#pragma once
// The granular phase in the continuum's wall cells under the bed. A volume-of-fluid phase at a
// no-slip wall that turns into the bed carries air in with it; the air stays in the wall cells
// (nothing moves it across the wall's tangential flow), a film one cell thick of lighter, less
// viscous mixture on which the bed slips. Its fraction and the slip it allows are measured here,
// as a numerical error: they vanish only as the wall cells thin.
#include <cmath>
#include <cstddef>

#include "ContinuumCells.hpp"
#include "DrumMetrics.hpp"

namespace rheodrum {

// min_depth of compare drum's measure, in bead diameters: the contact lines' 5 d kept out.
constexpr double kWallFilmDepth = 5;

struct WallFilm {
  std::size_t cells = 0;          // wall cells under the bed (deeper than min_depth below the surface line)
  double granular_fraction = NAN; // their volume-weighted mean α: 1 without air
  double speed_over_wall = NAN;   // their granular speed along the wall over the wall's own: 1 without slip
};

// Wall cells: those with two vertices (a face) on the mesh's outer circle. The surface line is
// m's (y = slope x + intercept); min_depth keeps the contact lines, where the film forms, out.
WallFilm wall_film(const ContinuumCells& c, const DrumMetrics& m, double min_depth);

}  // namespace rheodrum

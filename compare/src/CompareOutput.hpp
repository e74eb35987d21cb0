#pragma once
// What `compare dem.h5 foam/...` writes: metrics.json (the numbers) and compare.h5 (the per-bin
// table of both flows, for the figures and for anyone's own analysis).
#include <string>

#include "BinSampling.hpp"
#include "Comparison.hpp"
#include "DrumMetrics.hpp"
#include "WallFilm.hpp"

namespace rheodrum {

std::string metrics_json(const Comparison& c, const std::string& dem_h5);
void write_compare_h5(const Comparison& c, const std::string& path);  // write, then rename
std::string compare_summary(const Comparison& c);                     // the lines printed
// `compare drum CASE --fields F`: one continuum drum on bins (alpha, U, p, I, regularised, and the
// drum-scale measures as attributes), to compare mesh levels or settings bin by bin.
void write_drum_fields_h5(const BinGrid& g, const SampledContinuum& s, const DrumMetrics& m, const WallFilm& film,
                          const std::vector<int>& region, const ContinuumCells& c, const std::string& path);

}  // namespace rheodrum

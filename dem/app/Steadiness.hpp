#pragma once
// Is the drum's flow steady (SPEC §2)? The run measures the bed at regular steps — its kinetic
// energy, its centre of mass, and its angle of repose (the tilt of the centre of mass from the
// vertical: a flat free surface is normal to it) — and calls each measure steady when its drift
// over the last half revolution (the least-squares trend times half a period) is within its
// tolerance; the flow is steady when all three are.
#include <cmath>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "System.hpp"

namespace rheodrum {

struct BedMeasures {
  double time = 0, kinetic = 0, com_x = 0, com_y = 0, angle_deg = 0;
};
BedMeasures measure_bed(const System& s);
// The measures from the bed's kinetic energy (translational and rotational) and centre of mass,
// however an engine sums them (the LAMMPS engine: dem/lammps).
BedMeasures bed_measures(double time, double kinetic, double com_x, double com_y);

struct SteadinessTolerances {
  // Above the drifts a steady drum shows by chance, below those of a spin-up's first revolution
  // (the quick drum's series: docs/dem-output.md).
  double kinetic = 0.10;     // drift of the kinetic energy over its mean
  double centre = 0.01;      // drift of the centre of mass over the drum radius
  double angle_deg = 1.0;    // drift of the angle of repose
};

struct SteadinessVerdict {
  bool judged = false;  // half a revolution of measures is there to judge
  bool steady = false;
  double kinetic_drift = NAN, centre_drift = NAN, angle_drift_deg = NAN;  // as the tolerances
  double angle_deg = NAN;                                                // mean over the window
  std::string text() const;  // for the log
};

class SteadinessJudge {
 public:
  SteadinessJudge(double period, double drum_radius, SteadinessTolerances tol);
  void add(const BedMeasures& m);
  const SteadinessVerdict& verdict() const { return verdict_; }
  double steady_since() const { return steady_since_; }  // NaN while not steady
  std::vector<char> serialise() const;
  void restore(const std::vector<char>& bytes);  // throws std::invalid_argument on a mismatch

 private:
  void judge();
  double period_, radius_;
  SteadinessTolerances tol_;
  std::deque<BedMeasures> window_;  // the last half revolution
  SteadinessVerdict verdict_;
  double steady_since_ = NAN;
};

// Steps between two measures: a hundred per revolution.
std::int64_t steadiness_interval(double period, double dt);

}  // namespace rheodrum

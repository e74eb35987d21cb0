#include "PhaseDriver.hpp"

namespace rheodrum {

RunPlan plan_run(const CaseConfig& c, bool chained) {
  RunPlan r;
  r.phases.settle = chained ? 0 : steps_for(c.settle_time, c.dt);
  r.phases.spinup = r.spinup_min = steps_for(c.spinup_time, c.dt);
  r.phases.sampling = c.snapshots * c.sample_interval;
  r.spinup_max = steps_for(c.spinup_max_time, c.dt);
  r.sampling_decided = !c.spinup_until_steady;
  if (!r.sampling_decided) r.phases.spinup = r.spinup_max;
  return r;
}

namespace {

// A snapshot's attributes of the run's verdict when it was taken (docs/dem-output.md).
std::vector<std::pair<std::string, double>> verdict_attributes(const SteadinessVerdict& v) {
  return {{"steady", v.judged ? (v.steady ? 1.0 : 0.0) : -1.0}, {"kinetic_drift", v.kinetic_drift},
          {"centre_drift", v.centre_drift}, {"angle_drift_deg", v.angle_drift_deg}, {"bed_angle_deg", v.angle_deg}};
}

}  // namespace

PhaseDriver::PhaseDriver(const CaseConfig& c, bool chained, std::FILE* log)
    : c_(c), log_(log), plan_(plan_run(c, chained)), phases_(plan_.phases), sampling_decided_(plan_.sampling_decided) {
  if (!(c.rpm > 0)) return;  // a drum at rest: nothing to judge
  const double period = 60.0 / c.rpm;
  judge_every_ = steadiness_interval(period, c.dt);
  judge_ = std::make_unique<SteadinessJudge>(period, c.system_parameters().drum_radius, c.steady_tolerance);
}

bool PhaseDriver::measures_at(std::int64_t step) const {
  return judge_ && step > phases_.settle && (step - phases_.settle) % judge_every_ == 0;
}

void PhaseDriver::add_measure(const BedMeasures& m, std::int64_t step) {
  const bool was = judge_->verdict().steady;
  judge_->add(m);
  const SteadinessVerdict& v = judge_->verdict();
  if (v.judged && v.steady != was) std::fprintf(log_, "  t = %.6g s (%s): %s\n", m.time, phases_.name(step - 1), v.text().c_str());
  std::fflush(log_);
}

bool PhaseDriver::end_spinup_if_due(std::int64_t step) {
  const std::int64_t spun = step - phases_.settle;
  if (sampling_decided_ || !judge_ || spun < plan_.spinup_min) return false;
  const bool steady = judge_->verdict().steady;
  if (!steady && spun < plan_.spinup_max) return false;
  sampling_decided_ = true;
  phases_.spinup = spun;
  const double spin = static_cast<double>(spun) * c_.dt;
  std::fprintf(log_, "  t = %.6g s: spin-up ends after %.4g s (%.3g revolutions), %s; sampling starts\n",
               static_cast<double>(step) * c_.dt, spin, spin * c_.rpm / 60.0,
               steady ? "steady" : "NOT steady by the spin-up's limit (run.spinup_max_revolutions)");
  std::fflush(log_);
  return true;
}

std::vector<std::pair<std::string, double>> PhaseDriver::snapshot_verdict() {
  if (!judge_) return {};
  const SteadinessVerdict& v = judge_->verdict();
  steady_snapshots_ += v.judged && v.steady;
  return verdict_attributes(v);
}

std::string PhaseDriver::verdict_note(std::int64_t step) const {
  return judge_ && step > phases_.settle ? "; " + judge_->verdict().text() : "";
}

PhaseDriver::State PhaseDriver::state() const {
  return {sampling_decided_, phases_.spinup, steady_snapshots_, judge_ ? judge_->serialise() : std::vector<char>{}};
}

void PhaseDriver::restore(const State& s) {
  if (judge_ && !s.judge.empty()) judge_->restore(s.judge);
  sampling_decided_ = s.sampling_decided;
  phases_.spinup = s.sampling_decided ? s.spinup : plan_.spinup_max;
  steady_snapshots_ = s.steady_snapshots;
}

void PhaseDriver::log_plan(const std::string& init_from) const {
  const Phases& ph = phases_;
  std::fprintf(log_, "  phases [steps]: settle %lld, spin-up %lld%s, sampling %lld (%lld snapshots every %lld)%s%s\n",
               static_cast<long long>(ph.settle), static_cast<long long>(plan_.spinup_min),
               c_.spinup_until_steady
                   ? (" or more, until steady (at most " + std::to_string(plan_.spinup_max) + ")").c_str()
                   : "",
               static_cast<long long>(ph.sampling), static_cast<long long>(c_.snapshots),
               static_cast<long long>(c_.sample_interval), init_from.empty() ? "" : ", from ", init_from.c_str());
  if (!judge_) return;
  std::fprintf(log_, "  steadiness: judged every %lld steps on the drift over half a revolution; tolerances: kinetic "
               "energy %.3g %%, centre of mass %.3g %% R, angle of repose %.3g deg\n", static_cast<long long>(judge_every_),
               100 * c_.steady_tolerance.kinetic, 100 * c_.steady_tolerance.centre, c_.steady_tolerance.angle_deg);
}

void PhaseDriver::log_summary() const {
  if (!judge_) return;
  const double spin = static_cast<double>(phases_.spinup) * c_.dt;
  std::fprintf(log_, "  steadiness: spin-up %.4g s (%.3g revolutions); %lld of %lld snapshots taken steady; at the end %s\n",
               spin, spin * c_.rpm / 60.0, static_cast<long long>(steady_snapshots_),
               static_cast<long long>(c_.snapshots), judge_->verdict().text().c_str());
}

}  // namespace rheodrum

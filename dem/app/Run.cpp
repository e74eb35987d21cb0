#include "Run.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>

#include "Checkpoint.hpp"
#include "FieldsWriter.hpp"
#include "Homogeniser.hpp"
#include "PhaseDriver.hpp"
#include "Progress.hpp"
#include "RunShared.hpp"
#include "SnapshotCapture.hpp"
#include "SnapshotWriter.hpp"
#include "Steadiness.hpp"
#include "TeamGovernor.hpp"

namespace rheodrum {


namespace {

// The checkpoint's extra state: the in-situ homogeniser's sums, the steadiness judge's window and
// where sampling starts (decided during the run when the spin-up lasts until steady). A blob
// without the tag is an older checkpoint's: the homogeniser's sums alone.
constexpr char run_state_tag[8] = {'r', 'd', 'r', 'u', 'n', 's', 't', '1'};

std::vector<char> pack_run_state(const std::vector<std::vector<char>>& parts) {
  std::vector<char> out(run_state_tag, run_state_tag + sizeof run_state_tag);
  for (const auto& p : parts) {
    const std::uint64_t n = p.size();
    out.insert(out.end(), reinterpret_cast<const char*>(&n), reinterpret_cast<const char*>(&n) + sizeof n);
    out.insert(out.end(), p.begin(), p.end());
  }
  return out;
}

std::vector<std::vector<char>> unpack_run_state(const std::vector<char>& in, std::size_t parts) {
  if (in.size() < sizeof run_state_tag || !std::equal(run_state_tag, run_state_tag + sizeof run_state_tag, in.begin()))
    return {in};  // an older checkpoint
  std::vector<std::vector<char>> out;
  std::size_t at = sizeof run_state_tag;
  for (std::size_t k = 0; k < parts; ++k) {
    std::uint64_t n = 0;
    if (at + sizeof n > in.size()) throw RunError("the checkpoint's run state is damaged");
    std::memcpy(&n, in.data() + at, sizeof n);
    at += sizeof n;
    if (at + n > in.size()) throw RunError("the checkpoint's run state is damaged");
    out.emplace_back(in.begin() + static_cast<std::ptrdiff_t>(at), in.begin() + static_cast<std::ptrdiff_t>(at + n));
    at += n;
  }
  return out;
}

// One run of our engine: the System advanced from one look at it to the next, the phases'
// driver told what the bed does, and the outputs written at their steps.
class NativeRun {
 public:
  NativeRun(const CaseConfig& c, const RunOptions& o);
  RunResult run();

 private:
  void start();
  void resume();
  void log_start() const;
  std::int64_t next_look(std::int64_t k) const;
  void look(std::int64_t from);
  void log_team() const;
  void sample(std::int64_t index);
  void checkpoint();
  void finish(double rate, std::int64_t first);
  void write_in_situ_fields() const;

  static SystemParameters engine_parameters(const CaseConfig& c) {
    SystemParameters sp = c.system_parameters();
    sp.sort_particles = true;  // beads stored in space order (speed only; ids are what outputs name)
    return sp;
  }
  DrumGeometry geometry() const { return {sp_.bead_diameter, sp_.bead_density, sp_.drum_radius, sp_.length_z}; }

  const CaseConfig& c_;
  const RunOptions& o_;
  const SystemParameters sp_;
  // The case, and where the run starts from, identify it: resume refuses anything else.
  const std::uint64_t fingerprint_;
  LogFile log_;
  PhaseDriver driver_;
  System s_;
  const HomogeniserOptions hom_;
  std::unique_ptr<BinAccumulator> fields_;  // in-situ homogenisation, when asked
  TeamGovernor team_;
  SnapshotWriter writer_;
  std::optional<Progress> progress_;
};

NativeRun::NativeRun(const CaseConfig& c, const RunOptions& o)
    : c_(c),
      o_(o),
      sp_(engine_parameters(c)),
      fingerprint_(fnv1a(o.init_from.data(), o.init_from.size(), fnv1a(c.source.data(), c.source.size()))),
      log_(o.out_dir + "/log.txt"),
      driver_(c, !o.init_from.empty(), log_.f),
      s_(sp_),
      hom_(homogeniser_options(c)),
      team_(!o.fixed_threads),
      writer_(o.out_dir, {c.rpm, c.source, c.write_contacts}) {
  write_case_file(o.out_dir, c.source);
  if (c.homogenise_in_situ) fields_ = std::make_unique<BinAccumulator>(geometry(), hom_);
}

// Where the run starts: its own checkpoint (resumed), another run's final state (chained), or
// the lattice fill.
void NativeRun::start() {
  if (o_.resume) return resume();
  if (!o_.init_from.empty()) {
    const std::string init = o_.init_from + "/" + checkpoint_file;
    const CheckpointHeader h = read_checkpoint(init, s_);
    if (h.particles != c_.resolved_bead_count())
      throw RunError(init + ": holds " + std::to_string(h.particles) + " beads, the case needs " +
                     std::to_string(c_.resolved_bead_count()));
    s_.set_clock(0, 0.0);
    return;
  }
  fill_beads(c_, s_.particles());
  s_.set_omega(0.0);
  s_.initialise(true);
}

void NativeRun::resume() {
  const std::string path = o_.out_dir + "/" + checkpoint_file;
  const CheckpointHeader h = read_checkpoint(path, s_);
  if (h.fingerprint != fingerprint_)
    throw RunError(path + ": belongs to a different case, overrides or starting state; resume with the same ones");
  const std::vector<std::vector<char>> parts = unpack_run_state(h.extra, 3);
  if (fields_) fields_->restore(parts[0]);
  if (parts.size() != 3) return;  // an older checkpoint: the phases as planned
  std::int64_t v[3] = {};
  if (parts[2].size() != sizeof v) throw RunError(path + ": its run state is damaged");
  std::memcpy(v, parts[2].data(), sizeof v);
  driver_.restore({v[0] != 0, v[1], v[2], parts[1]});
}

void NativeRun::log_start() const {
  std::fprintf(log_.f, "%s rheodrum dem %s: %s run in %s, %zu beads, dt = %.6g s, %d threads%s\n", now_text().c_str(),
               RHEODRUM_VERSION, o_.resume ? "resumed" : (o_.init_from.empty() ? "fresh" : "chained"),
               o_.out_dir.c_str(), s_.particles().size(), c_.dt, team_.requested(),
               team_.requested() == 1 ? ""
               : team_.adapting()     ? " (fewer while they would wait for cores other processes hold)"
               : o_.fixed_threads     ? " (fixed)"
                                      : " (fixed: the kernel does not report the threads' waits, no /proc/thread-self/schedstat)");
  driver_.log_plan(o_.init_from);
  if (o_.resume) std::fprintf(log_.f, "  resuming at step %lld\n", static_cast<long long>(s_.step_count()));
  std::fflush(log_.f);
}

RunResult NativeRun::run() {
  start();
  log_start();
  const Phases& ph = driver_.phases();
  progress_.emplace(ph.total(), s_.particles().size(), o_.quiet, log_.f);
  const std::int64_t first = s_.step_count();
  try {
    while (s_.step_count() < ph.total()) {
      const std::int64_t from = s_.step_count();
      s_.set_omega(from < ph.settle ? 0.0 : c_.omega());
      s_.advance(next_look(from) - from);
      look(from);
      const std::int64_t k = s_.step_count();
      if (o_.stop_at >= 0 && k >= o_.stop_at && k < ph.total()) {
        const double rate = progress_->rate(k);  // of the stepping (the last checkpoint is output)
        checkpoint();
        return {false, k - first, rate};
      }
    }
  } catch (const BlowUpError& e) {
    std::fprintf(log_.f, "%s\n", e.what());
    throw;
  }
  // The rate of the stepping, before the final outputs, which would weigh on a short
  // benchmark's rate (bench/README.md).
  const double rate = progress_->rate(s_.step_count());
  finish(rate, first);
  return {true, s_.step_count() - first, rate};
}

// The first step after k at which the run looks at the state (a sample, a checkpoint, a
// progress line, a measure of the bed, the end of the settling or of the spin-up's limit, a
// stop, the end, the end of the team's window): the steps up to it are one System::advance.
std::int64_t NativeRun::next_look(std::int64_t k) const {
  const Phases& ph = driver_.phases();
  const auto next_multiple = [k](std::int64_t from, std::int64_t every) {  // from + j·every > k, j ≥ 1
    return k < from ? from + every : from + ((k - from) / every + 1) * every;
  };
  std::int64_t next = std::min({ph.total(), next_multiple(0, Progress::interval), next_multiple(0, c_.checkpoint_interval),
                                next_multiple(ph.sampling_start(), c_.sample_interval)});
  if (driver_.judging()) next = std::min(next, next_multiple(ph.settle, driver_.judge_every()));
  const std::int64_t spinup_limit = ph.settle + driver_.plan().spinup_max;
  if (!driver_.sampling_decided() && k < spinup_limit) next = std::min(next, spinup_limit);
  if (k < ph.settle) next = std::min(next, ph.settle);  // the drum starts turning
  if (o_.stop_at >= 0) next = std::min(next, std::max(o_.stop_at, k + 1));
  return std::min(next, k + team_.steps_to_window_end());  // the team's size is looked at on time
}

// After the steps from `from`: the team's size, the bed's measure (which may end the spin-up),
// a snapshot, a checkpoint, the progress line — each where its step has come.
void NativeRun::look(std::int64_t from) {
  const std::int64_t k = s_.step_count();
  const Phases& ph = driver_.phases();
  if (team_.after_steps(k - from)) log_team();
  const bool measured = driver_.measures_at(k);
  if (measured) driver_.add_measure(measure_bed(s_), k);
  // Our engine may end the spin-up after each measure and at the spin-up's limit.
  if ((measured || k - ph.settle >= driver_.plan().spinup_max) && driver_.end_spinup_if_due(k))
    progress_->set_total(ph.total());
  if (driver_.sampling_decided() && k > ph.sampling_start() && (k - ph.sampling_start()) % c_.sample_interval == 0)
    sample((k - ph.sampling_start()) / c_.sample_interval);
  if (k % c_.checkpoint_interval == 0 && k < ph.total()) checkpoint();
  progress_->update(k, s_.time(), ph.name(k - 1));
}

void NativeRun::log_team() const {
  const TeamWindow& w = team_.last_window();
  std::fprintf(log_.f, "  t = %.6g s: %d of %d threads from here (over the last %.3g s the team waited for cores %.2f "
               "of the time, other processes ran on %.2f cores: %s)\n", s_.time(), team_.team(), team_.requested(),
               w.wall_seconds, w.waited_seconds / w.wall_seconds, w.others_seconds / w.wall_seconds,
               team_.team() < team_.requested() ? "the cores are shared" : "the cores are free again");
  std::fflush(log_.f);
}

void NativeRun::sample(std::int64_t index) {
  const std::vector<std::pair<std::string, double>> verdict = driver_.snapshot_verdict();
  if (!c_.write_snapshots && !fields_) return;
  const SnapshotData snap = capture_snapshot(s_, c_.rpm, c_.write_contacts || fields_);
  if (c_.write_snapshots) {
    writer_.write(snap, SnapshotWriter::snapshot_name(index), index, verdict);
    // (sampling_start is known only now when the spin-up lasted until steady)
    writer_.write_xdmf(index, s_.particles().size(), static_cast<double>(driver_.phases().sampling_start()) * c_.dt,
                       static_cast<double>(c_.sample_interval) * c_.dt);
  }
  if (fields_) fields_->add(snap);
}

void NativeRun::checkpoint() {
  const PhaseDriver::State st = driver_.state();
  std::vector<char> phase(sizeof(std::int64_t) * 3);
  const std::int64_t v[3] = {st.sampling_decided ? 1 : 0, st.spinup, st.steady_snapshots};
  std::memcpy(phase.data(), v, sizeof v);
  write_checkpoint(o_.out_dir + "/" + checkpoint_file, s_, fingerprint_,
                   pack_run_state({fields_ ? fields_->serialise() : std::vector<char>{}, st.judge, phase}));
  const Energies e = s_.energies();
  std::fprintf(log_.f, "  step %lld t = %.6g s: checkpoint; kinetic %.6g J (rotational %.6g J), contacts %zu%s\n",
               static_cast<long long>(s_.step_count()), s_.time(), e.kinetic_translational + e.kinetic_rotational,
               e.kinetic_rotational, s_.contacts().size(), driver_.verdict_note(s_.step_count()).c_str());
  std::fflush(log_.f);
}

// The final state: a checkpoint (for --resume and for the next speed of a sweep), the in-situ
// fields, then final.h5, whose presence says the run is complete.
void NativeRun::finish(double rate, std::int64_t first) {
  checkpoint();
  if (fields_ && fields_->snapshots() > 0) write_in_situ_fields();
  writer_.write(capture_snapshot(s_, c_.rpm, c_.write_contacts), final_file, c_.snapshots);
  progress_->finish(s_.step_count(), s_.time());
  driver_.log_summary();
  if (team_.adapting()) {
    std::string by_team;
    const auto& steps = team_.steps_by_team();
    for (int t = team_.requested(); t >= 1; --t)
      if (steps[static_cast<std::size_t>(t)] > 0)
        by_team += (by_team.empty() ? "" : ", ") + std::to_string(t) + ": " + std::to_string(steps[static_cast<std::size_t>(t)]);
    std::fprintf(log_.f, "  steps by number of threads: %s\n", by_team.c_str());
  }
  log_completion(log_.f, s_.step_count() - first, rate);
}

void NativeRun::write_in_situ_fields() const {
  HomogenisedRun r;
  r.geometry = geometry();
  r.rpm = c_.rpm;
  r.omega = c_.omega();
  r.case_text = c_.source;
  r.source = o_.out_dir + " (in situ)";
  r.snapshots = fields_->snapshots();
  r.groups = 1;
  r.contacts = fields_->contacts_processed();
  r.steady_snapshots = driver_.judging() ? driver_.steady_snapshots() : -1;
  r.first_snapshot_time = static_cast<double>(driver_.phases().sampling_start() + c_.sample_interval) * c_.dt;
  r.fields = derive(fields_->primaries(), fields_->bins(), r.geometry, hom_);
  write_fields(o_.out_dir + "/dem.h5", {r}, hom_);
}

}  // namespace

RunResult run_case(const CaseConfig& c, const RunOptions& o) {
  if (o.threads > 0) omp_set_num_threads(o.threads);
  if (!open_run_directory(o, checkpoint_file)) return {true, 0, 0};
  NativeRun run(c, o);
  return run.run();
}

}  // namespace rheodrum

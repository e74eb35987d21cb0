#include "Run.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <cstring>
#include <memory>

#include "Checkpoint.hpp"
#include "FieldsWriter.hpp"
#include "Homogeniser.hpp"
#include "SnapshotCapture.hpp"
#include "Progress.hpp"
#include "RunShared.hpp"
#include "Steadiness.hpp"
#include "SnapshotWriter.hpp"
#include "TeamGovernor.hpp"

namespace rheodrum {

namespace fs = std::filesystem;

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

}  // namespace

RunResult run_case(const CaseConfig& c, const RunOptions& o) {
  if (o.threads > 0) omp_set_num_threads(o.threads);
  prepare_run_directory(o, checkpoint_file);
  if (o.resume && fs::exists(o.out_dir + "/" + final_file)) {
    if (!o.quiet) std::fprintf(stderr, "%s: run already complete\n", o.out_dir.c_str());
    return {true, 0, 0};
  }
  const std::string init_ckpt = o.init_from.empty() ? "" : o.init_from + "/" + checkpoint_file;
  if (!o.init_from.empty() && !fs::exists(o.init_from + "/" + final_file))
    throw RunError(o.init_from + ": is not a finished run (no " + std::string(final_file) + "); cannot start from it");

  SystemParameters sp = c.system_parameters();
  sp.sort_particles = true;  // beads stored in space order (speed only; ids are what outputs name)
  const RunPlan plan = plan_run(c, !o.init_from.empty());
  Phases ph = plan.phases;
  const std::int64_t spinup_min = plan.spinup_min, spinup_max = plan.spinup_max;
  bool sampling_decided = plan.sampling_decided;
  // The case, and where the run starts from, identify it: resume refuses anything else.
  const std::uint64_t fingerprint =
      fnv1a(o.init_from.data(), o.init_from.size(), fnv1a(c.source.data(), c.source.size()));

  LogFile log(o.out_dir + "/log.txt");
  write_case_file(o.out_dir, c.source);

  System s(sp);
  const std::int64_t n_beads = c.resolved_bead_count();
  const HomogeniserOptions hom = homogeniser_options(c);
  std::unique_ptr<BinAccumulator> fields;  // in-situ homogenisation, when asked
  if (c.homogenise_in_situ)
    fields = std::make_unique<BinAccumulator>(
        DrumGeometry{sp.bead_diameter, sp.bead_density, sp.drum_radius, sp.length_z}, hom);
  // Steadiness is judged while the drum turns: during the spin-up and the sampling.
  Judging judging = make_judging(c);
  std::unique_ptr<SteadinessJudge>& judge = judging.judge;
  const std::int64_t judge_every = judging.every;
  std::int64_t steady_snapshots = 0;
  const auto run_state = [&] {
    std::vector<char> phase(sizeof(std::int64_t) * 3);
    const std::int64_t v[3] = {sampling_decided ? 1 : 0, ph.spinup, steady_snapshots};
    std::memcpy(phase.data(), v, sizeof v);
    return pack_run_state({fields ? fields->serialise() : std::vector<char>{}, judge ? judge->serialise() : std::vector<char>{},
                           phase});
  };
  if (o.resume) {
    const CheckpointHeader h = read_checkpoint(o.out_dir + "/" + checkpoint_file, s);
    if (h.fingerprint != fingerprint)
      throw RunError(o.out_dir + "/" + checkpoint_file +
                     ": belongs to a different case, overrides or starting state; resume with the same ones");
    const std::vector<std::vector<char>> parts = unpack_run_state(h.extra, 3);
    if (fields) fields->restore(parts[0]);
    if (parts.size() == 3) {
      if (judge && !parts[1].empty()) judge->restore(parts[1]);
      std::int64_t v[3] = {};
      if (parts[2].size() != sizeof v) throw RunError(o.out_dir + "/" + checkpoint_file + ": its run state is damaged");
      std::memcpy(v, parts[2].data(), sizeof v);
      sampling_decided = v[0] != 0, ph.spinup = v[1], steady_snapshots = v[2];
    }
  } else if (!init_ckpt.empty()) {
    const CheckpointHeader h = read_checkpoint(init_ckpt, s);
    if (h.particles != n_beads)
      throw RunError(init_ckpt + ": holds " + std::to_string(h.particles) + " beads, the case needs " +
                     std::to_string(n_beads));
    s.set_clock(0, 0.0);
  } else {
    fill_beads(c, s.particles());
    s.set_omega(0.0);
    s.initialise(true);
  }

  const std::size_t n = s.particles().size();
  TeamGovernor team(!o.fixed_threads);
  std::fprintf(log.f, "%s rheodrum dem %s: %s run in %s, %zu beads, dt = %.6g s, %d threads%s\n", now_text().c_str(),
               RHEODRUM_VERSION, o.resume ? "resumed" : (o.init_from.empty() ? "fresh" : "chained"),
               o.out_dir.c_str(), n, c.dt, team.requested(),
               team.requested() == 1 ? ""
               : team.adapting()     ? " (fewer while they would wait for cores other processes hold)"
               : o.fixed_threads     ? " (fixed)"
                                     : " (fixed: the kernel does not report the threads' waits, no /proc/thread-self/schedstat)");
  log_phases(log.f, ph, spinup_min, spinup_max, c, o.init_from);
  if (judge) log_judging(log.f, judge_every, c);
  if (o.resume) std::fprintf(log.f, "  resuming at step %lld\n", static_cast<long long>(s.step_count()));
  std::fflush(log.f);

  SnapshotWriter writer(o.out_dir, {c.rpm, c.source, c.write_contacts});
  const double dt_sample = static_cast<double>(c.sample_interval) * c.dt;
  Progress progress(ph.total(), n, o.quiet, log.f);
  const std::int64_t first = s.step_count();

  const auto checkpoint = [&] {
    write_checkpoint(o.out_dir + "/" + checkpoint_file, s, fingerprint, run_state());
    const Energies e = s.energies();
    std::fprintf(log.f, "  step %lld t = %.6g s: checkpoint; kinetic %.6g J (rotational %.6g J), contacts %zu%s%s\n",
                 static_cast<long long>(s.step_count()), s.time(), e.kinetic_translational + e.kinetic_rotational,
                 e.kinetic_rotational, s.contacts().size(), judge ? "; " : "", judge ? judge->verdict().text().c_str() : "");
    std::fflush(log.f);
  };
  // A measure of the bed every judge_every steps once the drum turns; the verdict is logged when
  // it changes, and decides when sampling starts if the spin-up lasts until steady.
  const auto look_at_steadiness = [&](std::int64_t k) {
    if (!judge || k <= ph.settle) return;
    const bool at_limit = !sampling_decided && k - ph.settle >= spinup_max;
    if ((k - ph.settle) % judge_every != 0 && !at_limit) return;
    if ((k - ph.settle) % judge_every == 0) {
      const bool was = judge->verdict().steady;
      judge->add(measure_bed(s));
      const SteadinessVerdict& v = judge->verdict();
      if (v.judged && v.steady != was)
        std::fprintf(log.f, "  t = %.6g s (%s): %s\n", s.time(), ph.name(k - 1), v.text().c_str());
    }
    const SteadinessVerdict& v = judge->verdict();
    if (!sampling_decided && k - ph.settle >= spinup_min && (v.steady || at_limit)) {
      sampling_decided = true;
      ph.spinup = k - ph.settle;
      progress.set_total(ph.total());
      log_spinup_end(log.f, s.time(), ph, c, v.steady);
    }
    std::fflush(log.f);
  };

  // The first step after k at which the run looks at the state (a sample, a checkpoint, a
  // progress line, the end of the settling, a stop, the end, the end of the team's window): the
  // steps up to it are one System::advance.
  const auto next_look = [&](std::int64_t k) {
    const auto next_multiple = [k](std::int64_t from, std::int64_t every) {  // from + j·every > k, j ≥ 1
      return k < from ? from + every : from + ((k - from) / every + 1) * every;
    };
    std::int64_t next = std::min({ph.total(), next_multiple(0, Progress::interval),
                                  next_multiple(0, c.checkpoint_interval),
                                  next_multiple(ph.sampling_start(), c.sample_interval)});
    if (judge) next = std::min(next, next_multiple(ph.settle, judge_every));
    if (!sampling_decided && k < ph.settle + spinup_max) next = std::min(next, ph.settle + spinup_max);
    if (k < ph.settle) next = std::min(next, ph.settle);  // the drum starts turning
    if (o.stop_at >= 0) next = std::min(next, std::max(o.stop_at, k + 1));
    return std::min(next, k + team.steps_to_window_end());  // the team's size is looked at on time
  };

  try {
    while (s.step_count() < ph.total()) {
      s.set_omega(s.step_count() < ph.settle ? 0.0 : c.omega());
      const std::int64_t from = s.step_count();
      s.advance(next_look(from) - from);
      const std::int64_t k = s.step_count();
      if (team.after_steps(k - from)) {
        const TeamWindow& w = team.last_window();
        std::fprintf(log.f, "  t = %.6g s: %d of %d threads from here (over the last %.3g s the team waited for cores %.2f "
                     "of the time, other processes ran on %.2f cores: %s)\n", s.time(), team.team(), team.requested(),
                     w.wall_seconds, w.waited_seconds / w.wall_seconds, w.others_seconds / w.wall_seconds,
                     team.team() < team.requested() ? "the cores are shared" : "the cores are free again");
        std::fflush(log.f);
      }
      look_at_steadiness(k);
      if (sampling_decided && k > ph.sampling_start() && (k - ph.sampling_start()) % c.sample_interval == 0) {
        const std::int64_t index = (k - ph.sampling_start()) / c.sample_interval;
        std::vector<std::pair<std::string, double>> verdict;
        if (judge) {
          const SteadinessVerdict& v = judge->verdict();
          verdict = verdict_attributes(v);
          steady_snapshots += v.judged && v.steady;
        }
        if (c.write_snapshots || fields) {
          const SnapshotData snap = capture_snapshot(s, c.rpm, c.write_contacts || fields);
          if (c.write_snapshots) {
            writer.write(snap, SnapshotWriter::snapshot_name(index), index, verdict);
            // (sampling_start is known only now when the spin-up lasted until steady)
            writer.write_xdmf(index, n, static_cast<double>(ph.sampling_start()) * c.dt, dt_sample);
          }
          if (fields) fields->add(snap);
        }
      }
      if (k % c.checkpoint_interval == 0 && k < ph.total()) checkpoint();
      progress.update(k, s.time(), ph.name(k - 1));
      if (o.stop_at >= 0 && k >= o.stop_at && k < ph.total()) {
        const double rate = progress.rate(k);  // of the stepping (the last checkpoint is output)
        checkpoint();
        return {false, k - first, rate};
      }
    }
  } catch (const BlowUpError& e) {
    std::fprintf(log.f, "%s\n", e.what());
    throw;
  }
  // The rate of the stepping, before the final outputs below, which would weigh on a short
  // benchmark's rate (bench/README.md).
  const double rate = progress.rate(s.step_count());
  // The final state: a checkpoint (for --resume and for the next speed of a sweep), then
  // final.h5, whose presence says the run is complete.
  checkpoint();
  if (fields && fields->snapshots() > 0) {
    HomogenisedRun r;
    r.geometry = DrumGeometry{sp.bead_diameter, sp.bead_density, sp.drum_radius, sp.length_z};
    r.rpm = c.rpm;
    r.omega = c.omega();
    r.case_text = c.source;
    r.source = o.out_dir + " (in situ)";
    r.snapshots = fields->snapshots();
    r.groups = 1;
    r.contacts = fields->contacts_processed();
    r.steady_snapshots = judge ? steady_snapshots : -1;
    r.first_snapshot_time = static_cast<double>(ph.sampling_start() + c.sample_interval) * c.dt;
    r.fields = derive(fields->primaries(), fields->bins(), r.geometry, hom);
    write_fields(o.out_dir + "/dem.h5", {r}, hom);
  }
  writer.write(capture_snapshot(s, c.rpm, c.write_contacts), final_file, c.snapshots);
  progress.finish(s.step_count(), s.time());
  if (judge)
    log_steadiness_summary(log.f, ph, c, steady_snapshots, judge->verdict());
  if (team.adapting()) {
    std::string by_team;
    const auto& steps = team.steps_by_team();
    for (int t = team.requested(); t >= 1; --t)
      if (steps[static_cast<std::size_t>(t)] > 0)
        by_team += (by_team.empty() ? "" : ", ") + std::to_string(t) + ": " +
                   std::to_string(steps[static_cast<std::size_t>(t)]);
    std::fprintf(log.f, "  steps by number of threads: %s\n", by_team.c_str());
  }
  std::fprintf(log.f, "%s complete: %lld steps in this invocation, %.4g particle-steps/s\n\n", now_text().c_str(),
               static_cast<long long>(s.step_count() - first), rate);
  return {true, s.step_count() - first, rate};
}

}  // namespace rheodrum

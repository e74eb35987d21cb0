"""Does a long DEM run keep its rate? (bench/README.md, "Long runs")

  bench/dem-long-run [--case CASE_TOML] [--set KEY=VALUE]... [--state RUN_DIR] [--minutes M]
                     [--threads T] [--compete FROM-TO] [--every S] [--fresh-seconds S]
                     [--fixed-threads] [--dem PATH] [--out DIR]

One run of the case from the finished run RUN_DIR (default runs/NAME, NAME the case's folder;
bench/dem-throughput --case makes it) goes on for M minutes (default 30). Every S seconds (default
60) it is stopped (SIGSTOP) and a fresh process resumes from a copy of its last checkpoint for
about --fresh-seconds of stepping (default 10); then the long run goes on. M counts the long
run's own time, the stops left out; the minutes of the table too. So each interval's rate
of the long run is set beside a fresh start from its own recent state, measured a few seconds
later on the same machine: a drift of the machine's speed moves both, a state the long process
got into moves only the long one. --compete FROM-TO runs a single-threaded busy loop from minute
FROM to minute TO of the wall clock (default none), as a build beside the engine would;
--fixed-threads is passed to both runs (the engine's team as before TeamGovernor). Prints a table
per interval (rates in particle-steps/s, their ratio, the team size the long run reports, the
share of the interval the hypervisor took the machine's cores away: /proc/stat's steal time) and
writes it to DIR/long-run.tsv (default runs/bench). Without --fixed-threads, the median rate of
the fresh runs without the competitor — the case's rate as its drum turns and its bed flows —
goes to runs/bench/NAME.rate, which ./Allrun --paper estimates the sweep from.
"""
import argparse
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from rheodrum import ROOT


def main():
    root = ROOT
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", default="cases/drum-d60/dem.toml")
    ap.add_argument("--set", action="append", default=[], dest="sets")
    ap.add_argument("--state")
    ap.add_argument("--minutes", type=float, default=30)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--compete", default="")
    ap.add_argument("--every", type=float, default=60)
    ap.add_argument("--fresh-seconds", type=float, default=10)
    ap.add_argument("--fixed-threads", action="store_true")
    ap.add_argument("--dem", default="build/dem/dem")
    ap.add_argument("--out", default="runs/bench")
    a = ap.parse_args()
    os.chdir(root)

    def fail(msg):
        sys.exit(f"dem-long-run: {msg}")

    if not os.path.isfile(a.case):
        fail(f"--case {a.case}: no such case file")
    name = os.path.basename(os.path.dirname(os.path.realpath(a.case)))
    state = a.state or f"runs/{name}"
    if not os.path.isfile(os.path.join(state, "final.h5")):
        fail(f"--state {state}: not a finished run (make one with bench/dem-throughput --case {a.case})")
    if not os.access(a.dem, os.X_OK):
        fail(f"--dem {a.dem}: not an executable (build it: cmake --build build --target dem)")
    compete = None
    if a.compete:
        m = re.fullmatch(r"([0-9.]+)-([0-9.]+)", a.compete)
        if not m or float(m.group(1)) >= float(m.group(2)):
            fail(f"--compete {a.compete}: expected FROM-TO in minutes, FROM < TO (e.g. 2-6)")
        compete = (60 * float(m.group(1)), 60 * float(m.group(2)))

    sets = [x for s in a.sets for x in ("--set", s)]
    fixed = ["--fixed-threads"] if a.fixed_threads else []
    info = dict(line.split(" = ", 1) for line in
                subprocess.run([a.dem, "info", a.case, *sets], check=True, capture_output=True, text=True).stdout.splitlines()
                if " = " in line)
    beads, dt = int(info["beads"]), float(info["dt"])
    # Long enough never to end; a checkpoint about every 30 s at 3e7 particle-steps/s (each pauses
    # the long run, which the fresh runs, checkpointing once at their end, do not pay for).
    checkpoint_steps = max(1000, int(1e9 / beads))
    only_steps = ["--set", "run.spinup_revolutions=0", "--set", "run.spinup_until_steady=false",
                  "--set", "run.snapshots=0", "--set", "run.sample_revolutions=0", "--set", "run.sample_interval=1",
                  "--set", f"run.checkpoint_interval={checkpoint_steps}"]
    long_dir, fresh_dir = os.path.join(a.out, "long"), os.path.join(a.out, "long-fresh")
    shutil.rmtree(long_dir, ignore_errors=True)
    os.makedirs(a.out, exist_ok=True)
    never_ends = a.minutes * 60 * 1e9 / beads * dt  # simulated seconds at an unreachable 1e9 particle-steps/s
    long = subprocess.Popen([a.dem, "run", a.case, "--init", state, "--out", long_dir, "--threads", str(a.threads), *fixed, *sets,
                             *only_steps, "--set", f"run.spinup_time={never_ends}"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    started = time.monotonic()
    competitor = None
    if compete:  # bounded: it ends at TO by itself, whatever becomes of this script
        competitor = subprocess.Popen(["sh", "-c", f"sleep {compete[0]}; exec timeout {compete[1] - compete[0]} "
                                       "sh -c 'while :; do :; done'"])
    step_re = re.compile(r"step (\d+)/")


    def competitor_state(t0, t1):
        # Whether the competitor ran through the interval t0..t1: on, off, or part of it.
        if not compete:
            return "off"
        a0, a1 = t0 - started, t1 - started
        if compete[0] <= a0 and a1 <= compete[1]:
            return "on"
        return "off" if a1 <= compete[0] or a0 >= compete[1] else "part"


    def cpu_times():
        # (all, steal) jiffies summed over the machine's cores, from /proc/stat's first line.
        f = [int(x) for x in open("/proc/stat").readline().split()[1:]]
        return sum(f[:8]), f[7] if len(f) > 7 else 0


    def checkpoint_step(d):
        # The step of the last checkpoint, from the run's log.
        steps = re.findall(r"step (\d+) t = [^:]*: checkpoint", open(os.path.join(d, "log.txt")).read())
        return int(steps[-1]) if steps else None


    def team_now(d):
        teams = re.findall(r"(\d+) of \d+ threads from here", open(os.path.join(d, "log.txt")).read())
        return teams[-1] if teams else str(a.threads)


    def fresh_rate(long_rate):
        k = checkpoint_step(long_dir)
        if k is None:
            return None
        shutil.rmtree(fresh_dir, ignore_errors=True)
        os.makedirs(fresh_dir)
        for f in ("checkpoint.bin", "log.txt", "case.toml"):
            shutil.copy(os.path.join(long_dir, f), fresh_dir)
        steps = max(500, int(a.fresh_seconds * long_rate / beads))
        out = subprocess.run([a.dem, "run", a.case, "--init", state, "--resume", "--out", fresh_dir, "--threads", str(a.threads), *fixed, "--quiet",
                              "--stop-at", str(k + steps), *sets, *only_steps, "--set", f"run.spinup_time={never_ends}"],
                             check=True, capture_output=True, text=True).stdout
        m = re.search(r"\(([0-9.e+-]+) particle-steps/s\)", out)
        return float(m.group(1)) if m else None


    rows = []
    print(f"long run of {a.case} {' '.join(a.sets)} ({beads} beads) at {a.threads} threads, {a.minutes:g} min, "
          f"checked every {a.every:g} s{'; competitor ' + a.compete + ' min' if a.compete else ''}", flush=True)
    print(f"{'minute':>7} {'long':>10} {'fresh':>10} {'ratio':>6} {'team':>5} {'competitor':>10} {'steal':>6}", flush=True)
    seg_t, seg_step, seg_cpu = None, None, None
    stopped = 0.0  # seconds the long run spent stopped for the fresh runs
    try:
        for line in long.stderr:
            now = time.monotonic()
            m = step_re.search(line)
            if not m:
                continue
            step = int(m.group(1))
            if seg_t is None:
                seg_t, seg_step, seg_cpu = now, step, cpu_times()
                continue
            if now - seg_t < a.every:
                if now - started - stopped > 60 * a.minutes:
                    break
                continue
            long_rate = (step - seg_step) * beads / (now - seg_t)
            busy = competitor_state(seg_t, now)
            cpu = cpu_times()
            steal = (cpu[1] - seg_cpu[1]) / max(1, cpu[0] - seg_cpu[0])
            team = team_now(long_dir)
            long.send_signal(signal.SIGSTOP)
            stop_at = time.monotonic()
            try:
                fresh = fresh_rate(long_rate)
            finally:
                long.send_signal(signal.SIGCONT)
                stopped += time.monotonic() - stop_at
            ratio = long_rate / fresh if fresh else float("nan")
            rows.append(((now - started - stopped) / 60, long_rate, fresh or float("nan"), ratio, team, busy, steal))
            print(f"{rows[-1][0]:7.1f} {long_rate:10.3g} {rows[-1][2]:10.3g} {ratio:6.2f} {team:>5} {busy:>10} {steal:6.1%}",
                  flush=True)
            # The next interval starts once the long run steps again.
            seg_t, seg_step, seg_cpu = time.monotonic(), step, cpu_times()
            if now - started - stopped > 60 * a.minutes:
                break
    finally:
        long.kill()
        long.wait()
        if competitor is not None:
            competitor.kill()
    if long.returncode not in (0, -signal.SIGKILL):
        fail(f"the long run failed (exit {long.returncode}); see {long_dir}/log.txt")
    tsv = os.path.join(a.out, "long-run.tsv")
    with open(tsv + ".tmp", "w") as f:
        f.write("minute\tlong\tfresh\tratio\tteam\tcompetitor\tsteal\n")
        for r in rows:
            f.write(f"{r[0]:.2f}\t{r[1]:.4g}\t{r[2]:.4g}\t{r[3]:.3f}\t{r[4]}\t{r[5]}\t{r[6]:.4f}\n")
    os.replace(tsv + ".tmp", tsv)
    quiet = [r[3] for r in rows if r[5] == "off"]
    if quiet:
        print(f"without the competitor: long/fresh {min(quiet):.2f}-{max(quiet):.2f} over {len(quiet)} intervals "
              f"(goal: within 0.90-1.10); table in {tsv}")
    # The rate of the case as the drum turns and its bed flows (the fresh runs without the competitor,
    # median): what ./Allrun --paper estimates the sweep from.
    fresh_quiet = sorted(r[2] for r in rows if r[5] == "off" and r[2] == r[2])
    if fresh_quiet and not a.fixed_threads:
        rate_file = os.path.join("runs/bench", f"{name}.rate")
        os.makedirs("runs/bench", exist_ok=True)
        with open(rate_file + ".tmp", "w") as f:
            f.write(f"{fresh_quiet[len(fresh_quiet) // 2]:.4g}\n")
        os.replace(rate_file + ".tmp", rate_file)
        print(f"median rate of the fresh runs without the competitor: {fresh_quiet[len(fresh_quiet) // 2]:.3g} "
              f"particle-steps/s at {a.threads} threads (written to {rate_file})")


if __name__ == "__main__":
    main()

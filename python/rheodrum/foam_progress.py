"""Progress of an OpenFOAM solver from its log on stdin: simulated time, steps/s, ETA.

    solver | tee log | foam-progress [END_TIME]

END_TIME defaults to constant/drumDerived's endTime when present.
"""
import re
import sys
import time

from rheodrum.foam_case import entry


def end_time():
    if len(sys.argv) > 1:
        return float(sys.argv[1])
    try:
        value = entry("constant/drumDerived", "endTime")
        return float(value) if value is not None else None
    except OSError:
        return None


def main():
    end = end_time()
    start = time.time()
    last = 0.0
    steps = 0
    t = t0 = None
    tty = sys.stderr.isatty()
    fatal = False  # inside a fatal error's message: shown whole, up to OpenFOAM's "From function"
    for line in sys.stdin:
        line = re.sub(r"^\[\d+\] ", "", line)  # a parallel run's rank prefix
        if fatal:
            fatal = not line.strip().startswith("From ")
            if fatal and line.strip():
                sys.stderr.write(line)
            continue
        m = re.match(r"^Time = ([0-9.eE+-]+)", line)
        if m:
            t = float(m.group(1))
            t0 = t if t0 is None else t0
            steps += 1
        elif line.startswith(("--> FOAM FATAL", "Floating point exception", "mpirun noticed")):
            sys.stderr.write(line)
            fatal = line.startswith("--> FOAM FATAL")
        now = time.time()
        if t is not None and now - last > (1.0 if tty else 30.0):
            rate = (t - t0) / (now - start) if now > start else 0.0
            eta = f"{(end - t) / rate:.0f} s" if end and rate > 0 else "--"
            sys.stderr.write(("\r" if tty else "") + f"t = {t:.4g} s / {end if end else '?'} s, {steps} steps, "
                             f"{steps / (now - start):.1f} steps/s, ETA {eta}" + ("" if tty else "\n"))
            last = now
    if t is not None:
        sys.stderr.write(f"\nsolver stopped at t = {t:.6g} s after {steps} steps, {time.time() - start:.0f} s\n")


if __name__ == "__main__":
    main()

"""A foamRun (OpenFOAM solver) log read step by step: each time step's simulated time, its wall
time (the change of ExecutionTime) and each equation's linear-solver iterations (summed over the
step's solves: the PISO correctors' p_rgh, U's components, alpha, the non-local fluidity)."""
import re

SOLVE = re.compile(r"^\S+:\s+Solving for (\S+), Initial residual = \S+, Final residual = \S+, No Iterations (\d+)")


def read_steps(path):
    """[(time, wall seconds, {equation: iterations})], in order; [] if the log has no step."""
    steps, current, time, last_clock = [], None, None, 0.0
    with open(path, encoding="utf-8", errors="replace") as fh:
        for line in fh:
            if line.startswith("Time = "):
                time, current = float(line.split()[2]), {}
            elif time is not None and (m := SOLVE.match(line)):
                current[m.group(1)] = current.get(m.group(1), 0) + int(m.group(2))
            elif line.startswith("ExecutionTime = ") and time is not None:
                clock = float(line.split()[2])
                steps.append((time, clock - last_clock, current))
                last_clock, time = clock, None
    return steps

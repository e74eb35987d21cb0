"""Small helpers for the OpenFOAM cases the studies make and read."""
import os


def time_dirs(case, field="U"):
    """(time, name) of the case's time directories that hold `field`, in time order."""
    out = []
    for name in os.listdir(case):
        try:
            t = float(name)
        except ValueError:
            continue
        if os.path.isfile(os.path.join(case, name, field)):
            out.append((t, name))
    return sorted(out)


def write_atomic(path, text):
    """Write a whole file, then rename it into place."""
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)

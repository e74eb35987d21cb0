#!/usr/bin/python3
"""Small helpers for the OpenFOAM cases the studies make and read, and the one reader and writer
of the `key value;` dictionaries we generate and edit (drumProperties, drumDerived, a copy's
controlDict entries). The shell scripts read through it too:

    foam_case.py entry FILE KEY     prints KEY's value (quotes removed), nothing if FILE has no KEY
"""
import os
import re
import sys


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


def entries(path):
    """The top-level-looking `key value;` entries of a dictionary (comments removed, quotes
    stripped; sub-dictionaries' braces are skipped, so use it on flat dictionaries)."""
    text = re.sub(r"//[^\n]*", "", open(path, encoding="utf-8").read())
    return {k: v.strip().strip('"') for k, v in re.findall(r"^\s*(\w+)\s+([^;{}]+);", text, flags=re.M)}


def entry(path, key, default=None):
    return entries(path).get(key, default)


def set_entry(path, key, value):
    """Set `key value;` in a dictionary we generate (drumProperties), appending it if absent."""
    text = open(path, encoding="utf-8").read()
    new, n = re.subn(rf"^(\s*{re.escape(key)}\s+)[^;]*;", rf"\g<1>{value};", text, flags=re.M)
    if n == 0:
        new = text.rstrip("\n") + f"\n{key} {value};\n"
    write_atomic(path, new)


def write_atomic(path, text):
    """Write a whole file, then rename it into place."""
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


if __name__ == "__main__":
    if len(sys.argv) != 4 or sys.argv[1] != "entry":
        sys.exit(__doc__)
    value = entry(sys.argv[2], sys.argv[3])
    if value is not None:
        print(value)

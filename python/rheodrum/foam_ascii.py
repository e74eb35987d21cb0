"""Read the internal field of an OpenFOAM ASCII field file (scalar or vector) into numpy."""
import re

import numpy as np


def internal_field(path, vector=False):
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<\w+>\s*(\d+)\s*\(", text)
    if not m:
        raise ValueError(f"{path}: no nonuniform internalField")
    n, body = int(m.group(1)), text[m.end():]
    if vector:
        return np.array([[float(x) for x in v.split()] for v in re.findall(r"\(([^()]+)\)", body)[:n]])
    return np.array([float(x) for x in body.split(")")[0].split()[:n]])

"""Read the internal field of an OpenFOAM ASCII field file (scalar or vector) into numpy."""
import re

import numpy as np


def internal_field(path, vector=False, cells=None):
    """The internal field's values; a uniform field is expanded to `cells` values (required then)."""
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<\w+>\s*(\d+)\s*\(", text)
    if not m:
        u = re.search(r"internalField\s+uniform\s+(\([^()]*\)|[^;\s]+)\s*;", text)
        if not u or cells is None:
            raise ValueError(f"{path}: no nonuniform internalField" + ("" if u else " and no uniform one"))
        value = np.array(u.group(1).strip("()").split(), dtype=float)
        return np.tile(value, (cells, 1)) if vector else np.full(cells, value[0])
    n = int(m.group(1))
    end = text.index("\n)", m.end())
    values = np.array(text[m.end():end].replace("(", " ").replace(")", " ").split(), dtype=float)
    return values.reshape(n, 3) if vector else values[:n]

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


def patch_values(path, patch, vector=False):
    """A patch's face values (its `value` entry) from the boundaryField of a field file; a noSlip
    patch, which writes none, is at rest."""
    text = open(path).read()
    boundary = text[text.index("boundaryField"):]
    m = re.search(r"\n\s*" + re.escape(patch) + r"\s*\{", boundary)
    if not m:
        raise ValueError(f"{path}: no patch {patch}")
    depth, end = 1, m.end()
    while depth:  # the patch's own braces
        depth += {"{": 1, "}": -1}.get(boundary[end], 0)
        end += 1
    body = boundary[m.end():end - 1]
    v = re.search(r"\bvalue\s+nonuniform\s+List<\w+>\s*(\d+)\s*\(", body)
    if v:
        n, depth, stop = int(v.group(1)), 1, v.end()
        while depth:  # the list's parentheses
            depth += {"(": 1, ")": -1}.get(body[stop], 0)
            stop += 1
        values = np.array(body[v.end():stop - 1].replace("(", " ").replace(")", " ").split(), dtype=float)
        return values.reshape(n, 3) if vector else values[:n]
    u = re.search(r"\bvalue\s+uniform\s+(\([^()]*\)|[^;\s]+)\s*;", body)
    if u:
        value = np.array(u.group(1).strip("()").split(), dtype=float)
        return value.reshape(1, 3) if vector else value[:1]
    if re.search(r"\btype\s+noSlip\s*;", body):
        return np.zeros((1, 3)) if vector else np.zeros(1)
    raise ValueError(f"{path}: patch {patch} has no value entry")

"""Read the internal field of an OpenFOAM ASCII field file (scalar or vector), or one patch's face
values, into numpy."""
import re

import numpy as np


def _values(text, key, vector):
    """The values of `KEY uniform V;` or `KEY nonuniform List<T> N (...)` in text: (array, uniform?);
    None when text has no such entry."""
    m = re.search(rf"\b{key}\s+nonuniform\s+List<\w+>\s*(\d+)\s*\(", text)
    if m:
        n = int(m.group(1))
        semi = text.find(";", m.end())
        multi = text.find("\n)", m.end())  # a list over lines ends on a line of its own
        end = multi if multi != -1 and (semi == -1 or multi < semi) else text.rindex(")", m.end(), semi)
        values = np.array(text[m.end():end].replace("(", " ").replace(")", " ").split(), dtype=float)
        return (values.reshape(n, 3) if vector else values[:n]), False
    u = re.search(rf"\b{key}\s+uniform\s+(\([^()]*\)|[^;\s]+)\s*;", text)
    if not u:
        return None
    value = np.array(u.group(1).strip("()").split(), dtype=float)
    return (value.reshape(1, 3) if vector else value[:1]), True


def internal_field(path, vector=False, cells=None):
    """The internal field's values; a uniform field is expanded to `cells` values (required then)."""
    found = _values(open(path).read(), "internalField", vector)
    if not found or (found[1] and cells is None):
        raise ValueError(f"{path}: no nonuniform internalField" + ("" if found else " and no uniform one"))
    values, uniform = found
    if uniform:
        return np.tile(values[0], (cells, 1)) if vector else np.full(cells, values[0])
    return values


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
    found = _values(body, "value", vector)
    if found:
        return found[0]
    if re.search(r"\btype\s+noSlip\s*;", body):
        return np.zeros((1, 3)) if vector else np.zeros(1)
    raise ValueError(f"{path}: patch {patch} has no value entry")

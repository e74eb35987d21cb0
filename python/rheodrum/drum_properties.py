"""What a continuum drum's constant/drumProperties may hold (docs/continuum.md's table), and the
check `continuum/mesh/drum-case-derived` makes before anything is meshed: an unknown (misspelt)
entry, a value outside its set or range, a law the solver does not know, a coefficient file
without the law's block, a coefficient missing or not a number — each refused naming the file,
the entry and what is allowed.

The laws and their coefficients are continuum/muI/MuILaws.hpp's (each law's name() and
coefficient names, read from the header: the one definition the solver and compare build on)."""
import difflib
import os
import re
from rheodrum import ROOT

LAWS_HEADER = os.path.join(ROOT, "continuum/muI/MuILaws.hpp")


def laws(header=LAWS_HEADER):
    """{law name: (coefficient names...)} as MuILaws.hpp defines them."""
    text = open(header, encoding="utf-8").read()
    return {name: tuple(re.findall(r'"(\w+)"', coeffs)) for name, coeffs in
            re.findall(r'static const char\* name\(\) \{ return "(\w+)"; \}.*?n\[coefficients\] = \{([^}]*)\}', text, flags=re.S)}


def _number(text):
    try:
        return float(text)
    except ValueError:
        return None


def choice(*allowed):
    return lambda v: None if v in allowed else "one of " + ", ".join(allowed)


def number(low=None, low_open=False, integer=False):
    def check(v):
        x = _number(v)
        bound = "" if low is None else (f" > {low:g}" if low_open else f" ≥ {low:g}")
        what = ("an integer" if integer else "a number") + bound
        if x is None or (integer and x != int(x)):
            return what
        if low is not None and (x <= low if low_open else x < low):
            return what
        return None
    return check


def power_of_two(v):
    x = _number(v)
    ok = x is not None and x >= 1 and x == int(x) and int(x) & (int(x) - 1) == 0
    return None if ok else "a power of 2 (1, 2, 4, 8, ...)"


YES_NO = choice("yes", "no")
ENTRIES = {
    "law": None,  # checked against MuILaws.hpp's laws
    "coefficients": None,  # literature, or a muIFits file: checked for the law's block
    "regularisation": choice("viscosityCap", "minStrainRate", "none"),
    "nuMax": number(0, low_open=True),
    "maxViscousNumber": number(0),
    "viscousNumber": choice("jump", "illPosed"),
    "viscosityStencil": choice("cell", "face"),
    "nOuterCorrectors": number(1, integer=True),
    "ddtCorr": YES_NO,
    "pressure": choice("total", "granular"),
    "interfaceViscosity": choice("mixture", "granular"),
    "nuAir": number(0, low_open=True),
    "gammaDotMin": number(0, low_open=True),
    "pMin": number(0, low_open=True),
    "fluidityForm": choice("dynamic", "steady"),
    "fluidityLocalLaw": choice("Jop", "linear"),
    "cellsPerBead": number(0, low_open=True),
    "ranks": number(1, integer=True),
    "axialCells": number(1, integer=True),
    "wallLayers": power_of_two,
    "revolutions": number(0, low_open=True),
    "stopWhenSteady": YES_NO,
    "writesPerRevolution": number(0, low_open=True),
    "meshRotation": number(),
    "wall": choice("noSlip", "coulomb"),
    "wallFriction": number(0),
}
HEADER = ("version", "format", "class", "object", "location", "note")  # the FoamFile block's


def problems(path, values, literature):
    """The problems of a drumProperties (its entries as {key: value}), each one line naming the
    file, the entry and what is allowed; `literature` is the literature coefficient file."""
    out = []
    known = laws()
    for key, value in values.items():
        if key in HEADER:
            continue
        if key not in ENTRIES:
            near = difflib.get_close_matches(key, ENTRIES, n=1)
            out.append(f"{path}: unknown entry '{key}'" + (f" (did you mean '{near[0]}'?)" if near else "")
                       + "; the entries are those of docs/continuum.md's table")
            continue
        check = ENTRIES[key]
        why = check(value) if check else None
        if why:
            out.append(f"{path}: {key} {value}: must be {why}")
    if values.get("wall") == "coulomb" and "wallFriction" not in values:
        out.append(f"{path}: wall coulomb: needs wallFriction (mu_w ≥ 0: the DEM's mobilised wall friction, "
                   "dem.h5 RUN/wall/friction, docs/homogenisation.md)")
    law = values.get("law")
    if law is None:
        out.append(f"{path}: no entry 'law' (one of {', '.join(known)})")
    elif law not in known:
        out.append(f"{path}: law {law}: unknown; the laws are {', '.join(known)} (continuum/muI/MuILaws.hpp)")
    else:
        source = values.get("coefficients", "literature")
        coeff = literature if source == "literature" else source
        if not os.path.isfile(coeff):
            out.append(f"{path}: coefficients {source}: no such file (literature, or a `compare fit` muIFits file)")
        else:
            out += coefficient_problems(coeff, law, known[law])
    return out


def coefficient_problems(path, law, names):
    text = re.sub(r"//[^\n]*", "", open(path, encoding="utf-8").read())
    block = re.search(rf"\b{law}Coeffs\s*\{{([^}}]*)\}}", text)
    if not block:
        return [f"{path}: no {law}Coeffs block (the law's coefficients {', '.join(names)})"]
    given = dict(re.findall(r"(\w+)\s+([^;]+);", block.group(1)))
    out = []
    for name in names:
        if name not in given:
            out.append(f"{path}: {law}Coeffs has no '{name}' (it needs {', '.join(names)})")
        elif _number(given[name].strip()) is None:
            out.append(f"{path}: {law}Coeffs {name} {given[name].strip()}: not a number")
    return out

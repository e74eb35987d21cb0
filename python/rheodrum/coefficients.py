"""The <Law>Coeffs blocks of an OpenFOAM coefficient file (cases/common/continuum/constant/muILiterature,
`compare fit`'s muIFits, a case's constant/muICoefficients) as {law: {entry: value}}. Which laws
exist and which entries each needs is continuum/muI/MuILaws.hpp's: the C++ readers check that."""
import re


def with_coefficient(path, law, key, value):
    """The file's text with `key` set to `value` in its <law>Coeffs block (KeyError: no such block
    or entry)."""
    text = open(path, encoding="utf-8").read()
    block = re.search(rf"^{law}Coeffs\s*\{{[^}}]*\}}", text, flags=re.M)
    if not block or not re.search(rf"\b{key}\s+[-+0-9.eE]+\s*;", block.group(0)):
        raise KeyError(f"{path}: {law}Coeffs {key}")
    new = re.sub(rf"\b{key}\s+[-+0-9.eE]+\s*;", f"{key} {value};", block.group(0))
    return text[:block.start()] + new + text[block.end():]


def coefficient_blocks(path):
    text = re.sub(r"//[^\n]*", "", open(path, encoding="utf-8").read())
    return {law: {k: float(v) for k, v in re.findall(r"(\w+)\s+([-+0-9.eE]+)\s*;", body)}
            for law, body in re.findall(r"(\w+)Coeffs\s*\{([^}]*)\}", text)}

"""The <Law>Coeffs blocks of an OpenFOAM coefficient file (cases/common/continuum/constant/muILiterature,
`compare fit`'s muIFits, a case's constant/muICoefficients) as {law: {entry: value}}. Which laws
exist and which entries each needs is continuum/muI/MuILaws.hpp's: the C++ readers check that."""
import re


def coefficient_blocks(path):
    text = re.sub(r"//[^\n]*", "", open(path, encoding="utf-8").read())
    return {law: {k: float(v) for k, v in re.findall(r"(\w+)\s+([-+0-9.eE]+)\s*;", body)}
            for law, body in re.findall(r"(\w+)Coeffs\s*\{([^}]*)\}", text)}

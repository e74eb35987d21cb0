"""The codes of compare's HDF5 files (compare.h5's `dem/region` and `posedness_*`, `compare drum
--fields`' `region` and `posedness`), read by name from each dataset's `values` attribute —
'-1 outside the valid bed, 0 flowing layer, 1 rising bed, 2 creeping zone' — so that no script
repeats compare's numbering."""
import re

REGIONS = ("flowing layer", "rising bed", "creeping zone")
WELLPOSED, ILLPOSED, REGULARISED = "well-posed", "ill-posed and unregularised", "regularised"


def codes(dataset):
    """{name: code} of a dataset's `values` attribute (or of that string itself)."""
    values = dataset if isinstance(dataset, str) else dataset.attrs["values"]
    if isinstance(values, bytes):
        values = values.decode()
    return {name.strip(): int(code) for code, name in re.findall(r"(-?\d+) ([^,]+)", values)}


def masks(dataset, names=None):
    """{name: boolean array} of a code dataset, for the given names (default: all its codes)."""
    import numpy as np
    data = np.asarray(dataset)
    table = codes(dataset)
    return {name: data == table[name] for name in (names or table)}

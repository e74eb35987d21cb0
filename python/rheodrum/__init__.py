"""rheodrum's shared Python: what the studies, benchmarks, verification checks and compare use.

    foam_ascii   read an OpenFOAM ASCII field (verification checks)
    coefficients the <Law>Coeffs blocks of a coefficient file
    foam_cells   a continuum case through VTK's OpenFOAM reader: cells and fields (compare, studies)
    drumstudy    copies of a drum case run side by side, and their binned fields (studies, bench)

It is found through PYTHONPATH, which scripts/openfoam-env, ./Allrun and the tests set to this
checkout's python/ folder; a script run by hand needs `. scripts/openfoam-env` first.
"""

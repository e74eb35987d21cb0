"""rheodrum's Python, all of it: the scripts elsewhere in the repository (continuum/studies,
bench/, the verification cases' checks, continuum/mesh, continuum/bin, compare/, scripts/) are
thin wrappers that name the module here they run.

    studies/       the continuum studies (cap, free surface, growth, refinement, steadiness, the
                   non-local A, the convergence table, solver cost, fluctuations) and the two
                   DEM engines compared
    bench/         the benchmarks' drivers (continuum drum, law cost, scaling, the DEM's long run)
    verification/  the continuum verification cases' checks
    mesh/          the drum's blockMeshDict and the case's derived numbers
    foam_case, foam_cells, foam_ascii, foam_log, foam_progress
                   OpenFOAM cases: dictionaries and written times, cells through VTK's reader,
                   ASCII fields, solver logs, the progress line
    drumstudy      copies of a drum case run side by side, and their binned fields (studies, bench)
    coefficients, drum_properties, continuum_levels
                   coefficient files, a drum's properties checked, its measured mesh levels
    compare_report, compare_codes, dem_figures, report_index, report_tables, sweep_report,
    stability_map, stability_dispersion, repose_angle
                   the report, its figures and tables

It is found through PYTHONPATH, which scripts/openfoam-env, ./Allrun and the tests set to this
checkout's python/ folder (the wrappers put it on sys.path themselves).
"""
import os

# The repository's root.
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))

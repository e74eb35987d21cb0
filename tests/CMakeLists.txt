# GoogleTest suite, run through CTest (./Alltest).
add_executable(dem_tests
  dem/test_contact_law.cpp
  dem/test_collision.cpp
  dem/test_energy.cpp
  dem/test_friction.cpp
  dem/test_periodic.cpp
  dem/test_restart.cpp
  dem/test_steadiness.cpp
  dem/test_bad_input.cpp
  dem/test_homogeniser.cpp
  dem/test_wall.cpp
  dem/test_thread_ranges.cpp
  dem/test_team_barrier.cpp
  dem/test_advance.cpp
  dem/test_pair_loops.cpp
  dem/test_spatial_order.cpp
  dem/test_neighbour_list.cpp
  dem/test_lammps.cpp
)
target_link_libraries(dem_tests PRIVATE rheodrum_dem rheodrum_lammps GTest::gtest_main)
# The pair loops are instantiated here too: with System.cpp's flags, so that the test runs the
# vectorised code the engine runs (dem/CMakeLists.txt says why they are needed).
set_source_files_properties(dem/test_pair_loops.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
target_compile_definitions(dem_tests PRIVATE
  RHEODRUM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DEM_EXECUTABLE="$<TARGET_FILE:dem>")
add_dependencies(dem_tests dem)
include(GoogleTest)
# One OpenMP thread per test: ctest runs tests side by side, and oversubscribed OpenMP spins.
# (The thread-count test asks for 2 threads explicitly.)
gtest_discover_tests(dem_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT OMP_NUM_THREADS=1)

# The team's size on shared cores: these tests make the competition themselves, and a test beside
# them would be one more competitor that never leaves; so each runs alone.
add_executable(dem_team_tests dem/test_team_policy.cpp)
target_link_libraries(dem_team_tests PRIVATE rheodrum_engine GTest::gtest_main)
gtest_discover_tests(dem_team_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)

# Same drum, two engines: ours and LAMMPS from one settled state agree on the drum-scale measures,
# the fields bin by bin and the fits (a 30 d drum, a revolution each: minutes).
# The DEM's rooms include one another one way only (no folder cycle, no files including each other).
add_test(NAME dem.include-graph COMMAND ${PROJECT_SOURCE_DIR}/scripts/include-graph ${PROJECT_SOURCE_DIR}/dem)
add_test(NAME dem.two-engines COMMAND ${PROJECT_SOURCE_DIR}/tests/dem/two-engines/run $<TARGET_FILE:dem> $<TARGET_FILE:compare>)
set_tests_properties(dem.two-engines PROPERTIES TIMEOUT 1200 ENVIRONMENT OMP_NUM_THREADS=1)

add_executable(compare_tests compare/test_fits.cpp compare/test_figures.cpp compare/test_compare.cpp)
target_link_libraries(compare_tests PRIVATE rheodrum_compare GTest::gtest_main)
target_include_directories(compare_tests PRIVATE dem)
target_compile_definitions(compare_tests PRIVATE
  RHEODRUM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DEM_EXECUTABLE="$<TARGET_FILE:dem>"
  COMPARE_EXECUTABLE="$<TARGET_FILE:compare>")
add_dependencies(compare_tests dem compare)
gtest_discover_tests(compare_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT OMP_NUM_THREADS=1)

add_executable(stability_tests compare/test_stability.cpp)
target_link_libraries(stability_tests PRIVATE rheodrum_stability GTest::gtest_main)
gtest_discover_tests(stability_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ENVIRONMENT OMP_NUM_THREADS=1)

# The μ(I) header, compiled as C++11 (the standard OpenFOAM v1912's wmake uses).
add_executable(muI_tests continuum/test_muI.cpp continuum/test_nonlocal.cpp)
target_include_directories(muI_tests PRIVATE ${PROJECT_SOURCE_DIR}/continuum/muI)
target_link_libraries(muI_tests PRIVATE GTest::gtest_main)
set_target_properties(muI_tests PROPERTIES CXX_STANDARD 11 CXX_STANDARD_REQUIRED ON)
gtest_discover_tests(muI_tests DISCOVERY_TIMEOUT 60)

# The OpenFOAM side (needs scripts/openfoam-toolchain and continuum/Allwmake, which ./Alltest runs):
# the rebuilt solvers keep air at rest on the O-grid, mu(I) reaches the Bagnold profile on an
# incline, a Newtonian drum spins up to solid-body rotation, and granularInterFoam keeps a bed far
# more viscous than rho dx^2/dt smooth at the Courant time step where interFoam's form does not,
# and a wave grows at the rate of the discrete linear theory where mu(I) is ill-posed.
option(RHEODRUM_OPENFOAM_TESTS "Run the OpenFOAM verification cases" ON)
if(RHEODRUM_OPENFOAM_TESTS)
  foreach(case air-at-rest inclined-plane spin-up viscous-bed)
    add_test(NAME continuum.${case} COMMAND ${PROJECT_SOURCE_DIR}/continuum/verification/${case}/Allrun)
    set_tests_properties(continuum.${case} PROPERTIES TIMEOUT 900)
  endforeach()
  # The non-local fluidity model against the 1-D reference: planar shear, local limit, h_stop.
  add_test(NAME continuum.nonlocal-fluidity
           COMMAND ${PROJECT_SOURCE_DIR}/continuum/verification/nonlocal-fluidity/Allrun $<TARGET_FILE:nonlocal-reference>)
  set_tests_properties(continuum.nonlocal-fluidity PROPERTIES TIMEOUT 900)
  # Growth where mu(I) is ill-posed, measured in granularInterFoam against the discrete theory.
  add_test(NAME continuum.shear-growth
           COMMAND ${PROJECT_SOURCE_DIR}/continuum/verification/shear-growth/Allrun $<TARGET_FILE:stability>)
  set_tests_properties(continuum.shear-growth PROPERTIES TIMEOUT 600)
  # The Coulomb wall (coulombWallVelocity) in plane shear of a mu(I) layer: a sliding plug below
  # mu1, no slip and then slip at mu(I) = muW between mu1 and mu2, each within 1 %; a no-slip wall fails
  # it; the quick drum below the threshold turns as with no slip, and without friction it does not.
  add_test(NAME continuum.coulomb-wall COMMAND ${PROJECT_SOURCE_DIR}/continuum/verification/coulomb-wall/Allrun)
  set_tests_properties(continuum.coulomb-wall PROPERTIES TIMEOUT 900)
  # A continuum drum's malformed drumProperties and coefficient files, refused before meshing.
  add_test(NAME continuum.bad-input COMMAND ${PROJECT_SOURCE_DIR}/tests/continuum/bad-input)
  set_tests_properties(continuum.bad-input PROPERTIES TIMEOUT 300)
  # The drum mesh's wall layers: thicknesses from the wall, checkMesh, a bad count refused.
  add_test(NAME continuum.wall-layers COMMAND ${PROJECT_SOURCE_DIR}/tests/continuum/wall-layers)
  set_tests_properties(continuum.wall-layers PROPERTIES TIMEOUT 300)
  # A diverging drum stopped at once with its diagnosis (serial, 2 ranks), a killed rank stops the run.
  add_test(NAME continuum.runaway COMMAND ${PROJECT_SOURCE_DIR}/tests/continuum/runaway)
  set_tests_properties(continuum.runaway PROPERTIES TIMEOUT 300)
  # A full disk while a drum writes: the cut-short write set aside, the full disk said (serial, 2 ranks).
  add_test(NAME continuum.disk-full COMMAND ${PROJECT_SOURCE_DIR}/tests/continuum/disk-full)
  set_tests_properties(continuum.disk-full PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
  # compare on a tiny OpenFOAM drum: read serial and decomposed, sampled, reported, refusals.
  add_test(NAME compare.foam-drum COMMAND ${PROJECT_SOURCE_DIR}/tests/compare/foam-drum $<TARGET_FILE:compare>)
  set_tests_properties(compare.foam-drum PROPERTIES TIMEOUT 600)
  # The stability studies in miniature: refinement driver (2 levels x 2 regularisations), a map.
  add_test(NAME continuum.studies-miniature COMMAND ${PROJECT_SOURCE_DIR}/tests/continuum/studies-miniature $<TARGET_FILE:stability>)
  set_tests_properties(continuum.studies-miniature PROPERTIES TIMEOUT 600)
  # ./Allrun end to end (reduced protocol): interrupted, resumed, up to date, outputs valid.
  # Alone: it builds in build/ and runs the DEM on both cores.
  add_test(NAME pipeline.allrun-reduced COMMAND ${PROJECT_SOURCE_DIR}/tests/pipeline/allrun-reduced)
  set_tests_properties(pipeline.allrun-reduced PROPERTIES TIMEOUT 1200 RUN_SERIAL TRUE)
  # ./Allrun --sweep in miniature (three speeds, reduced protocol): interrupted, resumed, up to date,
  # every output at its speed.
  add_test(NAME pipeline.allrun-sweep COMMAND ${PROJECT_SOURCE_DIR}/tests/pipeline/allrun-sweep)
  set_tests_properties(pipeline.allrun-sweep PROPERTIES TIMEOUT 1200 RUN_SERIAL TRUE)
endif()

# compare: the DEM drum against continuum drums on the same bins, and fits of the friction laws.
add_library(rheodrum_compare STATIC src/LeastSquaresFit.cpp src/FrictionFits.cpp src/LawCoefficients.cpp
            src/ContinuumCells.cpp src/BinSampling.cpp src/WallFilm.cpp src/DemRun.cpp src/DrumMetrics.cpp src/ChangePoint.cpp
            src/Comparison.cpp src/CompareOutput.cpp)
target_include_directories(rheodrum_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/continuum/muI)
target_link_libraries(rheodrum_compare PUBLIC rheodrum_data Eigen3::Eigen PRIVATE tomlplusplus::tomlplusplus)

add_executable(compare src/main.cpp)
target_link_libraries(compare PRIVATE rheodrum_compare CLI11::CLI11)
target_compile_definitions(compare PRIVATE RHEODRUM_PYTHON_PACKAGE_DIR="${PROJECT_SOURCE_DIR}/python/rheodrum")
install(TARGETS compare RUNTIME DESTINATION bin)

# stability: numerical growth rates of the linearised mu(I) equations, with PETSc/SLEPc
# (Debian's libslepc-real-dev; scripts/install-deps installs it).
find_package(PkgConfig REQUIRED)
pkg_check_modules(SLEPC REQUIRED IMPORTED_TARGET slepc)
find_package(MPI REQUIRED COMPONENTS C)
add_library(rheodrum_stability STATIC stability/LinearisedMuI.cpp)
target_include_directories(rheodrum_stability PUBLIC stability ${PROJECT_SOURCE_DIR}/continuum/muI)
target_link_libraries(rheodrum_stability PUBLIC PkgConfig::SLEPC MPI::MPI_C)
add_executable(stability stability/main.cpp)
target_link_libraries(stability PRIVATE rheodrum_stability rheodrum_compare CLI11::CLI11)
install(TARGETS stability RUNTIME DESTINATION bin)

# nonlocal-reference: the 1-D non-local fluidity solutions the OpenFOAM model is verified against.
add_executable(nonlocal-reference nonlocal/main.cpp)
target_link_libraries(nonlocal-reference PRIVATE rheodrum_compare CLI11::CLI11)

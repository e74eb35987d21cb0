# The DEM engine: a library (used by the tests and later tools) and the `dem` command.
add_library(rheodrum_dem STATIC
  src/CaseConfig.cpp
  src/Checkpoint.cpp
  src/Drift.cpp
  src/Hdf5File.cpp
  src/LatticeFill.cpp
  src/NeighbourList.cpp
  src/Progress.cpp
  src/Run.cpp
  src/SnapshotWriter.cpp
  src/Steadiness.cpp
  src/System.cpp
  src/ContactExperiment.cpp
  src/FieldErrors.cpp
  src/FieldsWriter.cpp
  src/Homogeniser.cpp
  src/SnapshotReader.cpp
)
target_include_directories(rheodrum_dem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(rheodrum_dem PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES}
                                   PRIVATE tomlplusplus::tomlplusplus)
target_compile_definitions(rheodrum_dem PUBLIC RHEODRUM_VERSION="${PROJECT_VERSION}"
  RHEODRUM_DEFAULT_CASE="${PROJECT_SOURCE_DIR}/cases/drum14rpm/dem.toml")

add_executable(dem src/main.cpp)
target_link_libraries(dem PRIVATE rheodrum_dem CLI11::CLI11)
install(TARGETS dem RUNTIME DESTINATION bin)
# The pair loop vectorises only if a square root need not set errno and a select need not keep
# a floating-point trap of the branch it replaces (neither is ever looked at here).
set_source_files_properties(src/System.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
# Drift.cpp: no contracted multiply-adds, so that its vector and scalar code give the same bits
# (Drift.hpp); no errno or traps, so that its selects vectorise.
set_source_files_properties(src/Drift.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno;-fno-trapping-math")

# The DEM, in rooms that name their roles; each library includes only its own folders and those
# of the libraries it links, so an upward include does not compile:
#   rheodrum_data    io/ (HDF5, snapshot files, write-then-rename: files) and fields/ (bins,
#                    homogeniser, principal axes, statistical errors, dem.h5: fields, which read
#                    and write through io/, never the other way): no engine header; `compare`
#                    links it alone
#   rheodrum_engine  engine/ (particles, contact law, wall, neighbour list, pair loop, drift, the
#                    step, checkpoints) and parallel/ (barrier, round flags, thread ranges, team size, SIMD)
#   rheodrum_dem     app/ (case file, run, steadiness, progress, contact experiment): the `dem`
#                    command's library, for it and the tests
#   rheodrum_lammps  lammps/ (the same case run by LAMMPS: its input scripts, its files as ours,
#                    the run in segments, a collision): `dem run --engine lammps`
#   dem              command/ (the command line: run, sweep, homogenise, contact, ...), linking both
add_library(rheodrum_data STATIC
  io/DirectoryLock.cpp
  io/FileCommit.cpp
  io/Hdf5File.cpp
  io/SnapshotReader.cpp
  io/SnapshotWriter.cpp
  fields/FieldErrors.cpp
  fields/FieldsWriter.cpp
  fields/Homogeniser.cpp
  fields/WallContacts.cpp
)
target_include_directories(rheodrum_data PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/io ${CMAKE_CURRENT_SOURCE_DIR}/fields
                                                ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(rheodrum_data PUBLIC Eigen3::Eigen ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES} PRIVATE tomlplusplus::tomlplusplus)
target_compile_definitions(rheodrum_data PUBLIC RHEODRUM_VERSION="${PROJECT_VERSION}")

add_library(rheodrum_engine STATIC
  engine/Checkpoint.cpp
  engine/Drift.cpp
  engine/LatticeFill.cpp
  engine/NeighbourList.cpp
  engine/System.cpp
  parallel/TeamGovernor.cpp
)
target_include_directories(rheodrum_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/engine ${CMAKE_CURRENT_SOURCE_DIR}/parallel)
target_link_libraries(rheodrum_engine PUBLIC OpenMP::OpenMP_CXX PRIVATE rheodrum_data)

add_library(rheodrum_dem STATIC
  app/CaseConfig.cpp
  app/ContactExperiment.cpp
  app/Progress.cpp
  app/Run.cpp
  app/RunShared.cpp
  app/PhaseDriver.cpp
  app/SnapshotCapture.cpp
  app/Steadiness.cpp
)
target_include_directories(rheodrum_dem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/app)
target_link_libraries(rheodrum_dem PUBLIC rheodrum_engine rheodrum_data PRIVATE tomlplusplus::tomlplusplus)
target_compile_definitions(rheodrum_dem PUBLIC
  RHEODRUM_DEFAULT_CASE="${PROJECT_SOURCE_DIR}/cases/drum14rpm/dem.toml")

add_library(rheodrum_lammps STATIC
  lammps/LammpsCollision.cpp
  lammps/LammpsEngine.cpp
  lammps/LammpsFiles.cpp
  lammps/LammpsRun.cpp
)
target_include_directories(rheodrum_lammps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/lammps)
target_link_libraries(rheodrum_lammps PUBLIC rheodrum_dem)

# command/: the `dem` command, above both engines (app/'s and lammps/'s), which never include it.
add_executable(dem command/main.cpp)
target_link_libraries(dem PRIVATE rheodrum_dem rheodrum_lammps CLI11::CLI11)
install(TARGETS dem RUNTIME DESTINATION bin)
# The pair loop vectorises only if a square root need not set errno and a select need not keep
# a floating-point trap of the branch it replaces (neither is ever looked at here).
set_source_files_properties(engine/System.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
# Drift.cpp: no contracted multiply-adds, so that its vector and scalar code give the same bits
# (Drift.hpp); no errno or traps, so that its selects vectorise.
set_source_files_properties(engine/Drift.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno;-fno-trapping-math")

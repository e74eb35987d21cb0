# compare: fits of the friction laws to the DEM fields (and DEM against the continuum, to come).
add_library(rheodrum_compare STATIC src/LeastSquaresFit.cpp src/FrictionFits.cpp)
target_include_directories(rheodrum_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/continuum/muI)
target_link_libraries(rheodrum_compare PUBLIC rheodrum_dem Eigen3::Eigen)

add_executable(compare src/main.cpp)
target_link_libraries(compare PRIVATE rheodrum_compare CLI11::CLI11)
install(TARGETS compare RUNTIME DESTINATION bin)

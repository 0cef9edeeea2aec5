find_package(Ceres REQUIRED)
add_library(torsion_ceres_refine ceres_refine.cpp)
target_include_directories(torsion_ceres_refine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(torsion_ceres_refine PUBLIC torsion::core PRIVATE Ceres::ceres)

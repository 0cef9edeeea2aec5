find_package(Ceres REQUIRED)
add_library(torsion_ceres_refine ceres_refine.cpp)
target_include_directories(torsion_ceres_refine PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/torsion/plugins>)
set_target_properties(torsion_ceres_refine PROPERTIES EXPORT_NAME ceres_refine)
target_link_libraries(torsion_ceres_refine PUBLIC torsion::core PRIVATE Ceres::ceres)

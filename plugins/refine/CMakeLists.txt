# Front refinement: the driver over a front and its two local solvers, Ceres (Levenberg–Marquardt)
# and NLopt (SLSQP, COBYLA).
find_package(Ceres REQUIRED)
find_package(NLopt REQUIRED)
add_library(torsion_refine front_refinement.cpp ceres_refine.cpp nlopt_refine.cpp)
target_include_directories(torsion_refine PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/torsion/plugins>)
set_target_properties(torsion_refine PROPERTIES EXPORT_NAME refine)
target_link_libraries(torsion_refine PUBLIC torsion::core PRIVATE Ceres::ceres NLopt::nlopt)

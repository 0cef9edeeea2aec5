add_library(torsion_sobol sobol.cpp)
target_include_directories(torsion_sobol PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/torsion/plugins>)
set_target_properties(torsion_sobol PROPERTIES EXPORT_NAME sobol)
target_link_libraries(torsion_sobol PUBLIC torsion::core PRIVATE Boost::headers)

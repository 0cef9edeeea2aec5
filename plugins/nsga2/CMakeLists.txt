add_library(torsion_nsga2 nsga2.cpp)
target_include_directories(torsion_nsga2 PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/torsion/plugins>)
set_target_properties(torsion_nsga2 PROPERTIES EXPORT_NAME nsga2)
target_link_libraries(torsion_nsga2 PUBLIC torsion::core)

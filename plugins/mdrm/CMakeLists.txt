add_library(torsion_mdrm mdrm.cpp)
target_include_directories(torsion_mdrm PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/torsion/plugins>)
set_target_properties(torsion_mdrm PROPERTIES EXPORT_NAME mdrm)
target_link_libraries(torsion_mdrm PUBLIC torsion::core)

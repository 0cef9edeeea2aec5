# One folder per plugin, each a library with one Register function; torsion_plugins collects them.
add_subdirectory(nsga2)
add_subdirectory(refine)
add_subdirectory(mdrm)
add_subdirectory(sobol)

add_library(torsion_plugins register_plugins.cpp)
add_library(torsion::plugins ALIAS torsion_plugins)
target_include_directories(torsion_plugins PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/torsion/plugins>)
set_target_properties(torsion_plugins PROPERTIES EXPORT_NAME plugins)
target_link_libraries(torsion_plugins PUBLIC torsion::core torsion_nsga2 torsion_refine torsion_mdrm torsion_sobol)

install(TARGETS torsion_plugins torsion_nsga2 torsion_refine torsion_mdrm torsion_sobol
        EXPORT torsionTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ./ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/torsion/plugins
        FILES_MATCHING PATTERN "*.hpp")

add_library(torsion_nsga2 nsga2.cpp)
target_include_directories(torsion_nsga2 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(torsion_nsga2 PUBLIC torsion::core)

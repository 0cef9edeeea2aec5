add_library(torsion_mdrm mdrm.cpp)
target_include_directories(torsion_mdrm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(torsion_mdrm PUBLIC torsion::core)

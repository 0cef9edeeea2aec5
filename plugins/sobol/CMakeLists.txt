add_library(torsion_sobol sobol.cpp)
target_include_directories(torsion_sobol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(torsion_sobol PUBLIC torsion::core PRIVATE Boost::headers)

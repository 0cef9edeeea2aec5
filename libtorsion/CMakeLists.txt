add_library(torsion
  src/error.cpp
  src/model_io.cpp
  src/model.cpp
  src/protocol.cpp
  src/speed_grid.cpp
  src/linear_network.cpp
  src/modes.cpp
  src/steady_state.cpp
  src/transient.cpp
  src/van_loan.cpp
  src/response_solver.cpp
  src/integrator.cpp
  src/evaluator.cpp
  src/problem.cpp
  src/evaluator_problem.cpp
  src/plugin.cpp
  src/study_options.cpp
  src/hypervolume.cpp
  src/pareto.cpp
  src/quadrature.cpp
)
add_library(torsion::torsion ALIAS torsion)
target_include_directories(torsion PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(torsion PUBLIC cxx_std_17)
target_link_libraries(torsion
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE yaml-cpp Boost::headers)
# Complex products and quotients without the C99 NaN/inf recovery (__muldc3 calls): the hot
# loop of the exact solver works on finite numbers only.
set_source_files_properties(src/transient.cpp PROPERTIES COMPILE_OPTIONS
                            "$<$<CXX_COMPILER_ID:GNU>:-fcx-fortran-rules>")

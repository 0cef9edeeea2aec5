# torsion_core: what the plugins see — Problem, the plugin interfaces and their options, Pareto
# tools, quadrature, errors. No model, no solver, no Eigen in its headers.
add_library(torsion_core
  src/error.cpp
  src/problem.cpp
  src/plugin.cpp
  src/option_fields.cpp
  src/study_options.cpp
  src/pareto.cpp
  src/hypervolume.cpp
  src/quadrature.cpp
)
add_library(torsion::core ALIAS torsion_core)
target_include_directories(torsion_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(torsion_core PROPERTIES EXPORT_NAME core)
target_compile_features(torsion_core PUBLIC cxx_std_17)
target_link_libraries(torsion_core PUBLIC Threads::Threads PRIVATE Eigen3::Eigen)

# torsion: models, networks and solvers, the evaluator, and the Problem adapter over it.
add_library(torsion
  src/model_io.cpp
  src/model.cpp
  src/model_structure.cpp
  src/model_pendulums.cpp
  src/model_shafts.cpp
  src/model_modal_damping.cpp
  src/protocol.cpp
  src/speed_by_speed_solver.cpp
  src/speed_grid.cpp
  src/speed_table.cpp
  src/time_profile.cpp
  src/network.cpp
  src/order_analysis.cpp
  src/coupling_law.cpp
  src/modes.cpp
  src/campbell.cpp
  src/steady_state.cpp
  src/steady_grid.cpp
  src/state_modes.cpp
  src/transient.cpp
  src/transient_derivatives.cpp
  src/transient_grid.cpp
  src/van_loan.cpp
  src/solver.cpp
  src/response_solver.cpp
  src/runup.cpp
  src/integrator.cpp
  src/hybrid_system.cpp
  src/regime_bound.cpp
  src/cvodes_integration.cpp
  src/nonlinear_integrator.cpp
  src/time_history.cpp
  src/event_driven.cpp
  src/periodic_orbit.cpp
  src/frequency_response.cpp
  src/evaluator.cpp
  src/exact_history.cpp
  src/evaluator_problem.cpp
  src/analysis.cpp
  src/study.cpp
)
add_library(torsion::torsion ALIAS torsion)
target_link_libraries(torsion
  PUBLIC torsion::core Eigen3::Eigen Threads::Threads
  PRIVATE yaml-cpp Boost::headers SUNDIALS::cvodes_shared SUNDIALS::nvecserial_shared
          SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)
# Complex products and quotients without the C99 NaN/inf recovery (__muldc3 calls): the hot
# loop of the exact solver works on finite numbers only.
set_source_files_properties(src/transient.cpp src/transient_derivatives.cpp PROPERTIES COMPILE_OPTIONS
                            "$<$<CXX_COMPILER_ID:GNU>:-fcx-fortran-rules>")
# The speed loops' AVX2 and AVX-512 variants must round as the baseline one does, so results do
# not depend on the machine (or on the MPI rank's machine): no fused multiply-add contraction.
set_source_files_properties(src/transient_grid.cpp src/steady_grid.cpp PROPERTIES COMPILE_OPTIONS
                            -ffp-contract=off)

install(TARGETS torsion_core torsion EXPORT torsionTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/torsion DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

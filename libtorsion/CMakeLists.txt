# torsion_core: what the plugins see — Problem, the plugin interfaces and their options, Pareto
# tools, quadrature, errors. No model, no solver, no Eigen in its headers.
add_library(torsion_core
  src/core/error.cpp
  src/core/problem.cpp
  src/core/plugin.cpp
  src/core/option_fields.cpp
  src/core/study_options.cpp
  src/core/pareto.cpp
  src/core/hypervolume.cpp
  src/core/quadrature.cpp
  src/core/crank_train.cpp
)
add_library(torsion::core ALIAS torsion_core)
target_include_directories(torsion_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(torsion_core PROPERTIES EXPORT_NAME core)
target_compile_features(torsion_core PUBLIC cxx_std_17)
target_include_directories(torsion_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(torsion_core PUBLIC Threads::Threads PRIVATE Eigen3::Eigen)

# torsion: models, networks and solvers, the evaluator, and the Problem adapter over it.
add_library(torsion
  # laws: a coupling's elastic characteristic and the friction laws, one unit each
  src/laws/coupling_law.cpp
  src/laws/friction_law.cpp
  src/laws/coulomb_friction.cpp
  src/laws/tanh_friction.cpp
  src/laws/lugre_friction.cpp
  # objectives: the kinds of objective, one unit each
  src/objectives/objective_kind.cpp
  src/objectives/std_over_speeds.cpp
  src/objectives/sum_of_parameters.cpp
  # model: the loader, the compiler, the network
  src/model/model_io.cpp
  src/model/model_digest.cpp
  src/model/model_rewrite.cpp
  src/model/model.cpp
  src/model/model_compiler.cpp
  src/model/model_structure.cpp
  src/model/model_pendulums.cpp
  src/model/model_engines.cpp
  src/model/model_shafts.cpp
  src/model/model_modal_damping.cpp
  src/model/protocol.cpp
  src/model/speed_grid.cpp
  src/model/speed_table.cpp
  src/model/time_profile.cpp
  src/model/network.cpp
  src/model/operating_point.cpp
  # solvers: their interface
  src/solvers/solver.cpp
  # solvers/linear: closed forms, Van Loan, Dormand–Prince
  src/solvers/linear/modes.cpp
  src/solvers/linear/steady_state.cpp
  src/solvers/linear/steady_grid.cpp
  src/solvers/linear/state_modes.cpp
  src/solvers/linear/transient.cpp
  src/solvers/linear/transient_derivatives.cpp
  src/solvers/linear/transient_grid.cpp
  src/solvers/linear/van_loan.cpp
  src/solvers/linear/integrator.cpp
  src/solvers/linear/exact_history.cpp
  # solvers/nonlinear: coupling laws, the event-driven march, CVODES, periodic orbits
  src/solvers/nonlinear/hybrid_system.cpp
  src/solvers/nonlinear/regime_bound.cpp
  src/solvers/nonlinear/cvodes_integration.cpp
  src/solvers/nonlinear/nonlinear_integrator.cpp
  src/solvers/nonlinear/nonlinear_ramp.cpp
  src/solvers/nonlinear/event_driven.cpp
  src/solvers/nonlinear/periodic_orbit.cpp
  # analyses: the solver choice, sweeps, run-ups, the evaluator, the analysis and study layers
  src/analyses/speed_by_speed_solver.cpp
  src/analyses/order_analysis.cpp
  src/analyses/campbell.cpp
  src/analyses/response_solver.cpp
  src/analyses/runup.cpp
  src/analyses/time_history.cpp
  src/analyses/order_response.cpp
  src/analyses/frequency_response.cpp
  src/analyses/evaluator.cpp
  src/analyses/evaluator_problem.cpp
  src/analyses/analysis.cpp
  src/analyses/study.cpp
  # calibration: measured order responses and the fit to them (Ceres)
  src/calibration/csv_cells.cpp
  src/calibration/order_data.cpp
  src/calibration/time_data.cpp
  src/calibration/fit_residuals.cpp
  src/calibration/order_residuals.cpp
  src/calibration/time_residuals.cpp
  src/calibration/calibration.cpp
)
add_library(torsion::torsion ALIAS torsion)
# The rooms of src/ include each other's internal headers by room ("solvers/linear/state_modes.hpp");
# they are not installed. Tests reach them through torsion::internal, the one declared way in.
target_include_directories(torsion PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
add_library(torsion_internal INTERFACE)
add_library(torsion::internal ALIAS torsion_internal)
target_include_directories(torsion_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(torsion
  PUBLIC torsion::core Eigen3::Eigen Threads::Threads
  PRIVATE yaml-cpp Boost::headers Ceres::ceres SUNDIALS::cvodes_shared SUNDIALS::nvecserial_shared
          SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)
# Complex products and quotients without the C99 NaN/inf recovery (__muldc3 calls): the hot
# loop of the exact solver works on finite numbers only.
set_source_files_properties(src/solvers/linear/transient.cpp src/solvers/linear/transient_derivatives.cpp PROPERTIES COMPILE_OPTIONS
                            "$<$<CXX_COMPILER_ID:GNU>:-fcx-fortran-rules>")
# The speed loops' AVX2 and AVX-512 variants must round as the baseline one does, so results do
# not depend on the machine (or on the MPI rank's machine): no fused multiply-add contraction.
set_source_files_properties(src/solvers/linear/transient_grid.cpp src/solvers/linear/steady_grid.cpp PROPERTIES COMPILE_OPTIONS
                            -ffp-contract=off)

install(TARGETS torsion_core torsion EXPORT torsionTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/torsion DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

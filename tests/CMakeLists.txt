include(GoogleTest)

# torsion_add_test(name [extra libraries...]): one GoogleTest program per concept.
function(torsion_add_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE torsion::torsion torsion::internal yaml-cpp GTest::gtest_main
                                        ${ARGN})
  target_compile_definitions(${name} PRIVATE
    TORSION_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
    TORSION_SIM="$<TARGET_FILE:torsion-sim>"
    TORSION_OPT="$<TARGET_FILE:torsion-opt>"
    TORSION_GSA="$<TARGET_FILE:torsion-gsa>"
    TORSION_FIT="$<TARGET_FILE:torsion-fit>"
    TORSION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)
endfunction()

torsion_add_test(model_io_test)
torsion_add_test(model_test)
torsion_add_test(fuzz_loader_test)
torsion_add_test(modes_test)
torsion_add_test(operating_point_test)
torsion_add_test(mean_balance_test)
torsion_add_test(steady_state_test)
torsion_add_test(transient_test)
torsion_add_test(integrator_test)
torsion_add_test(nonlinear_integrator_test)
torsion_add_test(event_driven_test)
torsion_add_test(periodic_orbit_test)
torsion_add_test(orbit_verdicts_test)
torsion_add_test(frequency_response_test)
torsion_add_test(coupling_law_test)
torsion_add_test(objective_kind_test)
torsion_add_test(driveline_test)
torsion_add_test(pendulum_test)
torsion_add_test(speed_table_test)
torsion_add_test(runup_test)
torsion_add_test(crank_train_test)
torsion_add_test(engine_test)
torsion_add_test(order_response_test)
torsion_add_test(calibration_test)
torsion_add_test(order_data_test)
torsion_add_test(torsion_fit_test nlohmann_json::nlohmann_json)
add_dependencies(torsion_fit_test torsion-fit torsion-sim)
torsion_add_test(profile_test)
torsion_add_test(evaluator_test)
torsion_add_test(published_designs_test)
torsion_add_test(gradient_test)
torsion_add_test(torsion_sim_test nlohmann_json::nlohmann_json)
add_dependencies(torsion_sim_test torsion-sim)
torsion_add_test(hypervolume_test)
torsion_add_test(pareto_test)
torsion_add_test(study_options_test)
torsion_add_test(nsga2_test torsion::plugins)
torsion_add_test(refine_test torsion::plugins)
torsion_add_test(study_test torsion::plugins)
add_dependencies(study_test torsion-opt)
torsion_add_test(torsion_opt_test nlohmann_json::nlohmann_json)
add_dependencies(torsion_opt_test torsion-sim torsion-opt)
torsion_add_test(quadrature_test)
torsion_add_test(mdrm_test torsion::plugins)
torsion_add_test(sobol_test torsion::plugins)
torsion_add_test(sensitivity_psptstmf_test torsion::plugins nlohmann_json::nlohmann_json)
add_dependencies(sensitivity_psptstmf_test torsion-gsa)
torsion_add_test(resume_test nlohmann_json::nlohmann_json)
add_dependencies(resume_test torsion-opt)
torsion_add_test(fuzz_regressions_test)
torsion_add_test(hostile_inputs_test)
add_dependencies(hostile_inputs_test torsion-sim torsion-opt torsion-gsa)
torsion_add_test(interrupt_cleanup_test torsion_app)
torsion_add_test(flag_values_test)
add_dependencies(flag_values_test torsion-sim torsion-opt torsion-gsa torsion-fit)

# The installed CMake package, used by an out-of-tree project (examples/consumer). Not under
# sanitizers: the consumer is built with plain flags.
if(NOT TORSION_SANITIZE AND NOT TORSION_FUZZ)
  add_test(NAME InstalledPackage.ConsumerBuildsAndAgreesWithTorsionSim
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(InstalledPackage.ConsumerBuildsAndAgreesWithTorsionSim PROPERTIES TIMEOUT 600)
endif()

# The JSON Schema of the model format: current copy in docs/, shipped models valid, malformed
# ones refused at their key (python3-jsonschema, python3-yaml from Debian).
# The library's rooms (libtorsion/src/*/) include one way only: down.
add_test(NAME Layers.IncludesGoDownOnly
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_layers.py)

add_test(NAME ModelSchema.ShippedModelsValidMalformedRefused
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/model_schema_test.py
                 $<TARGET_FILE:torsion-sim> ${PROJECT_SOURCE_DIR}/models
                 ${PROJECT_SOURCE_DIR}/docs/model.schema.json)

# docs/reference/model.md and cli.md are made from the loader's key tables and the programs'
# option tables; a key or flag added without regenerating them fails here.
add_test(NAME Docs.ReferenceIsCurrent
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/reference_docs.py
                 ${PROJECT_BINARY_DIR} --check)

# Every relative link of README.md and docs/ leads to a file and, with #anchor, a heading.
add_test(NAME Docs.LinksResolve
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs_links_test.py
                 ${PROJECT_SOURCE_DIR})

# The API reference (Doxygen, the `docs` target): any warning fails it.
if(TARGET docs)
  add_test(NAME Docs.ApiReferenceWithoutWarnings
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target docs)
endif()

# The Python module (python/) under pytest: against torsion-sim, torsion-opt and torsion-gsa.
if(TARGET _torsion)
  add_test(NAME Python.ModuleAgreesWithTheApps
           COMMAND ${Python_EXECUTABLE} -m pytest -q -s -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python)
  # The documentation's shell blocks marked runnable (README.md, docs/guide/): some use the
  # Python module.
  add_test(NAME Docs.RunnableBlocks
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs_blocks_test.py
                   ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(Docs.RunnableBlocks PROPERTIES TIMEOUT 900)
  set_tests_properties(Python.ModuleAgreesWithTheApps PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;TORSION_BUILD_DIR=${PROJECT_BINARY_DIR};TORSION_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    TIMEOUT 900)
endif()

# MPI (apps/common/mpi_session): mpirun -n 3 against one process, resume across rank counts, a
# killed worker.
if(TORSION_MPI)
  add_test(NAME Mpi.RanksGiveTheSameResults
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi_test.py ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(Mpi.RanksGiveTheSameResults PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
endif()

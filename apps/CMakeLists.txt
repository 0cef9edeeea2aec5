# Shared by the command-line programs: argument helpers, policies, the folder lock, atomic
# result files, gnuplot plots drawn in the background, temporaries removed on SIGINT/SIGTERM.
add_library(torsion_app STATIC common/app_support.cpp common/folder_lock.cpp common/plots.cpp
            common/mpi_session.cpp common/interrupt_cleanup.cpp)
target_include_directories(torsion_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(torsion_app PUBLIC torsion::torsion CLI11::CLI11 nlohmann_json::nlohmann_json)
if(TORSION_MPI)
  target_link_libraries(torsion_app PUBLIC MPI::MPI_CXX)
  target_compile_definitions(torsion_app PRIVATE TORSION_WITH_MPI=1)
endif()

add_executable(torsion-sim torsion_sim.cpp sim/modal_views.cpp sim/runup_view.cpp
               sim/frequency_response_view.cpp sim/order_response_view.cpp
               sim/excitation_view.cpp)
target_link_libraries(torsion-sim PRIVATE torsion_app)

# torsion-opt, by job: planning and the folder guard, running a study, writing its results, the
# comparison of several models.
add_executable(torsion-opt torsion_opt.cpp opt/study_model.cpp opt/study_plan.cpp opt/study_run.cpp
               opt/study_outputs.cpp opt/comparison.cpp)
target_include_directories(torsion-opt PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/opt)
target_link_libraries(torsion-opt PRIVATE torsion_app torsion::plugins)

add_executable(torsion-gsa torsion_gsa.cpp gsa/gsa_outputs.cpp)
target_include_directories(torsion-gsa PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/gsa)
target_link_libraries(torsion-gsa PRIVATE torsion_app torsion::plugins)

# torsion-fit; a fit's set-up and record are a library of their own, shared with the Python
# module's Model.fit.
add_library(torsion_fit_record STATIC fit/fit_record.cpp fit/fit_setup.cpp)
target_include_directories(torsion_fit_record PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/fit)
target_link_libraries(torsion_fit_record PUBLIC torsion_app)
add_executable(torsion-fit torsion_fit.cpp fit/fit_outputs.cpp)
target_link_libraries(torsion-fit PRIVATE torsion_fit_record)

install(TARGETS torsion-sim torsion-opt torsion-gsa torsion-fit RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

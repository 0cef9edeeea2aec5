add_executable(torsion_bench torsion_bench.cpp)
target_link_libraries(torsion_bench PRIVATE torsion::torsion benchmark::benchmark yaml-cpp)
target_compile_definitions(torsion_bench PRIVATE TORSION_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
# The published designs (models/published/designs.yaml) through the tests' reader.
target_include_directories(torsion_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# A plain loop of evaluations, to count instructions under callgrind (see the file).
add_executable(evaluate_loop evaluate_loop.cpp)
target_link_libraries(evaluate_loop PRIVATE torsion::torsion yaml-cpp)
target_include_directories(evaluate_loop PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# Coupling laws: the event-driven exact solver against the integrator (see the file).
add_executable(nonlinear_bench nonlinear_bench.cpp)
target_link_libraries(nonlinear_bench PRIVATE torsion::torsion benchmark::benchmark)
target_compile_definitions(nonlinear_bench PRIVATE TORSION_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")

# Calibration: the fit of psptsTMF's couplings to order data, exact Jacobian against differences.
add_executable(calibration_bench calibration_bench.cpp)
target_link_libraries(calibration_bench PRIVATE torsion::torsion torsion::internal benchmark::benchmark yaml-cpp)
target_compile_definitions(calibration_bench PRIVATE TORSION_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
target_include_directories(calibration_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)

add_executable(engine_bench engine_bench.cpp)
target_link_libraries(engine_bench PRIVATE torsion::torsion benchmark::benchmark yaml-cpp)
target_compile_definitions(engine_bench PRIVATE TORSION_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")

add_executable(torsion_bench torsion_bench.cpp)
target_link_libraries(torsion_bench PRIVATE torsion::torsion benchmark::benchmark)
target_compile_definitions(torsion_bench PRIVATE TORSION_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")

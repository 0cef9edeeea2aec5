# libFuzzer target for the model loader (clang only): configure with
#   CXX=clang++-14 cmake -B build-fuzz -DTORSION_FUZZ=ON
add_executable(model_loader_fuzzer model_loader_fuzzer.cpp)
target_link_libraries(model_loader_fuzzer PRIVATE torsion::torsion)
target_link_options(model_loader_fuzzer PRIVATE -fsanitize=fuzzer)

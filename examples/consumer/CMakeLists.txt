# A C++ project that uses an installed libtorsion:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<install prefix>
cmake_minimum_required(VERSION 3.18)
project(torsion_consumer LANGUAGES CXX)
find_package(torsion 0.1 REQUIRED)
add_executable(evaluate_design evaluate_design.cpp)
target_link_libraries(evaluate_design PRIVATE torsion::torsion)

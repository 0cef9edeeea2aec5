cmake_minimum_required(VERSION 3.18)
project(libtorsion VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the solvers are the product, and a Debug build is ~20x slower.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TORSION_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TORSION_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(TORSION_NATIVE "Tune for this machine (-march=native); not portable" OFF)
option(TORSION_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TORSION_FUZZ "Build the libFuzzer targets (clang; implies sanitizers)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

add_compile_options(-Wall -Wextra -Wpedantic)
# -fno-math-errno lets GCC vectorize loops that call std::sqrt; it changes no result
# (unlike -ffast-math): GCC 12 does not vectorize a loop with std::sqrt without it.
add_compile_options(-fno-math-errno)
if(TORSION_NATIVE)
  add_compile_options(-march=native)
  add_compile_definitions(TORSION_NATIVE_BUILD=1)
endif()
if(TORSION_SANITIZE OR TORSION_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # Sanitized code runs ~30× slower: the longest tests use coarser grids there (same checks).
  add_compile_definitions(TORSION_SANITIZED=1)
endif()
if(TORSION_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
find_package(Boost 1.70 REQUIRED)            # header-only: Boost.Odeint
find_package(SUNDIALS 6 REQUIRED CONFIG)     # CVODES: the integrator of nonlinear networks
find_package(Ceres REQUIRED)                 # Levenberg–Marquardt: calibration, the Ceres refinement
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

# The Python module, when Python's development files and pybind11 are there (the set-up script
# installs them). Its static libraries then need position-independent code. Not under the
# sanitizers: Debian's python3 does not load an ASan-instrumented module.
option(TORSION_PYTHON "Build the Python module (pybind11)" ON)
if(TORSION_SANITIZE OR TORSION_FUZZ)
  set(TORSION_PYTHON OFF)
endif()
if(TORSION_PYTHON)
  set(PYBIND11_FINDPYTHON ON)
  # Debian's interpreter (its python3-numpy, python3-pytest), not one earlier on PATH.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(pybind11 2.6 CONFIG QUIET)
  if(pybind11_FOUND)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  else()
    message(STATUS "pybind11 not found: no Python module (scripts/setup-debian.sh installs it)")
  endif()
endif()

# MPI for torsion-opt and torsion-gsa (`mpirun -n N ...`): on when Open MPI is installed.
# (Not under the sanitizers: Open MPI's own allocations would drown the leak reports.)
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND AND NOT TORSION_SANITIZE AND NOT TORSION_FUZZ)
  option(TORSION_MPI "Distribute studies over MPI ranks" ON)
else()
  option(TORSION_MPI "Distribute studies over MPI ranks" OFF)
endif()
if(TORSION_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "TORSION_MPI=ON but no MPI found (libopenmpi-dev, openmpi-bin)")
endif()

add_subdirectory(libtorsion)

# The API reference of the public headers: `cmake --build build --target docs` writes
# build/docs/api/html/. A warning fails it (Docs.ApiReferenceWithoutWarnings runs it).
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(DOXYGEN_PROJECT_NAME libtorsion)
  set(DOXYGEN_PROJECT_BRIEF "Torsional-vibration simulation and optimization of drivetrains")
  set(DOXYGEN_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/docs/api)
  set(DOXYGEN_STRIP_FROM_PATH ${PROJECT_SOURCE_DIR}/libtorsion/include)
  set(DOXYGEN_STRIP_FROM_INC_PATH ${PROJECT_SOURCE_DIR}/libtorsion/include)
  set(DOXYGEN_EXCLUDE_SYMBOLS torsion::internal)  # Model's compiled parts: @cond INTERNAL
  set(DOXYGEN_GENERATE_LATEX NO)
  set(DOXYGEN_HAVE_DOT NO)
  set(DOXYGEN_QUIET YES)
  set(DOXYGEN_WARN_IF_UNDOCUMENTED YES)  # every public class, function and member
  set(DOXYGEN_WARN_AS_ERROR FAIL_ON_WARNINGS)
  doxygen_add_docs(docs ${PROJECT_SOURCE_DIR}/libtorsion/include/torsion
                   COMMENT "API reference (Doxygen) into ${PROJECT_BINARY_DIR}/docs/api")
endif()
add_subdirectory(plugins)
add_subdirectory(apps)
if(TORSION_PYTHON AND pybind11_FOUND)
  add_subdirectory(python)
endif()

# The installed package: `cmake --install build --prefix DIR`, then find_package(torsion) gives
# torsion::torsion, torsion::core, torsion::plugins (and one target per plugin).
include(CMakePackageConfigHelpers)
set(TORSION_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/torsion)
install(EXPORT torsionTargets NAMESPACE torsion:: DESTINATION ${TORSION_CMAKE_DIR})
configure_package_config_file(cmake/torsionConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/torsionConfig.cmake
                              INSTALL_DESTINATION ${TORSION_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/torsionConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/torsionConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/torsionConfigVersion.cmake
        DESTINATION ${TORSION_CMAKE_DIR})
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/torsion/models)

if(TORSION_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(TORSION_FUZZ)
  add_subdirectory(fuzz)
endif()
if(TORSION_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

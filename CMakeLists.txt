cmake_minimum_required(VERSION 3.20)
project(smctune VERSION 0.1.0 LANGUAGES CXX)

# smctune: tuning of decoupled terminal sliding-mode controllers (see README.md).
# Every dependency is a Debian package found through find_package; nothing is fetched.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Never -ffast-math: it turns std::isfinite into `true`, and the simulator's status
# (non-finite, fell) depends on it.
string(FIND "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE}" "fast-math" _fast_math)
if(NOT _fast_math EQUAL -1)
  message(FATAL_ERROR "smctune must not be built with -ffast-math")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(Ceres REQUIRED)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost 1.71 REQUIRED)   # header-only: Boost.Math quadrature
find_package(Catch2 2 REQUIRED)
# xsimd (Debian's libxsimd-dev, header-only): its exported CMake target links an `xtl`
# target Debian does not ship, so only its include directory is used.
find_path(XSIMD_INCLUDE_DIR xsimd/xsimd.hpp REQUIRED)

set(SMCTUNE_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# Objectives: per-trajectory accumulators and ensemble reducers, no I/O (objectives/).
file(GLOB_RECURSE SMCTUNE_OBJECTIVE_SOURCES CONFIGURE_DEPENDS objectives/*.cpp)
add_library(smctune_objectives STATIC ${SMCTUNE_OBJECTIVE_SOURCES})
target_include_directories(smctune_objectives PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(smctune_objectives PRIVATE ${SMCTUNE_WARNINGS})
set_target_properties(smctune_objectives PROPERTIES LINKER_LANGUAGE CXX)

# The library: models, controller, simulator, study files, tuning, fitting, reports.
file(GLOB_RECURSE SMCTUNE_LIB_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER SMCTUNE_LIB_SOURCES EXCLUDE REGEX "/src/cli/")
add_library(smctune_lib STATIC ${SMCTUNE_LIB_SOURCES})
set_target_properties(smctune_lib PROPERTIES OUTPUT_NAME smctune)
add_library(smctune::smctune ALIAS smctune_lib)
target_include_directories(smctune_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(smctune_lib PRIVATE ${SMCTUNE_WARNINGS})
target_compile_definitions(smctune_lib PUBLIC SMCTUNE_VERSION="${PROJECT_VERSION}")
target_link_libraries(smctune_lib PUBLIC
  smctune_objectives Eigen3::Eigen NLopt::nlopt Ceres::ceres TBB::tbb
  tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json Boost::boost)
target_include_directories(smctune_lib PRIVATE ${XSIMD_INCLUDE_DIR})
# The batch backend's per-width kernels (docs/batch-backend.md): only these files get
# wide-vector flags; the binary picks the widest one the CPU runs at run time, so the
# default build runs on any x86-64. -ffp-contract=off: no fused multiply-adds the scalar
# maths does not have.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  set_source_files_properties(src/sim/batch_kernel_avx512.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx512f;-mavx512cd;-mavx512dq;-mavx512bw;-ffp-contract=off")
  set_source_files_properties(src/sim/batch_kernel_avx2.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx2;-mfma;-ffp-contract=off")
  set_source_files_properties(src/sim/batch_kernel_sse2.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
endif()

# Hand-written reference loop of the paper scenario (tests/bench/): the yardstick that
# `smctune bench` measures the library against.
add_library(smctune_tight_loop STATIC tests/bench/tight_loop.cpp)
target_include_directories(smctune_tight_loop PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tests/bench)

# The command-line tool.
file(GLOB_RECURSE SMCTUNE_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(smctune ${SMCTUNE_CLI_SOURCES})
target_compile_options(smctune PRIVATE ${SMCTUNE_WARNINGS})
target_link_libraries(smctune PRIVATE smctune_lib smctune_tight_loop CLI11::CLI11)

# Tests: one Catch2 executable, one file per unit, registered test case by test case.
enable_testing()
include(Catch)
file(GLOB_RECURSE SMCTUNE_TEST_SOURCES CONFIGURE_DEPENDS tests/*_test.cpp tests/support/*.cpp)
add_executable(smctune_tests tests/catch_main.cpp ${SMCTUNE_TEST_SOURCES})
target_include_directories(smctune_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
target_link_libraries(smctune_tests PRIVATE smctune_lib smctune_tight_loop Catch2::Catch2)
target_compile_definitions(smctune_tests PRIVATE
  SMCTUNE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  SMCTUNE_CLI_PATH="$<TARGET_FILE:smctune>")
add_dependencies(smctune_tests smctune)
catch_discover_tests(smctune_tests WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})

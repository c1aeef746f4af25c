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
# MPI ranks (docs/cluster.md): optional, on by default when an MPI is found.
option(SMCTUNE_WITH_MPI "distribute evaluations over MPI ranks when MPI is found" ON)
if(SMCTUNE_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
set(SMCTUNE_MPI_ENABLED OFF)
if(SMCTUNE_WITH_MPI AND MPI_CXX_FOUND)
  set(SMCTUNE_MPI_ENABLED ON)
endif()
message(STATUS "smctune: MPI ranks ${SMCTUNE_MPI_ENABLED}")

set(SMCTUNE_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# Objectives: per-trajectory accumulators and ensemble reducers, no I/O (objectives/).
file(GLOB_RECURSE SMCTUNE_OBJECTIVE_SOURCES CONFIGURE_DEPENDS objectives/*.cpp)
add_library(smctune_objectives STATIC ${SMCTUNE_OBJECTIVE_SOURCES})
target_include_directories(smctune_objectives PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(smctune_objectives PRIVATE ${SMCTUNE_WARNINGS})
set_target_properties(smctune_objectives PROPERTIES LINKER_LANGUAGE CXX)

# The library: models, controller, simulator, study files, tuning, fitting, reports.
file(GLOB_RECURSE SMCTUNE_LIB_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER SMCTUNE_LIB_SOURCES EXCLUDE REGEX "/src/cli/")
# One of the two implementations of evaluate/rank_distribution.hpp.
if(SMCTUNE_MPI_ENABLED)
  list(FILTER SMCTUNE_LIB_SOURCES EXCLUDE REGEX "/rank_distribution_serial\\.cpp$")
else()
  list(FILTER SMCTUNE_LIB_SOURCES EXCLUDE REGEX "/rank_distribution_mpi\\.cpp$")
endif()
add_library(smctune_lib STATIC ${SMCTUNE_LIB_SOURCES})
set_target_properties(smctune_lib PROPERTIES OUTPUT_NAME smctune)
add_library(smctune::smctune ALIAS smctune_lib)
target_include_directories(smctune_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(smctune_lib PRIVATE ${SMCTUNE_WARNINGS})
target_compile_definitions(smctune_lib PUBLIC SMCTUNE_VERSION="${PROJECT_VERSION}")
target_link_libraries(smctune_lib PUBLIC
  smctune_objectives Eigen3::Eigen NLopt::nlopt Ceres::ceres TBB::tbb
  tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json Boost::boost)
if(SMCTUNE_MPI_ENABLED)
  target_link_libraries(smctune_lib PRIVATE MPI::MPI_CXX)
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
list(FILTER SMCTUNE_TEST_SOURCES EXCLUDE REGEX "/tests/mpi/")
add_executable(smctune_tests tests/catch_main.cpp ${SMCTUNE_TEST_SOURCES})
target_include_directories(smctune_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
target_link_libraries(smctune_tests PRIVATE smctune_lib smctune_tight_loop Catch2::Catch2)
target_compile_definitions(smctune_tests PRIVATE
  SMCTUNE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  SMCTUNE_CLI_PATH="$<TARGET_FILE:smctune>")
add_dependencies(smctune_tests smctune)
catch_discover_tests(smctune_tests WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})

# Multi-rank end-to-end tests (tests/mpi/): `mpirun -np 2` against one process. Their own
# executable so that each test carries a timeout (a hang is a failure, not a stuck CI).
if(SMCTUNE_MPI_ENABLED)
  find_program(SMCTUNE_MPIEXEC NAMES mpirun mpiexec HINTS ${MPIEXEC_EXECUTABLE})
  file(GLOB SMCTUNE_MPI_TEST_SOURCES CONFIGURE_DEPENDS tests/mpi/*_test.cpp)
  add_executable(smctune_mpi_tests tests/catch_main.cpp ${SMCTUNE_MPI_TEST_SOURCES} tests/support/cli_runner.cpp)
  target_include_directories(smctune_mpi_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  target_link_libraries(smctune_mpi_tests PRIVATE smctune_lib Catch2::Catch2)
  target_compile_definitions(smctune_mpi_tests PRIVATE
    SMCTUNE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    SMCTUNE_CLI_PATH="$<TARGET_FILE:smctune>"
    SMCTUNE_MPIRUN="${SMCTUNE_MPIEXEC}")
  add_dependencies(smctune_mpi_tests smctune)
  catch_discover_tests(smctune_mpi_tests WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                       PROPERTIES TIMEOUT 300 LABELS mpi)
endif()

cmake_minimum_required(VERSION 3.20)
project(smctune VERSION 0.1.0 LANGUAGES CXX)

# smctune: tuning of decoupled terminal sliding-mode controllers (see README.md).
# Every dependency is a Debian package found through find_package; nothing is fetched.
#
# Module layering: one static library per module, dependencies one way only (an arrow
# reads "may include"):
#
#   cli -> report -> analysis -> study -> tune -> fit -> scenario
#                             tune -> evaluate -> scenario -> sim -> {control, objectives} -> model -> util
#
#   util        seed mixing and hashing, RuleViolation, StudyError, argument errors
#   model       plants (cart-pendulum, overhead crane)
#   control     surfaces, reaching laws, observer, controller
#   objectives  per-trajectory metrics, ensemble reducers, weighted cost (objectives/)
#   sim         RK4 closed loop, disturbances, reaching time, settings of [reach]
#   scenario    scenario-set specs and their resolution
#   evaluate    the evaluator (TBB), [objective] spec, evaluation inputs
#   fit         reaching-time models and the gain surrogate (Ceres), [fit] settings
#   tune        parameter space, NLopt and pagmo tuner, Pareto fronts, [tune] and [pareto] settings
#   study       the study file: TOML -> typed settings (toml++ is private to it)
#   analysis    what reports show, computed: a run folder read back and checked, its
#               scenarios resolved and responses re-simulated, the paper reproduction
#   report      formats typed results: JSON, CSV, Markdown, figures, the evaluation log file
#   cli         the smctune executable, provenance
#
# Each module sees only its own headers and those of the modules below it: its include
# root (build/layers/<module>/) holds a link per visible module and nothing else, so an
# upward include ("study/..." from sim/) is a compile error, not a convention.

set(CMAKE_CXX_STANDARD 20)
# No run path in the binaries: every shared library they need is in the system's library
# directories (this project builds only static ones). CMake would otherwise add Open MPI's
# private lib directory with an empty entry after it ("openmpi/lib:"), i.e. the current
# directory, searched for every library at every start (a library planted in the working
# directory would be loaded) and some 300 failed opens per start.
set(CMAKE_SKIP_BUILD_RPATH ON)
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
find_package(Pagmo REQUIRED)       # multi-objective fronts (NSGA-II, MOEA/D, hypervolume), tune stages
# pagmo's shared library initialises ~16 MB of benchmark-problem tables (CEC 2013/2014)
# at load time: about 60 ms of page faults and copies before main(), on every smctune
# command, which dominates a short `evaluate`. Its static archive (Debian ships
# libpagmo.a) pulls in only the algorithms smctune uses. The installed package still
# names Pagmo::pagmo, and so does a shared object that links the library (a target with
# the property SMCTUNE_SHARED_PAGMO: the Python module), since libpagmo.a is not
# position independent.
option(SMCTUNE_STATIC_PAGMO "link pagmo's static archive when it is available" ON)
set(SMCTUNE_PAGMO Pagmo::pagmo)
if(SMCTUNE_STATIC_PAGMO)
  get_target_property(_pagmo_includes Pagmo::pagmo INTERFACE_INCLUDE_DIRECTORIES)
  find_library(SMCTUNE_PAGMO_ARCHIVE NAMES libpagmo.a HINTS ${_pagmo_includes}/../lib)
  if(SMCTUNE_PAGMO_ARCHIVE)
    find_package(Boost 1.71 REQUIRED COMPONENTS serialization)
    add_library(smctune_pagmo_static STATIC IMPORTED)
    set_target_properties(smctune_pagmo_static PROPERTIES
      IMPORTED_LOCATION ${SMCTUNE_PAGMO_ARCHIVE}
      INTERFACE_INCLUDE_DIRECTORIES "${_pagmo_includes}"
      INTERFACE_COMPILE_FEATURES cxx_std_17
      INTERFACE_LINK_LIBRARIES "Threads::Threads;Boost::boost;Boost::serialization;Eigen3::Eigen;TBB::tbb")
    set(SMCTUNE_PAGMO
      $<BUILD_INTERFACE:$<IF:$<BOOL:$<TARGET_PROPERTY:SMCTUNE_SHARED_PAGMO>>,Pagmo::pagmo,smctune_pagmo_static>>
      $<INSTALL_INTERFACE:Pagmo::pagmo>)
  endif()
endif()
message(STATUS "smctune: pagmo ${SMCTUNE_PAGMO_ARCHIVE}")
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
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# xsimd (Debian's libxsimd-dev, header-only): its exported CMake target links an `xtl`
# target Debian does not ship, so only its include directory is used.
find_path(XSIMD_INCLUDE_DIR xsimd/xsimd.hpp REQUIRED)

set(SMCTUNE_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# ---- modules ----------------------------------------------------------------------
set(SMCTUNE_LAYERS ${CMAKE_CURRENT_BINARY_DIR}/layers)

# The layering check of every header, not only those a .cpp of their module reaches: the
# headers that no file of their own module includes (the roots of the module's include
# graph: model/plant_model.hpp, control/decoupled_terminal_smc.hpp, ...) are compiled
# alone, each in a generated translation unit, inside the module's include root. Every
# other header of the module is included by one of those or by a module .cpp, so it is
# compiled inside that root too: an include of a module above its own (say
# "sim/simulation.hpp" in model/cart_pendulum.hpp) fails the build wherever it is. At
# -O0: only the parse is wanted. The sanitized build, which would only repeat it, turns it
# off.
option(SMCTUNE_HEADER_CHECK "compile every module header alone in its module's include root" ON)

# smctune_module(<name> [DEPENDS modules...] [PUBLIC libs...] [PRIVATE libs...]):
# the target smctune_<name> from src/<name>/*.cpp (objectives/ for objectives), linked
# PUBLIC to the modules it depends on, with an include root that exposes exactly the
# module and everything below it.
function(smctune_module name)
  cmake_parse_arguments(M "" "" "DEPENDS;PUBLIC;PRIVATE" ${ARGN})
  if(name STREQUAL "objectives")
    set(dir ${CMAKE_CURRENT_SOURCE_DIR}/objectives)
  else()
    set(dir ${CMAKE_CURRENT_SOURCE_DIR}/src/${name})
  endif()
  set(visible ${name})
  foreach(dep IN LISTS M_DEPENDS)
    get_property(below GLOBAL PROPERTY SMCTUNE_VISIBLE_${dep})
    list(APPEND visible ${below})
  endforeach()
  list(REMOVE_DUPLICATES visible)
  set_property(GLOBAL PROPERTY SMCTUNE_VISIBLE_${name} ${visible})
  set_property(GLOBAL PROPERTY SMCTUNE_DIR_${name} ${dir})
  set(root ${SMCTUNE_LAYERS}/${name})
  file(REMOVE_RECURSE ${root})
  file(MAKE_DIRECTORY ${root})
  foreach(module IN LISTS visible)
    get_property(module_dir GLOBAL PROPERTY SMCTUNE_DIR_${module})
    file(CREATE_LINK ${module_dir} ${root}/${module} SYMBOLIC)
  endforeach()
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  set(deps)
  foreach(dep IN LISTS M_DEPENDS)
    list(APPEND deps smctune_${dep})
  endforeach()
  if(sources)
    add_library(smctune_${name} STATIC ${sources})
    target_include_directories(smctune_${name} PUBLIC $<BUILD_INTERFACE:${root}>
                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/smctune>)
    target_compile_options(smctune_${name} PRIVATE ${SMCTUNE_WARNINGS})
    target_link_libraries(smctune_${name} PUBLIC ${deps} ${M_PUBLIC} PRIVATE ${M_PRIVATE})
  else()
    add_library(smctune_${name} INTERFACE)
    target_include_directories(smctune_${name} INTERFACE $<BUILD_INTERFACE:${root}>
                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/smctune>)
    target_link_libraries(smctune_${name} INTERFACE ${deps} ${M_PUBLIC})
  endif()
  add_library(smctune::${name} ALIAS smctune_${name})
  if(SMCTUNE_HEADER_CHECK)
    file(GLOB headers CONFIGURE_DEPENDS ${dir}/*.hpp)
    set(module_text "")
    foreach(file IN LISTS headers sources)
      file(READ ${file} text)
      string(APPEND module_text "${text}")
    endforeach()
    # Which headers are roots follows the include lines: an edit re-runs the configure.
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${headers} ${sources})
    set(checks)
    foreach(header IN LISTS headers)
      get_filename_component(stem ${header} NAME_WE)
      string(FIND "${module_text}" "#include \"${name}/${stem}.hpp\"" included)
      if(NOT included EQUAL -1)
        continue()  # reached from a root or a .cpp of the module, inside the same root
      endif()
      set(unit ${CMAKE_CURRENT_BINARY_DIR}/header_check/${name}/${stem}.cpp)
      file(CONFIGURE OUTPUT ${unit} CONTENT "// ${name}/${stem}.hpp alone in the ${name} include root (layering check)\n#include \"${name}/${stem}.hpp\"\n")
      list(APPEND checks ${unit})
    endforeach()
    if(checks)
      add_library(smctune_${name}_header_check OBJECT ${checks})
      target_link_libraries(smctune_${name}_header_check PRIVATE smctune_${name})
      target_compile_options(smctune_${name}_header_check PRIVATE ${SMCTUNE_WARNINGS} -O0)
    endif()
  endif()
  # Installed as smctune::<name> (lib/libsmctune_<name>.a, include/smctune/<name>/*.hpp).
  set_target_properties(smctune_${name} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS smctune_${name} EXPORT smctuneTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/smctune/${name} FILES_MATCHING PATTERN "*.hpp")
endfunction()

smctune_module(util)
target_compile_definitions(smctune_util PUBLIC SMCTUNE_VERSION="${PROJECT_VERSION}")
target_compile_features(smctune_util PUBLIC cxx_std_20)  # every module, and a user's program, is C++20
smctune_module(model DEPENDS util)
smctune_module(control DEPENDS model)
smctune_module(objectives DEPENDS util)
smctune_module(sim DEPENDS control objectives PUBLIC Boost::boost)
# The batch backend's per-width kernels (docs/batch-backend.md): only these files get
# wide-vector flags; the binary picks the widest one the CPU runs at run time, so the
# default build runs on any x86-64. -ffp-contract=off: the compiler fuses no
# multiply-add, so every width runs the same per-lane arithmetic.
target_include_directories(smctune_sim PRIVATE ${XSIMD_INCLUDE_DIR})
# The batch widths compiled in (default all four; `make sanitize` builds one, SSE2's,
# since each kernel takes minutes under AddressSanitizer and the kernels share one source).
# Width 16 needs 8: the evaluator runs a width-16 set's partial batches at 8 lanes.
set(SMCTUNE_BATCH_WIDTHS "16;8;4;2" CACHE STRING "batch kernel widths to compile (subset of 16;8;4;2; 16 needs 8)")
if("16" IN_LIST SMCTUNE_BATCH_WIDTHS AND NOT "8" IN_LIST SMCTUNE_BATCH_WIDTHS)
  message(FATAL_ERROR "SMCTUNE_BATCH_WIDTHS=${SMCTUNE_BATCH_WIDTHS}: width 16 needs width 8 (a width-16 set runs its partial batches at 8 lanes)")
endif()
foreach(width 16 8 4 2)
  if(NOT width IN_LIST SMCTUNE_BATCH_WIDTHS)
    target_compile_definitions(smctune_sim PRIVATE SMCTUNE_WITHOUT_WIDTH_${width}=1)
  endif()
endforeach()
# The instants of a batch's disturbance table (sim/disturbance_table.cpp) must be the
# kernels' doubles: computed without fused multiply-adds, as the kernels are.
set_source_files_properties(src/sim/disturbance_table.cpp TARGET_DIRECTORY smctune_sim PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# The built-in plants' batch kernels, by the function users call for theirs.
include(cmake/SmctunePlantKernels.cmake)
smctune_add_plant_kernels(smctune_sim HEADER model/cart_pendulum.hpp PLANT smctune::BasicCartPendulum)
smctune_add_plant_kernels(smctune_sim HEADER model/overhead_crane.hpp PLANT smctune::BasicOverheadCrane)
smctune_add_plant_kernels(smctune_sim HEADER model/furuta_pendulum.hpp PLANT smctune::BasicFurutaPendulum)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  # glibc's libmvec (part of libc6-dev): the kernels' sin, cos, exp, log
  # (util/vector_math.hpp; without it, xsimd's own).
  find_library(SMCTUNE_LIBMVEC NAMES mvec)
  if(SMCTUNE_LIBMVEC)
    target_compile_definitions(smctune_sim PUBLIC SMCTUNE_WITH_LIBMVEC=1)
    target_link_libraries(smctune_sim PRIVATE ${SMCTUNE_LIBMVEC})
  endif()
endif()
smctune_module(scenario DEPENDS sim)
smctune_module(evaluate DEPENDS scenario PUBLIC TBB::tbb)
# One of the two implementations of evaluate/rank_distribution.hpp (docs/cluster.md).
get_target_property(SMCTUNE_EVALUATE_SOURCES smctune_evaluate SOURCES)
if(SMCTUNE_MPI_ENABLED)
  list(FILTER SMCTUNE_EVALUATE_SOURCES EXCLUDE REGEX "/rank_distribution_serial\\.cpp$")
  target_link_libraries(smctune_evaluate PRIVATE MPI::MPI_CXX)
else()
  list(FILTER SMCTUNE_EVALUATE_SOURCES EXCLUDE REGEX "/rank_distribution_mpi\\.cpp$")
endif()
set_target_properties(smctune_evaluate PROPERTIES SOURCES "${SMCTUNE_EVALUATE_SOURCES}")
smctune_module(fit DEPENDS scenario PUBLIC Ceres::ceres)
smctune_module(tune DEPENDS evaluate fit PUBLIC NLopt::nlopt ${SMCTUNE_PAGMO})
smctune_module(study DEPENDS tune PRIVATE tomlplusplus::tomlplusplus)
# report.html: Markdown rendered by cmark-gfm (Debian libcmark-gfm-dev, GitHub tables).
find_library(CMARK_GFM_LIBRARY cmark-gfm REQUIRED)
find_library(CMARK_GFM_EXTENSIONS_LIBRARY cmark-gfm-extensions REQUIRED)
# C code of the discrete controller and its check in the loop (docs/export.md).
smctune_module(codegen DEPENDS scenario)
smctune_module(analysis DEPENDS study PUBLIC nlohmann_json::nlohmann_json)
smctune_module(report DEPENDS analysis PUBLIC nlohmann_json::nlohmann_json
  PRIVATE ${CMARK_GFM_EXTENSIONS_LIBRARY} ${CMARK_GFM_LIBRARY})

# The library as one target (what tests, tools and find_package(smctune) users link).
add_library(smctune_lib INTERFACE)
target_link_libraries(smctune_lib INTERFACE smctune_report smctune_analysis smctune_codegen smctune_study smctune_tune smctune_fit smctune_evaluate
  smctune_scenario smctune_sim smctune_objectives smctune_control smctune_model smctune_util)
add_library(smctune::smctune ALIAS smctune_lib)
set_target_properties(smctune_lib PROPERTIES EXPORT_NAME smctune)
install(TARGETS smctune_lib EXPORT smctuneTargets)

# The installed package: find_package(smctune) -> smctune::smctune (and smctune::<module>),
# its dependencies found by lib/cmake/smctune/smctuneConfig.cmake (cmake/smctuneConfig.cmake.in).
install(EXPORT smctuneTargets NAMESPACE smctune:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/smctune)
configure_package_config_file(cmake/smctuneConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/smctuneConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/smctune)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/smctuneConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/smctuneConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/smctuneConfigVersion.cmake
  cmake/SmctunePlantKernels.cmake cmake/plant_batch_kernel.cpp.in DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/smctune)

# Hand-written reference loop of the paper scenario (src/cli/tight_loop.*): the yardstick
# that `smctune bench` measures the library against, and that tests/cli/tight_loop_test.cpp
# checks against the library. Its own small library (plain C++, no module), shared by the
# executable and the tests; not part of the CLI's glob below.
add_library(smctune_tight_loop STATIC src/cli/tight_loop.cpp)
target_include_directories(smctune_tight_loop PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src/cli>)

# The command line (the cli module): sees every module. A library, smctune_cli, whose
# run_cli (cli/run_cli.hpp) is the whole tool, so that a program registering its own
# plants gets every verb (docs/user-plants.md); the smctune executable is its main().
set(SMCTUNE_CLI_ROOT ${SMCTUNE_LAYERS}/cli)
file(REMOVE_RECURSE ${SMCTUNE_CLI_ROOT})
file(MAKE_DIRECTORY ${SMCTUNE_CLI_ROOT})
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/src/cli ${SMCTUNE_CLI_ROOT}/cli SYMBOLIC)
file(GLOB_RECURSE SMCTUNE_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
list(FILTER SMCTUNE_CLI_SOURCES EXCLUDE REGEX "/src/cli/(tight_loop|main)\\.cpp$")  # smctune_tight_loop above; main below
add_library(smctune_cli STATIC ${SMCTUNE_CLI_SOURCES})
target_include_directories(smctune_cli PUBLIC $<BUILD_INTERFACE:${SMCTUNE_CLI_ROOT}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/smctune>)
# The git commit the binary is built from, for the provenance of every run (cli/provenance.cpp).
set(SMCTUNE_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(smctune_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          -DOUTPUT=${SMCTUNE_GENERATED_DIR}/smctune_git_revision.hpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/git_revision.cmake
  BYPRODUCTS ${SMCTUNE_GENERATED_DIR}/smctune_git_revision.hpp
  COMMENT "git revision of the source tree")
add_dependencies(smctune_cli smctune_git_revision)
target_include_directories(smctune_cli PRIVATE ${SMCTUNE_GENERATED_DIR})
target_compile_options(smctune_cli PRIVATE ${SMCTUNE_WARNINGS})
target_link_libraries(smctune_cli PUBLIC smctune_lib PRIVATE smctune_tight_loop CLI11::CLI11 Eigen3::Eigen ${CMAKE_DL_LIBS})
# CLI11 and nlohmann-json parsed once for the command files, not once per file.
target_precompile_headers(smctune_cli PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <filesystem> <string> <vector>)
set_target_properties(smctune_cli PROPERTIES EXPORT_NAME cli)
add_library(smctune::cli ALIAS smctune_cli)
install(TARGETS smctune_cli smctune_tight_loop EXPORT smctuneTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES src/cli/run_cli.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/smctune/cli)
add_executable(smctune src/cli/main.cpp)
target_compile_options(smctune PRIVATE ${SMCTUNE_WARNINGS})
target_link_libraries(smctune PRIVATE smctune_cli)
install(TARGETS smctune RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Tests: one Catch2 executable, one file per unit, registered test case by test case.
# Catch2's main is Debian's prebuilt libCatch2WithMain.a (compiling CATCH_CONFIG_MAIN
# took a minute under the sanitizers). The headers every test file parses (Catch2,
# nlohmann-json, the standard library) are one precompiled header, shared with the MPI
# tests: a test file's own code is a fraction of what it parses (docs/ci.md).
enable_testing()
include(Catch)
set(SMCTUNE_TEST_PCH <catch2/catch.hpp> <nlohmann/json.hpp> <filesystem> <fstream> <sstream> <string>
  <vector> <cmath> <algorithm>)
file(GLOB_RECURSE SMCTUNE_TEST_SOURCES CONFIGURE_DEPENDS tests/*_test.cpp tests/support/*.cpp)
list(FILTER SMCTUNE_TEST_SOURCES EXCLUDE REGEX "/tests/mpi/")
add_executable(smctune_tests ${SMCTUNE_TEST_SOURCES})
target_include_directories(smctune_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests ${XSIMD_INCLUDE_DIR})
target_link_libraries(smctune_tests PRIVATE smctune_lib smctune_tight_loop Catch2::Catch2WithMain)
target_precompile_headers(smctune_tests PRIVATE ${SMCTUNE_TEST_PCH})
target_compile_definitions(smctune_tests PRIVATE
  SMCTUNE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  SMCTUNE_CLI_PATH="$<TARGET_FILE:smctune>")
add_dependencies(smctune_tests smctune)
# The longest test first (minutes under the sanitizers, docs/ci.md): a fresh clone's ctest
# has no cost data and would start it in file order, late, and then run it alone while
# the other core idles. A COST makes ctest -j start it at once.
catch_discover_tests(smctune_tests TEST_SPEC "[identification]" WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                     PROPERTIES COST 1000)
catch_discover_tests(smctune_tests TEST_SPEC "~[identification]" WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})

# `make sanitize` (docs/ci.md): the test and command files are glue around the library and
# compile a third faster at -O0 under the sanitizers; the test files that instantiate the
# closed loop themselves (their simulations run in the test's own code) keep -O1. Every
# file is instrumented all the same.
option(SMCTUNE_GLUE_AT_O0 "compile the test and command files at -O0 (sanitized builds)" OFF)
if(SMCTUNE_GLUE_AT_O0)
  target_compile_options(smctune_cli PRIVATE -O0)
  target_compile_options(smctune_tests PRIVATE -O0)
  set_source_files_properties(tests/sim/batch_simulation_test.cpp tests/sim/closed_loop_test.cpp tests/model/plant_test.cpp
    tests/sim/rk4_test.cpp tests/util/vector_math_test.cpp tests/sim/actuator_test.cpp tests/sim/rig_batch_test.cpp
    tests/sim/rig_closed_loop_test.cpp tests/sim/sensor_test.cpp tests/sim/disturbance_table_test.cpp
    PROPERTIES COMPILE_OPTIONS -O1 SKIP_PRECOMPILE_HEADERS ON)
endif()

# Multi-rank end-to-end tests (tests/mpi/): `mpirun -np 2` against one process. Their own
# executable so that each test carries a timeout (a hang is a failure, not a stuck CI).
if(SMCTUNE_MPI_ENABLED)
  find_program(SMCTUNE_MPIEXEC NAMES mpirun mpiexec HINTS ${MPIEXEC_EXECUTABLE})
  file(GLOB SMCTUNE_MPI_TEST_SOURCES CONFIGURE_DEPENDS tests/mpi/*_test.cpp)
  add_executable(smctune_mpi_tests ${SMCTUNE_MPI_TEST_SOURCES} tests/support/cli_runner.cpp)
  target_include_directories(smctune_mpi_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  target_link_libraries(smctune_mpi_tests PRIVATE smctune_lib Catch2::Catch2WithMain)
  target_precompile_headers(smctune_mpi_tests PRIVATE ${SMCTUNE_TEST_PCH})
  target_compile_definitions(smctune_mpi_tests PRIVATE
    SMCTUNE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    SMCTUNE_CLI_PATH="$<TARGET_FILE:smctune>"
    SMCTUNE_MPIRUN="${SMCTUNE_MPIEXEC}")
  add_dependencies(smctune_mpi_tests smctune)
  catch_discover_tests(smctune_mpi_tests WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                       PROPERTIES TIMEOUT 300 LABELS mpi)
endif()
# No weak symbol of a wide kernel object that plain code could be linked to
# (tests/sim/kernel_weak_symbols.sh; binutils' nm, with GCC's LTO plugin for -flto objects).
find_program(SMCTUNE_NM NAMES gcc-nm nm)
if(SMCTUNE_NM)
  add_test(NAME batch_kernel_weak_symbols
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/sim/kernel_weak_symbols.sh ${SMCTUNE_NM}
                   "$<TARGET_OBJECTS:smctune_sim>")
endif()
# The installed package from outside: install into a fresh prefix, build examples/
# against it with find_package(smctune) alone, run it on a shipped study.
add_test(NAME installed_package_example
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_BINARY_DIR}/installed-package-example -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
          "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/install/install_example.cmake)
set_tests_properties(installed_package_example PROPERTIES TIMEOUT 900 COST 500)
# A plant defined only in examples/user_plant/, built against the installed package and
# tuned end to end by its own executable (docs/user-plants.md).
option(SMCTUNE_USER_PLANT_EXAMPLE "test examples/user_plant against the installed package" ON)
if(SMCTUNE_USER_PLANT_EXAMPLE)
  add_test(NAME user_plant_example
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
            -DWORK_DIR=${CMAKE_BINARY_DIR}/user-plant-example -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
            "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/install/user_plant_example.cmake)
  set_tests_properties(user_plant_example PROPERTIES TIMEOUT 1500 COST 2000)  # it builds: start it first
endif()
# The exported C controller (docs/export.md): built by gcc and clang, checked bit for bit
# in the loop, and driven by a plant written apart from smctune's model.
add_test(NAME export_software_in_the_loop
         COMMAND ${CMAKE_COMMAND} -DSMCTUNE=$<TARGET_FILE:smctune> -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/export_sil -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/codegen/export_sil.cmake)
# It builds and runs C with two compilers (8 s in Release, 55 s under the sanitizers):
# started first, so it does not run alone at the end of `ctest -j2`.
set_tests_properties(export_software_in_the_loop PROPERTIES TIMEOUT 600 COST 1000)
# The Python module smctune and its tests (docs/python.md): built when pybind11 and
# Python 3 are found (option SMCTUNE_PYTHON).
include(cmake/SmctunePython.cmake)

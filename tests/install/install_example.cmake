# ctest `installed_package_example` (CMakeLists.txt): installs smctune into a fresh
# prefix, configures and builds examples/ against it with find_package(smctune) alone,
# and runs the program on a shipped study. Arguments (-D): BUILD_DIR, SOURCE_DIR,
# WORK_DIR, and optionally LAUNCHER (a compiler launcher such as ccache), CXX_FLAGS and
# LINKER_FLAGS (the build's own, so that a sanitized build's example links the sanitizer
# runtimes its static libraries call).
include(${CMAKE_CURRENT_LIST_DIR}/../support/script_steps.cmake)
require_script_arguments(install_example.cmake BUILD_DIR SOURCE_DIR WORK_DIR)


file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
run_step("cmake --install" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
foreach(installed lib/cmake/smctune/smctuneConfig.cmake lib/cmake/smctune/smctuneConfigVersion.cmake
                  include/smctune/study/study.hpp include/smctune/evaluate/evaluator.hpp)
  if(NOT EXISTS "${prefix}/${installed}")
    message(FATAL_ERROR "not installed: ${installed}")
  endif()
endforeach()

set(configure_args -S "${SOURCE_DIR}/examples" -B "${WORK_DIR}/build" -DCMAKE_BUILD_TYPE=Release
                   "-DCMAKE_PREFIX_PATH=${prefix}")
if(LAUNCHER)
  list(APPEND configure_args "-DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER}")
endif()
if(CXX_FLAGS)
  list(APPEND configure_args "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}")
endif()
if(LINKER_FLAGS)
  list(APPEND configure_args "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}")
endif()
run_step("configure examples/" "${CMAKE_COMMAND}" ${configure_args})
run_step("build examples/" "${CMAKE_COMMAND}" --build "${WORK_DIR}/build")

# The program on a shipped study (short horizon: the test stays fast).
run_step("run the example" "${WORK_DIR}/build/simulate_and_evaluate" "${SOURCE_DIR}/studies/robust-pendulum.toml"
         horizon=0.5)
message(STATUS "${step_output}")
foreach(expected "simulate pdprl" "evaluate pdprl" "over 64 scenarios of set 'robust'")
  string(FIND "${step_output}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the example's output lacks '${expected}':\n${step_output}")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")

# ctest `user_plant_example` (CMakeLists.txt): installs smctune into a fresh prefix, builds
# examples/user_plant/ (a plant defined only there) against it with find_package(smctune)
# alone, tunes its study end to end on both backends (feasible tuned.json, report.md with
# figures) and evaluates it on both, which must give every scenario the same status.
# Arguments (-D): BUILD_DIR, SOURCE_DIR, WORK_DIR, and optionally LAUNCHER, CXX_FLAGS,
# LINKER_FLAGS (as install_example.cmake).
include(${CMAKE_CURRENT_LIST_DIR}/../support/script_steps.cmake)
require_script_arguments(user_plant_example.cmake BUILD_DIR SOURCE_DIR WORK_DIR)


file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
run_step("cmake --install" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
set(example "${SOURCE_DIR}/examples/user_plant")
set(configure_args -S "${example}" -B "${WORK_DIR}/build" -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}")
if(LAUNCHER)
  list(APPEND configure_args "-DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER}")
endif()
if(CXX_FLAGS)
  list(APPEND configure_args "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}")
endif()
if(LINKER_FLAGS)
  list(APPEND configure_args "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}")
endif()
run_step("configure examples/user_plant" "${CMAKE_COMMAND}" ${configure_args})
run_step("build examples/user_plant" "${CMAKE_COMMAND}" --build "${WORK_DIR}/build" --parallel 2)
set(program "${WORK_DIR}/build/user_plant")

# Tune end to end on each backend: a feasible tuned.json and a report with its figures.
foreach(backend batch scalar)
  set(out "${WORK_DIR}/tuned-${backend}")
  run_step("user_plant tune --backend ${backend}" "${program}" tune "${example}/study.toml" --backend ${backend}
           --out "${out}" --quiet)
  file(READ "${out}/tuned.json" tuned)
  string(JSON feasible GET "${tuned}" requirements tuning_set feasible)
  if(NOT feasible)
    message(FATAL_ERROR "the user plant's tuned gains (${backend}) are not feasible on the tuning set")
  endif()
  foreach(file report.md report.html report/responses.png report/convergence.png)
    if(NOT EXISTS "${out}/${file}")
      message(FATAL_ERROR "the user plant's tune (${backend}) wrote no ${file}")
    endif()
  endforeach()
endforeach()

# Both backends: the same status for every scenario (metrics.csv: law, scenario, status, ...).
foreach(backend scalar batch)
  run_step("user_plant evaluate --backend ${backend}" "${program}" evaluate "${example}/study.toml" --backend ${backend}
           --out "${WORK_DIR}/evaluate-${backend}" --quiet)  # with its report: scenarios.csv has the plant's columns
  if(NOT EXISTS "${WORK_DIR}/evaluate-${backend}/report.md")
    message(FATAL_ERROR "the user plant's evaluate (${backend}) wrote no report.md")
  endif()
  file(STRINGS "${WORK_DIR}/evaluate-${backend}/metrics.csv" lines)
  set(statuses_${backend})
  foreach(line IN LISTS lines)
    string(REPLACE "," ";" cells "${line}")
    list(SUBLIST cells 0 3 head)
    list(APPEND statuses_${backend} "${head}")
  endforeach()
endforeach()
list(LENGTH statuses_scalar n)
if(n LESS 17 OR NOT statuses_scalar STREQUAL statuses_batch)
  message(FATAL_ERROR "scalar and batch statuses differ (or too few rows: ${n}):\n${statuses_scalar}\n${statuses_batch}")
endif()
message(STATUS "user plant: feasible tunes and reports on both backends, ${n} status rows equal on both")
file(REMOVE_RECURSE "${WORK_DIR}")

# ctest `user_plant_example` (CMakeLists.txt): installs smctune into a fresh prefix, builds
# examples/user_plant/ (a plant defined only there) against it with find_package(smctune)
# alone, tunes its study end to end on both backends (feasible tuned.json, report.md with
# figures) and evaluates it on both, which must give every scenario the same status; and
# at widths 16 and 8 (where the CPU runs them), which must give the same metrics.csv.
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

# Width 16 (two AVX-512 registers) gives width 8's bits (docs/batch-backend.md "Two
# registers per lane type"), for a plant defined outside the library too: the user plant's
# metrics.csv byte for byte, where the CPU runs both. Not width 4: the example's terms call
# xsimd's sin, whose AVX2 and AVX-512 versions differ in the last bits (docs/user-plants.md);
# the built-in plants' libmvec functions agree at 8 and 4.
set(first_width "")
foreach(width 16 8)
  set(dir "${WORK_DIR}/evaluate-width-${width}")
  execute_process(COMMAND "${program}" evaluate "${example}/study.toml" --batch-width ${width} --no-report --quiet
                          --out "${dir}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    if(err MATCHES "not available on this CPU")
      message(STATUS "user plant: width ${width} not run (this CPU or build has no such kernel)")
      continue()
    endif()
    message(FATAL_ERROR "user_plant evaluate --batch-width ${width} failed (${rc}):\n${out}\n${err}")
  endif()
  file(READ "${dir}/metrics.csv" metrics_${width})
  if(first_width STREQUAL "")
    set(first_width ${width})
  elseif(NOT metrics_${width} STREQUAL metrics_${first_width})
    message(FATAL_ERROR "the user plant's metrics.csv differs between --batch-width ${first_width} and ${width}")
  else()
    message(STATUS "user plant: metrics.csv at width ${width} identical to width ${first_width}")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")

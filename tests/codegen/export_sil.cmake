# ctest export_software_in_the_loop (docs/export.md): `smctune export` of the committed
# tuned gains, compiled warning-free by gcc and clang, checked in smctune's loop and by a
# plant smctune never wrote. Run as
#   cmake -DSMCTUNE=<smctune> -DSOURCE_DIR=<repo> -DWORK_DIR=<scratch> -P export_sil.cmake
# 1. export in double and in float precision;
# 2. each compiler builds the double controller with -std=c99 -Wall -Wextra -Wpedantic
#    -Werror -fstack-usage; its object may call no allocator and may hold no writable
#    data (nm: no malloc/calloc/realloc/free, no D/B/d/b symbol); stack use printed;
# 3. `smctune sil` runs each build in the loop over the study's default scenario set:
#    bit for bit identical to the library's discrete controller required;
# 4. the float build in the loop: its deviation printed (max |du|, settling, chattering);
# 5. every velocity estimator x observer pair (laws and z' modes in turn), the three
#    plants, u_max and float: each export compiles with -Werror; the DPRL (r = 2: pow(a, 2),
#    which a compiler would fold into a * a) and a levant / printed / exact-z' / delayed /
#    saturated controller bit for bit in the loop too;
# 6. examples/export/drive_cart_pendulum.c, a cart-pendulum from its Lagrangian in
#    physical coordinates, drives the controller through its C API from 5, 20 and -40 deg:
#    the pendulum must settle in its 1 deg band before the horizon.
cmake_minimum_required(VERSION 3.20)
include(${CMAKE_CURRENT_LIST_DIR}/../support/script_steps.cmake)
require_script_arguments(export_sil.cmake SMCTUNE SOURCE_DIR WORK_DIR)
set(tuned ${SOURCE_DIR}/results/tune-pendulum/tuned.json)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

# run(<command>...): run_step named by the command line; its stdout in run_output.
macro(run)
  run_step("${ARGN}" ${ARGN})
  set(run_output "${step_output}")
endmacro()

foreach(precision double float)
  run(${SMCTUNE} export ${tuned} --out ${WORK_DIR}/${precision} --precision ${precision})
  message(STATUS "${run_output}")
endforeach()

find_program(GCC NAMES gcc REQUIRED)
find_program(CLANG NAMES clang-14 clang REQUIRED)
find_program(NM NAMES nm REQUIRED)
set(strict -std=c99 -Wall -Wextra -Wpedantic -Werror -O2 -fPIC)

function(build_controller compiler name precision)
  set(dir ${WORK_DIR}/${precision})
  run(${compiler} ${strict} -fstack-usage -c ${dir}/smctune_controller.c -o ${dir}/${name}.o)
  run(${compiler} -shared ${dir}/${name}.o -o ${dir}/${name}.so -lm)
  run(${NM} ${dir}/${name}.o)
  string(REGEX MATCHALL "[ \t][DdBb][ \t][^\n]+" writable "${run_output}")
  if(writable)
    message(FATAL_ERROR "${name}: writable data in the controller: ${writable}")
  endif()
  if(run_output MATCHES "U (malloc|calloc|realloc|free)\n")
    message(FATAL_ERROR "${name}: the controller calls the allocator:\n${run_output}")
  endif()
  file(READ ${dir}/${name}.su stack)
  message(STATUS "${name} stack use (bytes, -fstack-usage):\n${stack}")
endfunction()

function(check_in_loop name precision expect_identical)
  run(${SMCTUNE} sil ${tuned} --controller ${WORK_DIR}/${precision}/${name}.so --json --out ${WORK_DIR}/sil-${name})
  string(JSON identical GET "${run_output}" identical)
  string(JSON compared GET "${run_output}" scenarios_compared)
  string(JSON du GET "${run_output}" max_abs_du)
  string(JSON settling GET "${run_output}" max_abs_settling_difference_s)
  string(JSON chattering GET "${run_output}" max_relative_chattering_difference)
  message(STATUS "${name} in the loop: ${compared} scenarios, identical ${identical}, max |du| ${du}, "
                 "max |d settling x1| ${settling} s, max relative d chattering energy ${chattering}")
  if(compared LESS 1)
    message(FATAL_ERROR "${name}: no scenario compared")
  endif()
  if(expect_identical AND NOT identical)
    message(FATAL_ERROR "${name}: the exported controller differs from the library's discrete controller")
  endif()
endfunction()

build_controller(${GCC} gcc double)
build_controller(${CLANG} clang double)
build_controller(${GCC} gcc_float float)
check_in_loop(gcc double TRUE)
check_in_loop(clang double TRUE)
check_in_loop(gcc_float float FALSE)

# 5. The combinations. A "set" list per export; compiled by gcc with -Werror (syntax and
# warnings only: -fsyntax-only reports the unused ones), the ones named in `in_loop` also
# built and compared in the loop.
set(study ${SOURCE_DIR}/studies/tune-pendulum.toml)
set(laws pdprl fprl dprl)
set(zdots neglect exact)
set(index 0)
foreach(velocity exact difference filtered_difference levant)
  foreach(observer none standard printed)
    math(EXPR law_index "${index} % 3")
    math(EXPR zdot_index "${index} % 2")
    list(GET laws ${law_index} law)
    list(GET zdots ${zdot_index} zdot)
    set(dir ${WORK_DIR}/combination-${index})
    run(${SMCTUNE} export ${study} --law ${law} --set velocity=${velocity} --set observer=${observer}
        --set zdot=${zdot} --set u_max=40 --out ${dir} --quiet)
    run(${GCC} ${strict} -fsyntax-only ${dir}/smctune_controller.c)
    math(EXPR index "${index} + 1")
  endforeach()
endforeach()
foreach(plant_study tune-crane tune-furuta)
  run(${SMCTUNE} export ${SOURCE_DIR}/studies/${plant_study}.toml --out ${WORK_DIR}/${plant_study} --quiet)
  run(${GCC} ${strict} -fsyntax-only ${WORK_DIR}/${plant_study}/smctune_controller.c)
  run(${SMCTUNE} export ${SOURCE_DIR}/studies/${plant_study}.toml --out ${WORK_DIR}/${plant_study}-float
      --precision float --quiet)
  run(${CLANG} ${strict} -fsyntax-only ${WORK_DIR}/${plant_study}-float/smctune_controller.c)
endforeach()
# In the loop: the DPRL at the study's rig, and a levant / printed / exact-z' / delayed,
# noisy, saturated PDPRL (each --set given to export and sil alike).
set(dprl_sets --law dprl)
set(hard_sets --set velocity=levant --set observer=printed --set zdot=exact --set delay_samples=2
              --set x1_noise_std=2e-4 --set u_max=20)
foreach(case dprl hard)
  set(dir ${WORK_DIR}/loop-${case})
  run(${SMCTUNE} export ${study} ${${case}_sets} --out ${dir} --quiet)
  run(${GCC} ${strict} -c ${dir}/smctune_controller.c -o ${dir}/c.o)
  run(${GCC} -shared ${dir}/c.o -o ${dir}/c.so -lm)
  run(${SMCTUNE} sil ${study} ${${case}_sets} --controller ${dir}/c.so --json --out ${dir}/sil)
  string(JSON identical GET "${run_output}" identical)
  string(JSON samples GET "${run_output}" samples_compared)
  message(STATUS "${case} in the loop: identical ${identical}, ${samples} samples")
  if(NOT identical)
    message(FATAL_ERROR "${case}: the exported controller differs from the library's in the loop:\n${run_output}")
  endif()
endforeach()

run(${GCC} ${strict} -I${WORK_DIR}/double ${SOURCE_DIR}/examples/export/drive_cart_pendulum.c
    ${WORK_DIR}/double/smctune_controller.c -o ${WORK_DIR}/drive_cart_pendulum -lm)
foreach(angle 5 20 -40)
  run(${WORK_DIR}/drive_cart_pendulum ${angle} 10)
  message(STATUS "${run_output}")
endforeach()

# ctest `python_installed_module` (cmake/SmctunePython.cmake): `cmake --install` of the
# build into a fresh prefix, then the machine's Python with only that prefix's module
# directory added to its path imports smctune from there and evaluates
# studies/paper-pendulum.toml to the numbers of the installed `smctune evaluate --json`
# (tests/python/installed_module_check.py).
# Arguments (-D): BUILD_DIR, SOURCE_DIR, WORK_DIR, PYTHON (the interpreter the module is
# built for), INSTALL_DIR (SMCTUNE_PYTHON_INSTALL_DIR: relative to the prefix, or absolute).
include(${CMAKE_CURRENT_LIST_DIR}/../support/script_steps.cmake)
require_script_arguments(python_module.cmake BUILD_DIR SOURCE_DIR WORK_DIR PYTHON INSTALL_DIR)


file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
run_step("cmake --install" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
if(IS_ABSOLUTE "${INSTALL_DIR}")
  message(STATUS "SMCTUNE_PYTHON_INSTALL_DIR ${INSTALL_DIR} is absolute: not installed under the prefix, nothing to check")
  return()
endif()
set(site "${prefix}/${INSTALL_DIR}")
file(GLOB module "${site}/smctune*.so")
if(NOT module)
  message(FATAL_ERROR "cmake --install put no smctune module into ${site}")
endif()
# The build's module directory is not on the path: PYTHONPATH holds the prefix's only,
# and the working directory is WORK_DIR.
run_step("the installed module" "${CMAKE_COMMAND}" -E env --unset=PYTHONPATH "PYTHONPATH=${site}"
         PYTHONDONTWRITEBYTECODE=1 "${PYTHON}" "${SOURCE_DIR}/tests/python/installed_module_check.py"
         "${site}" "${prefix}/bin/smctune" "${SOURCE_DIR}/studies/paper-pendulum.toml" "${WORK_DIR}/evaluate")
message(STATUS "${step_output}")
# The other python3 of the machine, first on PATH (PATH_PYTHON, when there is one: a pyenv
# interpreter without numpy here): the same module, the same numbers.
if(PATH_PYTHON)
  run_step("the installed module in ${PATH_PYTHON}" "${CMAKE_COMMAND}" -E env --unset=PYTHONPATH "PYTHONPATH=${site}"
           PYTHONDONTWRITEBYTECODE=1 "${PATH_PYTHON}" "${SOURCE_DIR}/tests/python/installed_module_check.py"
           "${site}" "${prefix}/bin/smctune" "${SOURCE_DIR}/studies/paper-pendulum.toml" "${WORK_DIR}/evaluate-path")
  message(STATUS "${PATH_PYTHON}: ${step_output}")
endif()
file(REMOVE_RECURSE "${WORK_DIR}")

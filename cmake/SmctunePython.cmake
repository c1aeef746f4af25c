# The Python module `smctune` (src/python/, docs/python.md): the library's study, simulate,
# evaluate and cost calls and the command line's tune, pareto and export, for a Python
# program (numpy arrays, dicts). Included at the end of the top-level CMakeLists.txt,
# after every library target exists.
#
# Built when SMCTUNE_PYTHON is ON (default ON when smctune is the top-level project; OFF
# when it is a subdirectory, as in fuzz/) and pybind11 (Debian pybind11-dev),
# pybind11_json (pybind11-json-dev), Python 3's development files (python3-dev) and numpy
# (python3-numpy) are all found; otherwise a message says what is missing and nothing
# else changes.
#
# The Python it is built for: -DPython3_EXECUTABLE=..., else the one of a virtual
# environment in effect (VIRTUAL_ENV), else the machine's /usr/bin/python3 (Debian's, the
# one python3-numpy installs into; a pyenv or other python3 earlier on PATH would
# otherwise be found first and may lack numpy), else whichever python3 FindPython finds.
#
# Installed (cmake --install) into <prefix>/${SMCTUNE_PYTHON_INSTALL_DIR}: by default
# lib/python3.<minor>/dist-packages for a Debian Python (on its sys.path for the
# prefixes /usr/local, the default, and /usr), lib/python3.<minor>/site-packages for
# another. An absolute SMCTUNE_PYTHON_INSTALL_DIR is used as it is.
#
# A static library linked into a shared module must be position independent: with the
# module built, every static library of this project is compiled with -fPIC (the same
# arithmetic: no floating-point flag changes, so the CLI and the module give the same
# numbers).
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(_smctune_python_default ON)
else()
  set(_smctune_python_default OFF)
endif()
option(SMCTUNE_PYTHON "build the Python module smctune when pybind11 and Python 3 are found" ${_smctune_python_default})
if(NOT SMCTUNE_PYTHON)
  message(STATUS "smctune: Python module off (SMCTUNE_PYTHON=OFF)")
  return()
endif()

if(NOT DEFINED Python3_EXECUTABLE AND NOT DEFINED ENV{VIRTUAL_ENV} AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module smctune is built for")
endif()
find_package(Python3 3.8 COMPONENTS Interpreter Development.Module OPTIONAL_COMPONENTS NumPy)
if(Python3_Interpreter_FOUND AND Python3_Development.Module_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
  find_package(pybind11_json CONFIG QUIET)
endif()
set(_smctune_python_missing)
if(NOT Python3_Interpreter_FOUND OR NOT Python3_Development.Module_FOUND)
  list(APPEND _smctune_python_missing "Python 3 with its development files (python3-dev)")
endif()
if(NOT Python3_NumPy_FOUND)  # built all the same: without numpy, columns are lists (src/python/columns.cpp)
  message(STATUS "smctune: no numpy for ${Python3_EXECUTABLE} (python3-numpy): the module returns lists")
endif()
if(NOT pybind11_FOUND)
  list(APPEND _smctune_python_missing "pybind11 (pybind11-dev)")
endif()
if(NOT pybind11_json_FOUND)
  list(APPEND _smctune_python_missing "pybind11_json (pybind11-json-dev)")
endif()
if(_smctune_python_missing)
  list(JOIN _smctune_python_missing ", " _missing_text)
  message(STATUS "smctune: Python module not built: missing ${_missing_text}")
  return()
endif()
message(STATUS "smctune: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION})")

get_property(_smctune_targets DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTY BUILDSYSTEM_TARGETS)
foreach(_target IN LISTS _smctune_targets)
  get_target_property(_type ${_target} TYPE)
  if(_type STREQUAL "STATIC_LIBRARY")
    set_target_properties(${_target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
endforeach()

# src/python/*.cpp -> smctune.cpython-<version>-<platform>.so in <build>/python/.
file(GLOB SMCTUNE_PYTHON_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/python/*.cpp)
pybind11_add_module(smctune_python MODULE ${SMCTUNE_PYTHON_SOURCES})
# SMCTUNE_SHARED_PAGMO: pagmo's shared library, not its archive (CMakeLists.txt).
set_target_properties(smctune_python PROPERTIES OUTPUT_NAME smctune
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python SMCTUNE_SHARED_PAGMO ON)

target_compile_options(smctune_python PRIVATE ${SMCTUNE_WARNINGS})
target_link_libraries(smctune_python PRIVATE smctune_cli CLI11::CLI11 pybind11_json)

if(Python3_SITEARCH MATCHES "dist-packages")
  set(_smctune_python_dir "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages")
else()
  set(_smctune_python_dir "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages")
endif()
set(SMCTUNE_PYTHON_INSTALL_DIR "${_smctune_python_dir}" CACHE STRING
    "where cmake --install puts the module smctune (relative to the prefix, or absolute)")
install(TARGETS smctune_python LIBRARY DESTINATION ${SMCTUNE_PYTHON_INSTALL_DIR})

# The python3 first on PATH, when it is another interpreter of the same minor version (the
# same ABI tag): on this project's machines a pyenv Python, without numpy, ahead of
# Debian's. `cmake --install` to the configured prefix (no --prefix, no DESTDIR) also puts
# the module where that interpreter finds it, so that `python3 -c "import smctune"` works
# whichever python3 a user types. SMCTUNE_PYTHON_PATH_INSTALL_DIR= (empty) turns it off.
find_program(_smctune_path_python NAMES python3 NO_CACHE)
set(_smctune_path_dir "")
if(_smctune_path_python)
  execute_process(COMMAND ${_smctune_path_python} -c
                  "import sys, sysconfig; print('%d.%d;%s;%s' % (sys.version_info[0], sys.version_info[1], sysconfig.get_path('platlib'), sys.executable))"
                  OUTPUT_VARIABLE _smctune_path_info OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc ERROR_QUIET)
  if(_rc EQUAL 0)
    list(GET _smctune_path_info 0 _path_version)
    list(GET _smctune_path_info 1 _path_platlib)
    list(GET _smctune_path_info 2 _path_executable)
    file(REAL_PATH "${Python3_EXECUTABLE}" _built_for)
    file(REAL_PATH "${_path_executable}" _path_real)
    if(_path_version STREQUAL "${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}" AND NOT _path_real STREQUAL _built_for)
      set(_smctune_path_dir "${_path_platlib}")
      set(SMCTUNE_PATH_PYTHON "${_path_executable}")
    endif()
  endif()
endif()
set(SMCTUNE_PYTHON_PATH_INSTALL_DIR "${_smctune_path_dir}" CACHE PATH
    "where cmake --install (to the configured prefix) also puts the module for the python3 first on PATH (empty: nowhere)")
if(SMCTUNE_PYTHON_PATH_INSTALL_DIR)
  message(STATUS "smctune: cmake --install also puts the module in ${SMCTUNE_PYTHON_PATH_INSTALL_DIR} (python3 on PATH)")
  install(CODE "
    if(CMAKE_INSTALL_PREFIX STREQUAL \"${CMAKE_INSTALL_PREFIX}\" AND \"\$ENV{DESTDIR}\" STREQUAL \"\")
      file(INSTALL \"$<TARGET_FILE:smctune_python>\" DESTINATION \"${SMCTUNE_PYTHON_PATH_INSTALL_DIR}\")
    endif()")
endif()

# Tests (tests/python/): the module against the smctune executable of the same build,
# number for number; then the installed module from a fresh prefix.
set(_smctune_python_env
  "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
  "SMCTUNE_CLI=$<TARGET_FILE:smctune>"
  "SMCTUNE_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "PYTHONDONTWRITEBYTECODE=1")
file(GLOB _smctune_python_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/python/test_*.py)
foreach(_test IN LISTS _smctune_python_tests)
  get_filename_component(_name ${_test} NAME_WE)
  add_test(NAME python_${_name} COMMAND ${Python3_EXECUTABLE} ${_test}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_${_name} PROPERTIES ENVIRONMENT "${_smctune_python_env}" LABELS python TIMEOUT 300
                       SKIP_RETURN_CODE 77)
endforeach()
add_test(NAME python_example_pareto_front COMMAND ${Python3_EXECUTABLE}
         ${PROJECT_SOURCE_DIR}/examples/python/pareto_front.py ${PROJECT_SOURCE_DIR}/tests/python/small_study.toml
         --out ${CMAKE_BINARY_DIR}/python-example
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python_example_pareto_front PROPERTIES ENVIRONMENT "${_smctune_python_env};MPLBACKEND=Agg"
                     LABELS python TIMEOUT 300)
add_test(NAME python_installed_module
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_BINARY_DIR}/python-installed -DPYTHON=${Python3_EXECUTABLE}
          -DPATH_PYTHON=${SMCTUNE_PATH_PYTHON}
          -DINSTALL_DIR=${SMCTUNE_PYTHON_INSTALL_DIR}
          -P ${PROJECT_SOURCE_DIR}/tests/install/python_module.cmake)
set_tests_properties(python_installed_module PROPERTIES LABELS python TIMEOUT 300)

# libFuzzer targets of smctune (docs/fuzzing.md). A separate CMake project, configured
# with clang (libFuzzer is clang's):
#
#   CC=clang-14 CXX=clang++-14 cmake -S fuzz -B build-fuzz && cmake --build build-fuzz
#
# (what `make fuzz-build` does). It adds the main project as a subdirectory with
# EXCLUDE_FROM_ALL, so only the library the targets link is built; every translation
# unit is compiled with coverage instrumentation (-fsanitize=fuzzer-no-link) and with
# AddressSanitizer + UndefinedBehaviorSanitizer, every report fatal.
cmake_minimum_required(VERSION 3.20)
project(smctune_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): configure with CXX=clang++-14")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
# -O1 with line tables and with assertions (no -DNDEBUG): libFuzzer's recommended
# flags; a crash's stack trace has file and line, and the library compiles in less than
# half the time of -O2 -g (the batch kernels dominate).
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -gline-tables-only")
set(SMCTUNE_FUZZ_SANITIZERS "-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer")
set(CMAKE_CXX_FLAGS "${CMAKE_CXX_FLAGS} -fsanitize=fuzzer-no-link ${SMCTUNE_FUZZ_SANITIZERS}")
set(CMAKE_EXE_LINKER_FLAGS "${CMAKE_EXE_LINKER_FLAGS} ${SMCTUNE_FUZZ_SANITIZERS}")

add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/.. smctune EXCLUDE_FROM_ALL)

# No target simulates, evaluates or fits: the files that instantiate the closed loop, the
# evaluator and the fits are linked (the study module depends on them) but never run by a
# fuzz input. They compile at -O0, instrumented all the same (the fuzz build: 718 -> 663
# CPU-s, 363 -> 334 s wall, docs/ci.md); a parser that reached them would still be
# checked, only more slowly.
set_property(SOURCE
  ${CMAKE_CURRENT_SOURCE_DIR}/../src/sim/batch_kernel_avx512.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../src/sim/batch_kernel_avx2.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../src/sim/batch_kernel_sse2.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../src/sim/simulation.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../src/sim/reaching_time.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../src/evaluate/evaluator.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../src/fit/gain_surrogate.cpp
  DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/.. APPEND PROPERTY COMPILE_OPTIONS -O0)

# The library target that holds the study parser and the evaluation log.
if(TARGET smctune_lib)
  set(SMCTUNE_FUZZ_LINK smctune_lib)
else()
  set(SMCTUNE_FUZZ_LINK smctune::smctune)
endif()

foreach(target study_parser set_override evaluation_log cost_input run_files)
  add_executable(fuzz_${target} ${target}_fuzzer.cpp fuzz_support.cpp)
  target_link_libraries(fuzz_${target} PRIVATE ${SMCTUNE_FUZZ_LINK})
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${target} PRIVATE SMCTUNE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/..")
endforeach()
# The study target also parses its input with toml++ directly: the property that the
# nesting pre-scan bounds what the parser builds (study_parser_fuzzer.cpp).
find_package(tomlplusplus REQUIRED)
target_link_libraries(fuzz_study_parser PRIVATE tomlplusplus::tomlplusplus)

# A program that uses smctune as an installed C++ library:
#   cmake -S examples -B build-example -DCMAKE_PREFIX_PATH=<install prefix>
#   cmake --build build-example
#   build-example/simulate_and_evaluate studies/robust-pendulum.toml horizon=1
cmake_minimum_required(VERSION 3.20)
project(smctune_example LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(smctune 0.1 REQUIRED)

add_executable(simulate_and_evaluate simulate_and_evaluate.cpp)
target_link_libraries(simulate_and_evaluate PRIVATE smctune::smctune)

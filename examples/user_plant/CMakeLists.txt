# A plant of one's own, tuned by smctune as an installed library:
#   cmake -S examples/user_plant -B build-user-plant -DCMAKE_PREFIX_PATH=<install prefix>
#   cmake --build build-user-plant
#   build-user-plant/user_plant tune examples/user_plant/study.toml
cmake_minimum_required(VERSION 3.20)
project(smctune_user_plant LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(smctune 0.1 REQUIRED)

add_executable(user_plant main.cpp)
target_link_libraries(user_plant PRIVATE smctune::cli)
# The plant's batch kernels, one per vector width (the scalar loop is instantiated by
# register_plant in main.cpp).
smctune_add_plant_kernels(user_plant HEADER reaction_wheel_pendulum.hpp PLANT user::ReactionWheelPendulum)

# A walking controller's project: C++17, eom::simulation only (no GiNaC, no
# CLN, no yaml-cpp): it reads a system that `eom compile` wrote.
cmake_minimum_required(VERSION 3.22)
project(eom_simulation_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
find_package(eom REQUIRED)
add_executable(simulation_consumer main.cpp)
target_link_libraries(simulation_consumer PRIVATE eom::simulation)

# A controller's project: C++17, the numeric library only (no GiNaC, no CLN).
cmake_minimum_required(VERSION 3.22)
project(eom_numeric_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
find_package(eom REQUIRED)
add_executable(numeric_consumer main.cpp)
target_link_libraries(numeric_consumer PRIVATE eom::dynamics)

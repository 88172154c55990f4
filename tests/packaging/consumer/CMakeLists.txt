# A project that uses an installed eom, as a user's would.
cmake_minimum_required(VERSION 3.22)
project(eom_consumer LANGUAGES CXX)
find_package(eom REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE eom::eom)

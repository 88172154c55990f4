find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(eom_cli
  main.cpp
  eval.cpp
  derive.cpp
  lagrange.cpp
  inertia.cpp
  jacobian.cpp
  pose.cpp
  impact.cpp
  simulate.cpp
  gait.cpp
  optimize.cpp
  compile.cpp
  physical_checks_cli.cpp
  transform.cpp
  trajectory.cpp
  info.cpp
  codegen.cpp
  symbolic_values.cpp
  output_file.cpp
  values.cpp
  text_table.cpp
)
set_target_properties(eom_cli PROPERTIES OUTPUT_NAME eom RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(eom_cli PRIVATE eom::eom CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
eom_set_warnings(eom_cli)
# -O1: the work is in the libraries (-O3); the program parses options and
# prints, and -O2 on CLI11's and nlohmann::json's templates cost 25% more
# compile time than -O1 for no run time one can measure (docs/development.md)
target_compile_options(eom_cli PRIVATE $<$<CONFIG:Release>:-O1>)
eom_instrument(eom_cli)
if(EOM_SANITIZE)
  target_compile_options(eom_cli PRIVATE -O0)  # options and printing: -O1 bought nothing but compile time
endif()
# CLI11 and nlohmann::json are header-only: compiled and optimised once per
# file. A unity build compiles them once per batch instead (CI time; batches
# of 7: 63 -> 50 s of CPU against 5)
set_target_properties(eom_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 7)
install(TARGETS eom_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

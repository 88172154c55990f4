cmake_minimum_required(VERSION 3.22)
project(eom VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Equations of motion of robots: closed forms and fast numbers")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(EOM_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(EOM_BUILD_CLI "Build the eom command-line program" ${PROJECT_IS_TOP_LEVEL})
option(EOM_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(EOM_BUILD_PYTHON "Build the Python module (pybind11)" ${PROJECT_IS_TOP_LEVEL})
option(EOM_BUILD_FUZZ "Build the libFuzzer targets (clang)" OFF)
option(EOM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

include(GNUInstallDirs)
include(cmake/warnings.cmake)
# The sanitizers instrument the product (the libraries and the eom program)
# with AddressSanitizer and UndefinedBehaviorSanitizer; the test harness with
# AddressSanitizer alone (tests/CMakeLists.txt): its own undefined behaviour is
# not the product's, and UBSan on gtest's and the tests' templates cost the
# sanitizer build a third of its time (docs/development.md). UBSan's null and
# alignment checks are left out: together they were a quarter of every
# instrumented unit's compile time, and what they catch is caught anyway (a
# null dereference is ASan's SEGV report; Eigen asserts its own alignment, and
# this build keeps asserts on)
set(EOM_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize=null,alignment -fno-omit-frame-pointer
  -fno-sanitize-recover=all)
if(EOM_SANITIZE)
  add_link_options(-fsanitize=address,undefined)
  # sanitized programs linked at fixed addresses: as position-independent
  # executables each start relocated 600,000 pointers (ASan's and UBSan's
  # tables), 0.05 s of the 0.18 s that every test process and every eom call
  # of the CLI tests costs (docs/development.md)
  add_link_options($<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:-no-pie>)
endif()
function(eom_instrument target)
  if(EOM_SANITIZE)
    target_compile_options(${target} PRIVATE ${EOM_SANITIZE_FLAGS})
  endif()
endfunction()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)  # urdfdom's XML reader: lines for URDF errors
pkg_check_modules(SLEEF REQUIRED IMPORTED_TARGET sleef)  # vector sin and cos: the kinematics' joint angles
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(SUNDIALS 6 REQUIRED CONFIG)  # CVODE: hybrid simulation
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)  # gait optimisation

# The libraries, floor by floor (docs/architecture.md: which room each source
# lives in, what it may include; tests/architecture checks both).
#
# eom::dynamics, the numeric library: model, algorithms, URDF reading. No
# computer algebra (GiNaC, CLN) and C++17 public headers, so that it fits into
# a controller's code base (ROS 2 among them).
add_library(eom_dynamics
  src/core/check.cpp
  src/core/error.cpp
  src/spatial/sin_cos.cpp
  src/model/joint.cpp
  src/model/model.cpp
  src/model/data.cpp
  src/model/inertia_check.cpp
  src/model/lump_fixed_links.cpp
  src/model/add_contact.cpp
  src/algorithm/kinematics.cpp
  src/algorithm/jacobian.cpp
  src/algorithm/energy.cpp
  src/algorithm/mass_matrix.cpp
  src/algorithm/gravity.cpp
  src/algorithm/coriolis.cpp
  src/algorithm/rnea.cpp
  src/algorithm/forward_dynamics.cpp
  src/algorithm/regressor.cpp
  src/algorithm/configuration.cpp
  src/algorithm/eigenvalues.cpp
  src/algorithm/frames.cpp
  src/algorithm/contact.cpp
  src/algorithm/constrained_dynamics.cpp
  src/algorithm/impact.cpp
  src/algorithm/derivatives.cpp
  src/algorithm/impact_derivatives.cpp
  src/algorithm/constrained_dynamics_derivatives.cpp
  src/io/text_file.cpp
  src/io/model_description.cpp
  src/io/urdf_document.cpp
  src/io/urdf.cpp
  src/io/load.cpp
)
add_library(eom::dynamics ALIAS eom_dynamics)
set_target_properties(eom_dynamics PROPERTIES EXPORT_NAME dynamics POSITION_INDEPENDENT_CODE ON)
target_compile_features(eom_dynamics PUBLIC cxx_std_17)
target_include_directories(eom_dynamics PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(eom_dynamics PUBLIC Eigen3::Eigen PRIVATE fmt::fmt PkgConfig::TINYXML PkgConfig::SLEEF ${urdfdom_LIBRARIES} console_bridge)
target_include_directories(eom_dynamics SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
eom_set_warnings(eom_dynamics)
eom_instrument(eom_dynamics)
# compiled in batches: each of its sources parses Eigen and the model headers (CI time, docs/development.md)
set_target_properties(eom_dynamics PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)

# eom::simulation, walking without computer algebra: hybrid systems,
# controllers, compiled expressions, the integrator (CVODE), periodic gaits,
# step metrics, trajectories, plots and animations, compiled systems (.eomc).
# C++17; no GiNaC, CLN or yaml-cpp in its headers or on its link line.
add_library(eom_simulation
  src/simulation/expression_program.cpp
  src/simulation/ode_integrator.cpp
  src/simulation/controller.cpp
  src/simulation/hybrid_system.cpp
  src/simulation/check_margins.cpp
  src/simulation/periodic_gait.cpp
  src/simulation/step_metrics.cpp
  src/simulation/compiled_system.cpp
  src/trajectory/polynomial.cpp
  src/plot/svg_plot.cpp
  src/plot/animation.cpp
)
add_library(eom::simulation ALIAS eom_simulation)
set_target_properties(eom_simulation PROPERTIES EXPORT_NAME simulation POSITION_INDEPENDENT_CODE ON)
target_compile_features(eom_simulation PUBLIC cxx_std_17)
target_link_libraries(eom_simulation PUBLIC eom_dynamics PRIVATE fmt::fmt nlohmann_json::nlohmann_json SUNDIALS::cvode_shared)
eom_set_warnings(eom_simulation)
eom_instrument(eom_simulation)
set_target_properties(eom_simulation PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)

# eom::optimization, designing gaits: direct collocation of a hybrid system's
# periodic gait, solved by IPOPT. C++17; no GiNaC, CLN or yaml-cpp.
add_library(eom_optimization
  src/optimization/collocation.cpp
  src/optimization/solve_gait.cpp
  src/optimization/gait_summary.cpp
  src/optimization/simulation_guess.cpp
  src/optimization/gait_motion.cpp
)
add_library(eom::optimization ALIAS eom_optimization)
set_target_properties(eom_optimization PROPERTIES EXPORT_NAME optimization POSITION_INDEPENDENT_CODE ON)
# its small sources each parse Eigen and the model's headers: one batch but the collocation (CI time)
set_target_properties(eom_optimization PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 4)
set_source_files_properties(src/optimization/collocation.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_compile_features(eom_optimization PUBLIC cxx_std_17)
target_link_libraries(eom_optimization PUBLIC eom_simulation PRIVATE fmt::fmt PkgConfig::IPOPT)
eom_set_warnings(eom_optimization)
eom_instrument(eom_optimization)

# eom::eom, everything: expressions and closed forms (GiNaC), code
# generation, model files and hybrid files (YAML)
add_library(eom
  src/symbolic/exact_numbers.cpp
  src/symbolic/expression.cpp
  src/symbolic/build_model.cpp
  src/symbolic/trig_poly.cpp
  src/symbolic/trig_poly_instances.cpp
  src/symbolic/terms.cpp
  src/symbolic/symbolic_model.cpp
  src/symbolic/derive.cpp
  src/symbolic/regressor_form.cpp
  src/symbolic/pose_form.cpp
  src/symbolic/contact_form.cpp
  src/symbolic/recursive_form.cpp
  src/symbolic/expression_printer.cpp
  src/symbolic/output.cpp
  src/symbolic/lagrange.cpp
  src/symbolic/change_of_coordinates.cpp
  src/symbolic/compile_program.cpp
  src/symbolic/virtual_constraints.cpp
  src/codegen/traced.cpp
  src/codegen/traced_instances.cpp
  src/codegen/codegen.cpp
  src/files/yaml.cpp
  src/files/energy_file.cpp
  src/files/load_model.cpp
  src/files/hybrid_file.cpp
  src/files/optimize_section.cpp
  src/files/gait_controller_file.cpp
)
add_library(eom::eom ALIAS eom)
# the closed forms' derivation is six files to read and one unit to compile:
# each parses GiNaC and Eigen, which cost the split files 27 s of CPU apart.
# The other files compile in groups of neighbours for the same reason (they
# instantiate the same GiNaC and Eigen templates): 152 -> 116 s of CPU in
# each half (docs/development.md); the two explicit-instantiation units and
# the recursive form stay alone, to keep both cores busy
set_source_files_properties(src/symbolic/terms.cpp src/symbolic/symbolic_model.cpp src/symbolic/derive.cpp
  src/symbolic/regressor_form.cpp src/symbolic/pose_form.cpp src/symbolic/contact_form.cpp
  PROPERTIES UNITY_GROUP derive)
set_source_files_properties(src/files/hybrid_file.cpp src/files/optimize_section.cpp src/files/gait_controller_file.cpp
  PROPERTIES UNITY_GROUP hybrid_files)
set_source_files_properties(src/files/yaml.cpp src/files/energy_file.cpp src/files/load_model.cpp
  PROPERTIES UNITY_GROUP model_files)
set_source_files_properties(src/symbolic/lagrange.cpp src/symbolic/change_of_coordinates.cpp
  src/symbolic/virtual_constraints.cpp src/symbolic/compile_program.cpp PROPERTIES UNITY_GROUP forms)
set_source_files_properties(src/symbolic/expression.cpp src/symbolic/exact_numbers.cpp src/symbolic/build_model.cpp
  src/symbolic/trig_poly.cpp src/codegen/traced.cpp PROPERTIES UNITY_GROUP expressions)
set_source_files_properties(src/symbolic/output.cpp src/symbolic/expression_printer.cpp src/codegen/codegen.cpp
  PROPERTIES UNITY_GROUP printing)
set_target_properties(eom PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
target_precompile_headers(eom PRIVATE <ginac/ginac.h> <Eigen/Dense> <fmt/format.h> <functional> <map> <set> <sstream> <string> <vector>)
target_compile_features(eom PUBLIC cxx_std_20)
target_include_directories(eom PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(eom PUBLIC eom_optimization eom_simulation eom_dynamics Eigen3::Eigen PkgConfig::GINAC PRIVATE yaml-cpp fmt::fmt nlohmann_json::nlohmann_json)
set_target_properties(eom PROPERTIES POSITION_INDEPENDENT_CODE ON)
eom_set_warnings(eom)
eom_instrument(eom)
if(EOM_SANITIZE)
  # the symbolic library at -O0 under the sanitizers: its run time is mostly
  # GiNaC's own (an uninstrumented system library), its compile time a third
  # of the sanitized build's (docs/development.md)
  target_compile_options(eom PRIVATE -O0)
endif()

if(EOM_BUILD_CLI)
  add_subdirectory(cli)
endif()
if(EOM_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
if(EOM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(EOM_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(EOM_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

# installation: headers, library, and a package config for find_package(eom)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/eom DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS eom_dynamics eom_simulation eom_optimization eom EXPORT eomTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT eomTargets NAMESPACE eom:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/eom)
configure_package_config_file(cmake/eomConfig.cmake.in ${PROJECT_BINARY_DIR}/eomConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/eom)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/eomConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/eomConfig.cmake ${PROJECT_BINARY_DIR}/eomConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/eom)

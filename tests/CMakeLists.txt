find_package(GTest REQUIRED)
# the tests' own code at -O1: they time nothing, their work is in the library
# (at the build's -O3), and -O3 on gtest's and Eigen's templates cost the
# Release build a quarter of its time (docs/development.md)
add_compile_options($<$<CONFIG:Release>:-O1>)
if(EOM_SANITIZE)
  # the harness at -O0 under the sanitizers: 27% less compile time than -O1,
  # and its work is in the (instrumented, -O1) library
  add_compile_options(-fsanitize=address -fno-omit-frame-pointer -O0)
  # the few tests that solve large programs solve smaller ones here: this half
  # checks memory and undefined behaviour, the Release half the figures
  add_compile_definitions(EOM_SANITIZED_BUILD=1)
endif()
# real robots for the URDF tests: read from shared/, never copied into the repository
set(EOM_ROBOTS_DIR "${PROJECT_SOURCE_DIR}/../shared/robots" CACHE PATH "Folder of the shared robot URDFs")
include(GoogleTest)
# CTest's tests from a gtest executable: one per test (gtest_discover_tests),
# or under the sanitizers one per group of up to 6 tests of a suite
# (cmake/gtest_groups.cmake: each sanitized process costs 0.15 s to start)
function(eom_discover_tests target)
  if(NOT EOM_SANITIZE)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60)
    return()
  endif()
  set(ctest_file "${CMAKE_CURRENT_BINARY_DIR}/${target}_groups.cmake")
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -D EXE=$<TARGET_FILE:${target}> -D CTEST_FILE=${ctest_file} -D GROUP_SIZE=6
            -D WORKING_DIRECTORY=${CMAKE_CURRENT_BINARY_DIR} -D LSAN_SUPPRESSIONS=${PROJECT_SOURCE_DIR}/scripts/lsan.supp
            -P ${PROJECT_SOURCE_DIR}/cmake/gtest_groups.cmake
    BYPRODUCTS ${ctest_file} VERBATIM)
  set(include_file "${CMAKE_CURRENT_BINARY_DIR}/${target}_include.cmake")
  file(WRITE ${include_file} "if(EXISTS \"${ctest_file}\")\n  include(\"${ctest_file}\")\nelse()\n  add_test(${target}_NOT_BUILT ${target}_NOT_BUILT)\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${include_file})
endfunction()

add_library(eom_test_support STATIC
  support/random_model.cpp
  support/malloc_counter.cpp
  support/run_command.cpp
  support/symbolic_eval.cpp
)
target_include_directories(eom_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eom_test_support PUBLIC eom::eom GTest::gtest)
target_compile_definitions(eom_test_support PUBLIC
  EOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  EOM_BINARY="$<TARGET_FILE:eom_cli>"
  EOM_ROBOTS_DIR="${EOM_ROBOTS_DIR}")

# one binary for the library, one for the command line, to keep links few
add_executable(eom_tests
  spatial/spatial_test.cpp
  spatial/inertia_test.cpp
  io/dh_test.cpp
  io/expression_test.cpp
  io/yaml_test.cpp
  model/inertia_check_test.cpp
  model/lump_fixed_links_test.cpp
  algorithm/seed_three_link_test.cpp
  algorithm/identities_test.cpp
  algorithm/eigenvalues_test.cpp
  algorithm/floating_base_test.cpp
  algorithm/jacobian_test.cpp
  algorithm/no_allocation_test.cpp
  algorithm/contact_test.cpp
  algorithm/world_frame_test.cpp
  algorithm/derivatives_test.cpp
  algorithm/impact_derivatives_test.cpp
  algorithm/constrained_dynamics_derivatives_test.cpp
  algorithm/derivatives_autodiff_test.cpp
  io/fuzz_regressions_test.cpp
  symbolic/trig_poly_test.cpp
  trajectory/polynomial_test.cpp
  symbolic/derive_test.cpp
  symbolic/recursive_form_test.cpp
  symbolic/base_parameters_test.cpp
  symbolic/lagrange_test.cpp
  symbolic/change_of_coordinates_test.cpp
  simulation/ode_integrator_test.cpp
  simulation/hybrid_system_test.cpp
  simulation/periodic_gait_test.cpp
  simulation/hzd_test.cpp
  simulation/physical_checks_test.cpp
  simulation/compiled_system_test.cpp
  symbolic/expression_program_test.cpp
  plot/animation_test.cpp
  optimization/five_link_gait_test.cpp
  optimization/rabbit_gait_test.cpp
)
target_link_libraries(eom_tests PRIVATE eom_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
# test files repeat gtest's and Eigen's templates: batch them (CI time; each
# batch parses gtest, Eigen, GiNaC and eom's headers: 3 s under the sanitizers)
set_target_properties(eom_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
# it instantiates the model and Newton-Euler for AutoDiffScalar: alone, not in a batch
set_source_files_properties(algorithm/derivatives_autodiff_test.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
if(EOM_SANITIZE)
  # its work is its own code (the algorithms for AutoDiffScalar): -O1 as the library
  set_source_files_properties(algorithm/derivatives_autodiff_test.cpp PROPERTIES COMPILE_OPTIONS -O1)
endif()
eom_discover_tests(eom_tests)

add_executable(eom_cli_tests cli/eval_cli_test.cpp cli/bad_input_cli_test.cpp cli/hostile_input_test.cpp cli/seed_questions_test.cpp cli/derive_cli_test.cpp cli/mechanics_cli_test.cpp io/urdf_test.cpp docs/docs_test.cpp cli/contact_cli_test.cpp cli/simulate_cli_test.cpp cli/octave_test.cpp cli/optimize_cli_test.cpp)
target_link_libraries(eom_cli_tests PRIVATE eom_test_support GTest::gtest_main)
set_target_properties(eom_cli_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 4)
add_dependencies(eom_cli_tests eom_cli)
eom_discover_tests(eom_cli_tests)

# packaging: install, then build a find_package(eom) consumer (fmt's habit);
# not in sanitizer builds, whose library needs the sanitizer runtime to link
if(NOT EOM_SANITIZE)
add_test(NAME packaging.find_package
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/packaging/find_package_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
endif()

# generated code: `eom derive --format cpp` at build time, compiled into a test
set(generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
function(eom_generate_header name model)
  add_custom_command(OUTPUT ${generated_dir}/${name}.hpp
    COMMAND ${CMAKE_COMMAND} -E make_directory ${generated_dir}
    COMMAND eom_cli derive ${PROJECT_SOURCE_DIR}/examples/${model} --format cpp -o ${generated_dir}/${name}.hpp ${ARGN}
    DEPENDS eom_cli ${PROJECT_SOURCE_DIR}/examples/${model}
    COMMENT "eom derive ${model} --format cpp")
endfunction()
eom_generate_header(three_link three_link.yaml)
eom_generate_header(three_link_regressor three_link.yaml --regressor)
eom_generate_header(two_link_arm two_link_arm.yaml --keep-symbolic all)
eom_generate_header(two_link_arm_recursive two_link_arm.yaml --form recursive --keep-symbolic all)
eom_generate_header(three_link_recursive three_link.yaml --form recursive --only D,Cqd,G,B,tau)
set(recursive_headers ${generated_dir}/two_link_arm_recursive.hpp ${generated_dir}/three_link_recursive.hpp)
# `eom codegen` at build time: the biped always, shared robots where present
function(eom_codegen_header name model)
  add_custom_command(OUTPUT ${generated_dir}/${name}.hpp
    COMMAND ${CMAKE_COMMAND} -E make_directory ${generated_dir}
    COMMAND eom_cli codegen ${model} -o ${generated_dir} --name ${name} ${ARGN}
    DEPENDS eom_cli ${model}
    COMMENT "eom codegen ${model}")
endfunction()
set(codegen_headers ${generated_dir}/biped_unrolled.hpp)
eom_codegen_header(biped_unrolled ${PROJECT_SOURCE_DIR}/examples/three_link.yaml --derivatives --contact foot1 --contact foot2)
if(EXISTS ${EOM_ROBOTS_DIR}/panda.urdf AND EXISTS ${EOM_ROBOTS_DIR}/solo12.urdf)
  # the acceptance of the recursive form: Panda's D, C qd, G and tau as C++
  add_custom_command(OUTPUT ${generated_dir}/panda_recursive.hpp
    COMMAND ${CMAKE_COMMAND} -E make_directory ${generated_dir}
    COMMAND eom_cli derive ${EOM_ROBOTS_DIR}/panda.urdf --form recursive --only D,Cqd,G,tau --format cpp -o ${generated_dir}/panda_recursive.hpp
    DEPENDS eom_cli ${EOM_ROBOTS_DIR}/panda.urdf
    COMMENT "eom derive panda.urdf --form recursive --format cpp")
  list(APPEND recursive_headers ${generated_dir}/panda_recursive.hpp)
  eom_codegen_header(panda_unrolled ${EOM_ROBOTS_DIR}/panda.urdf)
  eom_codegen_header(solo12_floating_unrolled ${EOM_ROBOTS_DIR}/solo12.urdf --floating-base
    --only mass_matrix,coriolis_vector,gravity,inverse_dynamics,forward_dynamics,inverse_dynamics_derivatives)
  list(APPEND codegen_headers ${generated_dir}/panda_unrolled.hpp ${generated_dir}/solo12_floating_unrolled.hpp)
  set(have_robot_headers 1)
else()
  set(have_robot_headers 0)
endif()
add_executable(eom_codegen_tests codegen/generated_code_test.cpp codegen/unrolled_dynamics_test.cpp
  codegen/recursive_code_test.cpp
  ${generated_dir}/three_link.hpp ${generated_dir}/three_link_regressor.hpp ${generated_dir}/two_link_arm.hpp
  ${codegen_headers} ${recursive_headers})
target_compile_definitions(eom_codegen_tests PRIVATE EOM_HAVE_ROBOT_HEADERS=${have_robot_headers})
target_include_directories(eom_codegen_tests PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(eom_codegen_tests PRIVATE eom_test_support GTest::gtest_main)
eom_discover_tests(eom_codegen_tests)

# agreement with DART 6.12 on the shared robots (built where DART is installed;
# elsewhere one visible skip stands in for it). Not in sanitizer builds: under
# ASan, Eigen stops trusting malloc's alignment, so vectors that libdart (not
# instrumented) allocates could not be freed by instrumented code.
find_package(DART 6.12 QUIET CONFIG COMPONENTS utils-urdf)
if(DART_FOUND AND NOT EOM_SANITIZE)
  add_executable(eom_peer_tests peers/dart_agreement_test.cpp)
  target_link_libraries(eom_peer_tests PRIVATE eom_test_support GTest::gtest_main dart dart-utils-urdf fmt::fmt nlohmann_json::nlohmann_json)
  add_dependencies(eom_peer_tests eom_cli)
  eom_discover_tests(eom_peer_tests)
else()
  add_test(NAME DartAgreement.skipped COMMAND ${CMAKE_COMMAND} -E echo
    "SKIPPED: DART 6.12 (libdart-dev, libdart-utils-urdf-dev) not found, or a sanitizer build")
  set_tests_properties(DartAgreement.skipped PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED")
endif()

# the layering of docs/architecture.md: every include allowed, each room in its
# library, and (--self-test) a forbidden include reported
add_test(NAME architecture.layering
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/architecture/layering_test.py ${PROJECT_SOURCE_DIR} --self-test)

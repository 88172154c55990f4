# libFuzzer targets (clang only): `make fuzz` builds them in build-fuzz and
# runs each for a bounded time. Inputs that crashed are kept in fuzz/regressions/
# and replayed by the ordinary test suite.
foreach(target yaml urdf expression hybrid compiled)
  add_executable(fuzz_${target} ${target}_fuzz.cpp)
  target_link_libraries(fuzz_${target} PRIVATE eom::eom)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
target_compile_definitions(fuzz_hybrid PRIVATE EOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           EOM_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/../shared/robots")

# Fuzz targets (fuzz_targets.h): a library shared by the libFuzzer binaries
# (RIDGELINE_FUZZ=ON, clang) and by fuzz_regression_test (every build),
# which replays the inputs in regressions/. ridgeline-fuzz-seeds writes the
# seed corpora; tests/fuzz/run-ci.sh builds and runs all of it in CI.
add_library(ridgeline_fuzz_targets STATIC
  detect_upload_target.cc
  draco_decode_target.cc
  mesh_reader_target.cc
)
target_include_directories(ridgeline_fuzz_targets PUBLIC ${PROJECT_SOURCE_DIR})
# draco_decode_target decodes in the server's child process, this one.
target_compile_definitions(ridgeline_fuzz_targets PRIVATE
  RIDGELINE_DRACO_DECODER="$<TARGET_FILE:ridgeline-draco-decoder>")
add_dependencies(ridgeline_fuzz_targets ridgeline-draco-decoder)
target_link_libraries(ridgeline_fuzz_targets PUBLIC
  ridgeline_server_lib ridgeline_wire ridgeline_core)
ridgeline_strict_warnings(ridgeline_fuzz_targets)

ridgeline_add_test(fuzz_regression_test SOURCES fuzz_regression_test.cc
  LIBS ridgeline_fuzz_targets)
target_compile_definitions(fuzz_regression_test PRIVATE
  RIDGELINE_FUZZ_REGRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/regressions")

add_executable(ridgeline-fuzz-seeds fuzz_seeds.cc)
target_link_libraries(ridgeline-fuzz-seeds PRIVATE
  ridgeline_test_fixtures ridgeline_wire ridgeline_core)
target_compile_definitions(ridgeline-fuzz-seeds PRIVATE
  RIDGELINE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data")
ridgeline_strict_warnings(ridgeline-fuzz-seeds)

if(RIDGELINE_FUZZ)
  foreach(pair "draco_decode;FuzzDracoDecode" "mesh_reader;FuzzMeshReader"
               "detect_upload;FuzzDetectUpload")
    list(GET pair 0 name)
    list(GET pair 1 function)
    add_executable(${name}_fuzzer fuzzer_main.cc)
    target_compile_definitions(${name}_fuzzer PRIVATE
      RIDGELINE_FUZZ_TARGET=${function})
    target_link_libraries(${name}_fuzzer PRIVATE ridgeline_fuzz_targets)
    target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
    ridgeline_strict_warnings(${name}_fuzzer)
  endforeach()
endif()

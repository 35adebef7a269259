# ridgeline-bench: one binary that times every layer on the same meshes in
# one run and prints one table (ratios against the measures pass
# measured in the same run, medians of several repetitions). Speed is only
# ever measured here, never asserted in a test.
add_executable(ridgeline-bench ridgeline_bench.cc hub_table.cc client_table.cc
  pass_pairs.cc)
target_link_libraries(ridgeline-bench PRIVATE
  ridgeline_test_fixtures
  ridgeline_core
  ridgeline_wire
  ridgeline_server_lib
  ridgeline_client_lib
  absl::strings
  absl::time
  Threads::Threads)
target_compile_definitions(ridgeline-bench PRIVATE
  RIDGELINE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data"
  RIDGELINE_DRACO_DECODER="$<TARGET_FILE:ridgeline-draco-decoder>")
add_dependencies(ridgeline-bench ridgeline-draco-decoder)
ridgeline_strict_warnings(ridgeline-bench)

# Google Benchmark of intake alone (arrays -> half-edge mesh), for profiling
# that stage in isolation.
find_package(benchmark CONFIG REQUIRED)
add_executable(intake_benchmark intake_benchmark.cc)
target_link_libraries(intake_benchmark PRIVATE ridgeline_core benchmark::benchmark)
ridgeline_strict_warnings(intake_benchmark)

# `cmake --build build --target bench` builds the tool and prints the table.
# Progress and the server's request log go to bench-log.txt in the build
# directory; the table goes to the terminal.
add_custom_target(bench
  COMMAND sh -c "$<TARGET_FILE:ridgeline-bench> 2>${PROJECT_BINARY_DIR}/bench-log.txt"
  DEPENDS ridgeline-bench
  VERBATIM
  USES_TERMINAL
  COMMENT "Running ridgeline-bench (a few minutes)")

# ridgeline-file-bench: from a file on disk to features, in every face
# order, and the whole CLI process (see the file's header).
add_executable(ridgeline-file-bench file_bench.cc)
target_link_libraries(ridgeline-file-bench PRIVATE
  ridgeline_test_fixtures
  ridgeline_core
  ridgeline_server_lib
  absl::strings
  absl::time)
target_compile_definitions(ridgeline-file-bench PRIVATE
  RIDGELINE_CLI="$<TARGET_FILE:ridgeline>")
add_dependencies(ridgeline-file-bench ridgeline)
ridgeline_strict_warnings(ridgeline-file-bench)

# ridgeline-attack-probe: the cost of each hostile input, measured.
add_executable(ridgeline-attack-probe attack_probe.cc)
target_link_libraries(ridgeline-attack-probe PRIVATE
  ridgeline_core ridgeline_wire ridgeline_server_lib absl::time)
target_compile_definitions(ridgeline-attack-probe PRIVATE
  RIDGELINE_DRACO_DECODER="$<TARGET_FILE:ridgeline-draco-decoder>")
add_dependencies(ridgeline-attack-probe ridgeline-draco-decoder)
ridgeline_strict_warnings(ridgeline-attack-probe)

# ridgeline-isolation-bench: decoding in the server's child process against
# decoding in process (server/isolated_decode.h), wall and CPU.
add_executable(ridgeline-isolation-bench isolation_bench.cc)
target_link_libraries(ridgeline-isolation-bench PRIVATE
  ridgeline_test_fixtures ridgeline_server_lib ridgeline_wire absl::time)
target_compile_definitions(ridgeline-isolation-bench PRIVATE
  RIDGELINE_DRACO_DECODER="$<TARGET_FILE:ridgeline-draco-decoder>")
add_dependencies(ridgeline-isolation-bench ridgeline-draco-decoder)
ridgeline_strict_warnings(ridgeline-isolation-bench)

# Benchmarks: speed is measured here, never asserted in tests.
find_package(benchmark CONFIG REQUIRED)

add_executable(intake_benchmark intake_benchmark.cc)
target_link_libraries(intake_benchmark PRIVATE ridgeline_core benchmark::benchmark)
ridgeline_strict_warnings(intake_benchmark)

# ridgeline_client_lib: the client library (connections, retries, mesh
# input, batches, JSON). ridgeline: the CLI; its flags live only in main.cc.
# Cairo draws the pictures (render, report thumbnails); nlohmann-json reads
# results back for `ridgeline render --result`.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET GLOBAL cairo)
find_package(nlohmann_json CONFIG REQUIRED)

add_library(ridgeline_client_lib
  batch_runner.cc
  batch_summary.cc
  cli_args.cc
  command_help.cc
  exports.cc
  feature_client.cc
  html_report.cc
  json_writer.cc
  match_json.cc
  match_runner.cc
  mesh_input.cc
  output_plan.cc
  progress_display.cc
  render.cc
  result_json.cc
  result_json_reader.cc
)
target_link_libraries(ridgeline_client_lib
  PUBLIC
    ridgeline_wire
    ridgeline_core
    gRPC::grpc++
    absl::cord
    absl::flags
    absl::flags_reflection
    absl::status
    absl::statusor
    absl::str_format
    absl::strings
    absl::time
    Threads::Threads
  PRIVATE
    PkgConfig::CAIRO
    nlohmann_json::nlohmann_json
)
target_compile_definitions(ridgeline_client_lib PRIVATE
  RIDGELINE_VERSION="${PROJECT_VERSION}")
ridgeline_strict_warnings(ridgeline_client_lib)

add_executable(ridgeline main.cc)
target_link_libraries(ridgeline PRIVATE
  ridgeline_client_lib
  absl::flags
)
ridgeline_strict_warnings(ridgeline)

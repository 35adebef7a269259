# ridgeline_client_lib: the client library (connections, retries, mesh
# input, batches, JSON). ridgeline: the CLI; its flags live only in main.cc.
add_library(ridgeline_client_lib
  batch_runner.cc
  feature_client.cc
  json_writer.cc
  match_json.cc
  match_runner.cc
  mesh_input.cc
  progress_display.cc
  result_json.cc
)
target_link_libraries(ridgeline_client_lib
  PUBLIC
    ridgeline_wire
    ridgeline_core
    gRPC::grpc++
    absl::cord
    absl::status
    absl::statusor
    absl::str_format
    absl::strings
    absl::time
    Threads::Threads
)
ridgeline_strict_warnings(ridgeline_client_lib)

add_executable(ridgeline main.cc)
target_link_libraries(ridgeline PRIVATE
  ridgeline_client_lib
  absl::flags
  absl::flags_parse
  absl::flags_usage
)
ridgeline_strict_warnings(ridgeline)

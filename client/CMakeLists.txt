# ridgeline_client_lib: the client library (connections, retries, JSON).
# ridgeline: the CLI; its flags live only in main.cc.
add_library(ridgeline_client_lib
  feature_client.cc
  json_writer.cc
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
    absl::strings
    absl::time
)
ridgeline_strict_warnings(ridgeline_client_lib)

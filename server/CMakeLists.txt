# ridgeline_server_lib: the service, its limits, auth and worker pool.
# ridgeline-server: the binary; its flags live only in main.cc.
add_library(ridgeline_server_lib
  bearer_auth.cc
  call_admission.cc
  call_time_bounds.cc
  detect_job.cc
  detect_reactor.cc
  detect_upload.cc
  feature_service.cc
  malloc_policy.cc
  match_job.cc
  match_reactor.cc
  request_log.cc
  ridgeline_server.cc
  worker_pool.cc
)
target_link_libraries(ridgeline_server_lib
  PUBLIC
    ridgeline_wire
    ridgeline_core
    gRPC::grpc++
    gRPC::grpc++_reflection
    absl::status
    absl::statusor
    absl::strings
    absl::str_format
    absl::time
    Threads::Threads
)
ridgeline_strict_warnings(ridgeline_server_lib)

add_executable(ridgeline-server main.cc)
target_link_libraries(ridgeline-server PRIVATE
  ridgeline_server_lib
  absl::flags
  absl::flags_parse
  absl::flags_usage
)
ridgeline_strict_warnings(ridgeline-server)

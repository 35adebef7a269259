# ridgeline_server_lib: the service, its limits, auth, worker pool, logs and
# metrics (prometheus-cpp, Debian's prometheus-cpp-dev).
find_package(prometheus-cpp CONFIG REQUIRED)
# ridgeline-server: the binary; its flags live only in main.cc.
add_library(ridgeline_server_lib
  bearer_auth.cc
  call_admission.cc
  call_time_bounds.cc
  detect_job.cc
  detect_reactor.cc
  detect_upload.cc
  feature_service.cc
  isolated_decode.cc
  logging.cc
  malloc_policy.cc
  match_job.cc
  match_reactor.cc
  match_upload.cc
  memory_budget.cc
  mesh_upload.cc
  metrics.cc
  request_log.cc
  resources.cc
  ridgeline_server.cc
  worker_pool.cc
)
target_link_libraries(ridgeline_server_lib
  PUBLIC
    ridgeline_wire
    ridgeline_core
    gRPC::grpc++
    gRPC::grpc++_reflection
    prometheus-cpp::pull
    absl::status
    absl::statusor
    absl::strings
    absl::str_format
    absl::time
    Threads::Threads
)
ridgeline_strict_warnings(ridgeline_server_lib)

# The child every upload is decoded in (server/isolated_decode.h), built
# next to ridgeline-server, where the server looks for it by default.
add_executable(ridgeline-draco-decoder draco_decoder_main.cc)
target_link_libraries(ridgeline-draco-decoder PRIVATE ridgeline_draco)
ridgeline_strict_warnings(ridgeline-draco-decoder)

add_executable(ridgeline-server main.cc)
add_dependencies(ridgeline-server ridgeline-draco-decoder)
target_link_libraries(ridgeline-server PRIVATE
  ridgeline_server_lib
  absl::flags
  absl::flags_parse
  absl::flags_reflection
  absl::flags_usage
)
ridgeline_strict_warnings(ridgeline-server)

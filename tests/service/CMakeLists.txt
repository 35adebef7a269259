ridgeline_add_test(grpc_status_test SOURCES grpc_status_test.cc LIBS ridgeline_wire)
ridgeline_add_test(draco_codec_test SOURCES draco_codec_test.cc LIBS ridgeline_wire draco::draco)

# Tests that start real server (and client) processes from the build tree.
add_library(ridgeline_server_process STATIC server_process.cc)
target_link_libraries(ridgeline_server_process PUBLIC absl::status absl::statusor
  absl::strings GTest::gtest)
target_include_directories(ridgeline_server_process PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(ridgeline_server_process PRIVATE
  RIDGELINE_BINARY_DIR="${PROJECT_BINARY_DIR}")
ridgeline_strict_warnings(ridgeline_server_process)

ridgeline_add_test(service_round_trip_test SOURCES service_round_trip_test.cc
  LIBS ridgeline_client_lib ridgeline_server_process ridgeline_test_fixtures)
add_dependencies(service_round_trip_test ridgeline-server)
ridgeline_add_test(wire_conversion_test SOURCES wire_conversion_test.cc LIBS ridgeline_wire)
ridgeline_add_test(json_writer_test SOURCES json_writer_test.cc LIBS ridgeline_client_lib)

add_library(ridgeline_raw_detect STATIC raw_detect.cc)
target_link_libraries(ridgeline_raw_detect PUBLIC ridgeline_wire absl::time)
ridgeline_strict_warnings(ridgeline_raw_detect)

ridgeline_add_test(service_errors_test SOURCES service_errors_test.cc
  LIBS ridgeline_client_lib ridgeline_raw_detect ridgeline_server_process
       ridgeline_test_fixtures draco::draco)
add_dependencies(service_errors_test ridgeline-server)

ridgeline_add_test(service_lifecycle_test SOURCES service_lifecycle_test.cc
  LIBS ridgeline_client_lib ridgeline_raw_detect ridgeline_server_process
       ridgeline_test_fixtures absl::synchronization)
add_dependencies(service_lifecycle_test ridgeline-server)

ridgeline_add_test(service_security_test SOURCES service_security_test.cc
  LIBS ridgeline_client_lib ridgeline_raw_detect ridgeline_server_process
       ridgeline_test_fixtures)
add_dependencies(service_security_test ridgeline-server ridgeline)

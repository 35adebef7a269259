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

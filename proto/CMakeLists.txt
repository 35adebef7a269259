# ridgeline_wire: the generated protobuf/gRPC code for proto/ridgeline/v1,
# the Draco mesh codec and the proto <-> core conversions. Server and client
# both link it; core never does.
add_library(ridgeline_wire
  draco_codec.cc
  grpc_status.cc
  ridgeline/v1/feature_service.proto
  sha256.cc
  wire_conversion.cc
)
protobuf_generate(TARGET ridgeline_wire LANGUAGE cpp)
protobuf_generate(TARGET ridgeline_wire LANGUAGE grpc
  GENERATE_EXTENSIONS .grpc.pb.h .grpc.pb.cc
  PLUGIN "protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>")

# Generated code is not ours to keep warning-free.
set_source_files_properties(
  ${CMAKE_CURRENT_BINARY_DIR}/ridgeline/v1/feature_service.pb.cc
  ${CMAKE_CURRENT_BINARY_DIR}/ridgeline/v1/feature_service.grpc.pb.cc
  PROPERTIES COMPILE_OPTIONS "-w")

target_include_directories(ridgeline_wire PUBLIC
  ${PROJECT_SOURCE_DIR}
  ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(ridgeline_wire
  PUBLIC
    ridgeline_core
    protobuf::libprotobuf
    gRPC::grpc++
    absl::status
    absl::statusor
    absl::strings
  PRIVATE
    draco::draco
    OpenSSL::Crypto
)
ridgeline_strict_warnings(ridgeline_wire)

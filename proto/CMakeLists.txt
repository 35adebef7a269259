# ridgeline_wire: the generated protobuf/gRPC code for proto/ridgeline/v1,
# the Draco mesh codec and the proto <-> core conversions. Server and client
# both link it; core never does.
# ridgeline_draco: decoding alone, all that ridgeline-draco-decoder (the
# child process the server decodes uploads in) links, so it starts fast.
add_library(ridgeline_draco STATIC
  draco_decode.cc
  draco_header.cc
  draco_reply.cc
)
target_include_directories(ridgeline_draco PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ridgeline_draco
  PUBLIC ridgeline_core absl::status absl::statusor absl::strings
  PRIVATE draco::draco)
ridgeline_strict_warnings(ridgeline_draco)

add_library(ridgeline_wire
  draco_codec.cc
  grpc_status.cc
  match_conversion.cc
  ridgeline/v1/feature_service.proto
  sha256.cc
  wire_conversion.cc
)
protobuf_generate(TARGET ridgeline_wire LANGUAGE cpp)
protobuf_generate(TARGET ridgeline_wire LANGUAGE grpc
  GENERATE_EXTENSIONS .grpc.pb.h .grpc.pb.cc
  PLUGIN "protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>")

# grpc.health.v1 stubs for clients (the server uses gRPC's built-in health
# service). The .proto ships in Debian's grpc-proto package.
set(RIDGELINE_HEALTH_PROTO_DIR /usr/share/grpc-proto CACHE PATH
    "Directory holding grpc/health/v1/health.proto")
set(health_out ${CMAKE_CURRENT_BINARY_DIR}/grpc/health/v1)
add_custom_command(
  OUTPUT ${health_out}/health.pb.cc ${health_out}/health.pb.h
         ${health_out}/health.grpc.pb.cc ${health_out}/health.grpc.pb.h
  COMMAND protobuf::protoc
  ARGS --cpp_out=${CMAKE_CURRENT_BINARY_DIR} --grpc_out=${CMAKE_CURRENT_BINARY_DIR}
       --plugin=protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>
       -I ${RIDGELINE_HEALTH_PROTO_DIR}
       ${RIDGELINE_HEALTH_PROTO_DIR}/grpc/health/v1/health.proto
  DEPENDS ${RIDGELINE_HEALTH_PROTO_DIR}/grpc/health/v1/health.proto
  COMMENT "Generating grpc.health.v1 stubs"
  VERBATIM)
target_sources(ridgeline_wire PRIVATE
  ${health_out}/health.pb.cc ${health_out}/health.grpc.pb.cc)

# Generated code is not ours to keep warning-free.
set_source_files_properties(
  ${CMAKE_CURRENT_BINARY_DIR}/ridgeline/v1/feature_service.pb.cc
  ${CMAKE_CURRENT_BINARY_DIR}/ridgeline/v1/feature_service.grpc.pb.cc
  ${health_out}/health.pb.cc
  ${health_out}/health.grpc.pb.cc
  PROPERTIES COMPILE_OPTIONS "-w")

target_include_directories(ridgeline_wire PUBLIC
  ${PROJECT_SOURCE_DIR}
  ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(ridgeline_wire
  PUBLIC
    ridgeline_core
    ridgeline_draco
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

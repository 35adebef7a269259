# The wire library (proto/), in process: status mapping, the Draco codec
# (with hand-built hostile bitstreams), and the Detect and Match
# conversions. tests/fuzz/run-ci.sh runs every test listed here under the
# sanitizers.
ridgeline_add_test(grpc_status_test SOURCES grpc_status_test.cc LIBS ridgeline_wire)
ridgeline_add_test(draco_codec_test SOURCES draco_codec_test.cc LIBS ridgeline_wire draco::draco)
ridgeline_add_test(wire_conversion_test SOURCES wire_conversion_test.cc LIBS ridgeline_wire)
ridgeline_add_test(match_conversion_test SOURCES match_conversion_test.cc
  LIBS ridgeline_wire ridgeline_test_fixtures)

# Python stubs of the protocol, generated at build time for the second,
# independent client (tests/server/python_client_test.py) and the Python
# client package's test (tests/client).
if(RIDGELINE_PYTHON_STUBS)
  set(py_out ${RIDGELINE_PYTHON_STUBS_DIR})
  set(grpc_protos ${RIDGELINE_HEALTH_PROTO_DIR}/grpc)
  set(py_plugin --plugin=protoc-gen-grpc_python=${RIDGELINE_GRPC_PYTHON_PLUGIN})
  add_custom_command(
    OUTPUT ${py_out}/ridgeline/v1/feature_service_pb2.py
           ${py_out}/ridgeline/v1/feature_service_pb2_grpc.py
           ${py_out}/health_pb2.py ${py_out}/health_pb2_grpc.py
           ${py_out}/reflection_pb2.py ${py_out}/reflection_pb2_grpc.py
    COMMAND ${CMAKE_COMMAND} -E make_directory ${py_out}
    COMMAND protobuf::protoc --python_out=${py_out} --grpc_python_out=${py_out}
            ${py_plugin} -I ${PROJECT_SOURCE_DIR}/proto
            ${PROJECT_SOURCE_DIR}/proto/ridgeline/v1/feature_service.proto
    COMMAND protobuf::protoc --python_out=${py_out} --grpc_python_out=${py_out}
            ${py_plugin} -I ${grpc_protos}/health/v1
            ${grpc_protos}/health/v1/health.proto
    COMMAND protobuf::protoc --python_out=${py_out} --grpc_python_out=${py_out}
            ${py_plugin} -I ${grpc_protos}/reflection/v1alpha
            ${grpc_protos}/reflection/v1alpha/reflection.proto
    DEPENDS ${PROJECT_SOURCE_DIR}/proto/ridgeline/v1/feature_service.proto
    COMMENT "Generating Python stubs for the Python client tests"
    VERBATIM)
  add_custom_target(ridgeline_python_stubs ALL DEPENDS
    ${py_out}/ridgeline/v1/feature_service_pb2.py)
endif()

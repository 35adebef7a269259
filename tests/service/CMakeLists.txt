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
add_dependencies(service_round_trip_test ridgeline-server ridgeline)
ridgeline_add_test(wire_conversion_test SOURCES wire_conversion_test.cc LIBS ridgeline_wire)
ridgeline_add_test(json_writer_test SOURCES json_writer_test.cc LIBS ridgeline_client_lib)
ridgeline_add_test(bearer_auth_test SOURCES bearer_auth_test.cc LIBS ridgeline_server_lib)
ridgeline_add_test(request_log_test SOURCES request_log_test.cc LIBS ridgeline_server_lib)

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

# The second, independent client: Python stubs generated at build time.
find_program(RIDGELINE_GRPC_PYTHON_PLUGIN grpc_python_plugin)
set(RIDGELINE_SYSTEM_PYTHON /usr/bin/python3 CACHE FILEPATH
    "The Python whose grpcio is Debian's python3-grpcio")
if(RIDGELINE_GRPC_PYTHON_PLUGIN AND EXISTS ${RIDGELINE_SYSTEM_PYTHON})
  set(py_out ${CMAKE_CURRENT_BINARY_DIR}/python)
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
    COMMENT "Generating Python stubs for the Python client test"
    VERBATIM)
  add_custom_target(ridgeline_python_stubs ALL DEPENDS
    ${py_out}/ridgeline/v1/feature_service_pb2.py)
  add_test(NAME python_client_test
    COMMAND ${RIDGELINE_SYSTEM_PYTHON}
            ${CMAKE_CURRENT_SOURCE_DIR}/python_client_test.py
            $<TARGET_FILE:ridgeline-server> ${py_out})
  set_tests_properties(python_client_test PROPERTIES TIMEOUT 60)
endif()

ridgeline_add_test(match_conversion_test SOURCES match_conversion_test.cc
  LIBS ridgeline_wire ridgeline_test_fixtures)
ridgeline_add_test(match_service_test SOURCES match_service_test.cc
  LIBS ridgeline_client_lib ridgeline_server_process ridgeline_test_fixtures)
add_dependencies(match_service_test ridgeline-server ridgeline)

# Operations: cgroup limits, the memory budget, metrics, logs, environment.
ridgeline_add_test(resources_test SOURCES resources_test.cc LIBS ridgeline_server_lib)
ridgeline_add_test(memory_budget_test SOURCES memory_budget_test.cc
  LIBS ridgeline_server_lib)
ridgeline_add_test(service_operations_test SOURCES service_operations_test.cc
  LIBS ridgeline_raw_detect ridgeline_server_process ridgeline_test_fixtures)
add_dependencies(service_operations_test ridgeline-server)

# The Kubernetes manifests and compose files, rendered and checked offline.
find_program(RIDGELINE_KUBECTL kubectl)
if(RIDGELINE_KUBECTL AND EXISTS ${RIDGELINE_SYSTEM_PYTHON})
  add_test(NAME k8s_manifests_test
    COMMAND ${RIDGELINE_SYSTEM_PYTHON}
            ${PROJECT_SOURCE_DIR}/deploy/k8s/check-manifests.py ${RIDGELINE_KUBECTL})
  set_tests_properties(k8s_manifests_test PROPERTIES TIMEOUT 60)
endif()

# The Python client package (client/python) against a real server, its
# stubs from the directory above.
if(RIDGELINE_GRPC_PYTHON_PLUGIN AND EXISTS ${RIDGELINE_SYSTEM_PYTHON})
  add_test(NAME python_package_test
    COMMAND ${CMAKE_COMMAND} -E env
            PYTHONPATH=${PROJECT_SOURCE_DIR}/client/python:${py_out}
            ${RIDGELINE_SYSTEM_PYTHON}
            ${PROJECT_SOURCE_DIR}/client/python/tests/test_ridgeline.py
            $<TARGET_FILE:ridgeline-server> $<TARGET_FILE:ridgeline>
            ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_package_test PROPERTIES TIMEOUT 120)
endif()

# Scale-out: a batch spread over 3 real servers (comma list and DNS), one
# killed mid-batch (tests/benchmarks/scale_out.py; without --check it is the
# throughput benchmark).
if(EXISTS ${RIDGELINE_SYSTEM_PYTHON})
  add_test(NAME scale_out_test
    COMMAND ${RIDGELINE_SYSTEM_PYTHON}
            ${PROJECT_SOURCE_DIR}/tests/benchmarks/scale_out.py
            $<TARGET_FILE:ridgeline-server> $<TARGET_FILE:ridgeline>
            ${PROJECT_SOURCE_DIR} --check)
  set_tests_properties(scale_out_test PROPERTIES TIMEOUT 300)
endif()
ridgeline_add_test(service_hardening_test SOURCES service_hardening_test.cc
  LIBS ridgeline_client_lib ridgeline_raw_detect ridgeline_server_process
       ridgeline_test_fixtures absl::synchronization)
add_dependencies(service_hardening_test ridgeline-server)
ridgeline_add_test(detect_upload_test SOURCES detect_upload_test.cc
  LIBS ridgeline_server_lib)

# Alone: it measures its own server's latency and RSS, and other tests'
# servers starving it of the 2 cores only make its verdicts noisier.
ridgeline_add_test(service_soak_test SOURCES service_soak_test.cc
  LIBS ridgeline_raw_detect ridgeline_server_process ridgeline_test_fixtures
  PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
add_dependencies(service_soak_test ridgeline-server)

# The server (server/): its parts in process, then real ridgeline-server
# processes started from the build tree.

# Unit tests of the server's parts, without a server process: the worker
# pool, the admission gate and StreamingCall (driven through a fake stream,
# gRPC's own seam for a call's transport), auth, logs, limits and uploads.
ridgeline_add_test(worker_pool_test SOURCES worker_pool_test.cc
  LIBS ridgeline_server_lib)
ridgeline_add_test(admission_gate_test SOURCES admission_gate_test.cc
  LIBS ridgeline_server_lib)
ridgeline_add_test(streaming_call_test SOURCES streaming_call_test.cc
  LIBS ridgeline_server_lib absl::synchronization)
# The upload state machines, apart from gRPC: one mesh's buffer and checks
# (MeshUpload), and Match's two-mesh request stream built on it.
ridgeline_add_test(mesh_upload_test SOURCES mesh_upload_test.cc
  LIBS ridgeline_server_lib)
ridgeline_add_test(match_upload_test SOURCES match_upload_test.cc
  LIBS ridgeline_server_lib)
ridgeline_add_test(upload_call_test SOURCES upload_call_test.cc
  LIBS ridgeline_server_lib absl::synchronization)
ridgeline_add_test(bearer_auth_test SOURCES bearer_auth_test.cc LIBS ridgeline_server_lib)
ridgeline_add_test(request_log_test SOURCES request_log_test.cc LIBS ridgeline_server_lib)
ridgeline_add_test(detect_upload_test SOURCES detect_upload_test.cc
  LIBS ridgeline_server_lib)
# Operations: cgroup limits and the memory budget.
ridgeline_add_test(resources_test SOURCES resources_test.cc LIBS ridgeline_server_lib)
ridgeline_add_test(memory_budget_test SOURCES memory_budget_test.cc
  LIBS ridgeline_server_lib)

# Decoding in a child process: the real decoder and a misbehaving one
# (fake_draco_decoder.cc), both real processes.
add_executable(fake-draco-decoder fake_draco_decoder.cc)
target_link_libraries(fake-draco-decoder PRIVATE ridgeline_draco)
ridgeline_strict_warnings(fake-draco-decoder)

# Tests that start real server (and client) processes from the build tree
# (tests/client uses it too).
add_library(ridgeline_server_process STATIC server_process.cc server_metrics.cc)
target_link_libraries(ridgeline_server_process PUBLIC absl::status absl::statusor
  absl::strings GTest::gtest)
target_include_directories(ridgeline_server_process PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(ridgeline_server_process PRIVATE
  RIDGELINE_BINARY_DIR="${PROJECT_BINARY_DIR}")
ridgeline_strict_warnings(ridgeline_server_process)

# Hand-built Detect streams, for tests that break the protocol on purpose.
add_library(ridgeline_raw_detect STATIC raw_detect.cc)
target_link_libraries(ridgeline_raw_detect PUBLIC ridgeline_wire absl::time)
ridgeline_strict_warnings(ridgeline_raw_detect)

ridgeline_add_test(isolated_decode_test SOURCES isolated_decode_test.cc
  LIBS ridgeline_client_lib ridgeline_server_lib ridgeline_server_process
       ridgeline_test_fixtures)
target_compile_definitions(isolated_decode_test PRIVATE
  RIDGELINE_FAKE_DRACO_DECODER="$<TARGET_FILE:fake-draco-decoder>")
add_dependencies(isolated_decode_test fake-draco-decoder ridgeline-server)

ridgeline_add_test(service_round_trip_test SOURCES service_round_trip_test.cc
  LIBS ridgeline_client_lib ridgeline_server_process ridgeline_test_fixtures)
add_dependencies(service_round_trip_test ridgeline-server ridgeline)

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

ridgeline_add_test(match_service_test SOURCES match_service_test.cc
  LIBS ridgeline_client_lib ridgeline_server_process ridgeline_test_fixtures)
add_dependencies(match_service_test ridgeline-server ridgeline)

# Ridgeline's rules switched off by name over the wire and on the CLI.
ridgeline_add_test(service_rules_test SOURCES service_rules_test.cc
  LIBS ridgeline_client_lib ridgeline_server_process)
add_dependencies(service_rules_test ridgeline-server ridgeline)

# What an operator sees: metrics, logs, environment, the memory budget.
ridgeline_add_test(service_operations_test SOURCES service_operations_test.cc
  LIBS ridgeline_raw_detect ridgeline_server_process ridgeline_test_fixtures)
add_dependencies(service_operations_test ridgeline-server)

ridgeline_add_test(service_hardening_test SOURCES service_hardening_test.cc
  LIBS ridgeline_client_lib ridgeline_raw_detect ridgeline_server_process
       ridgeline_test_fixtures absl::synchronization)
add_dependencies(service_hardening_test ridgeline-server)

# Alone: it measures its own server's latency and RSS, and other tests'
# servers starving it of the 2 cores only make its verdicts noisier.
ridgeline_add_test(service_soak_test SOURCES service_soak_test.cc
  LIBS ridgeline_raw_detect ridgeline_server_process ridgeline_test_fixtures
  PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
add_dependencies(service_soak_test ridgeline-server)

# The second, independent client: Python's grpcio and the stubs generated
# in tests/proto, against a real server.
if(RIDGELINE_PYTHON_STUBS)
  add_test(NAME python_client_test
    COMMAND ${RIDGELINE_SYSTEM_PYTHON}
            ${CMAKE_CURRENT_SOURCE_DIR}/python_client_test.py
            $<TARGET_FILE:ridgeline-server> ${RIDGELINE_PYTHON_STUBS_DIR})
  set_tests_properties(python_client_test PROPERTIES TIMEOUT 60)
endif()

# The Kubernetes manifests and compose files the server ships with,
# rendered and checked offline.
find_program(RIDGELINE_KUBECTL kubectl)
if(RIDGELINE_KUBECTL AND EXISTS ${RIDGELINE_SYSTEM_PYTHON})
  add_test(NAME k8s_manifests_test
    COMMAND ${RIDGELINE_SYSTEM_PYTHON}
            ${PROJECT_SOURCE_DIR}/deploy/k8s/check-manifests.py ${RIDGELINE_KUBECTL})
  set_tests_properties(k8s_manifests_test PROPERTIES TIMEOUT 60)
endif()

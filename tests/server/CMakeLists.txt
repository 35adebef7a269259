# Unit tests of the server's parts, without a server process: the worker
# pool, the admission gate and StreamingCall (driven through a fake stream,
# gRPC's own seam for a call's transport).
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

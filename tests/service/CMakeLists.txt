ridgeline_add_test(grpc_status_test SOURCES grpc_status_test.cc LIBS ridgeline_wire)
ridgeline_add_test(draco_codec_test SOURCES draco_codec_test.cc LIBS ridgeline_wire draco::draco)

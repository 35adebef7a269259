# The CLI and the files users take away (exports, pictures, reports),
# exercised through the real binaries.
ridgeline_add_test(cli_test SOURCES cli_test.cc
  LIBS ridgeline_client_lib ridgeline_server_process)
target_compile_definitions(cli_test PRIVATE RIDGELINE_VERSION="${PROJECT_VERSION}")
add_dependencies(cli_test ridgeline ridgeline-server)

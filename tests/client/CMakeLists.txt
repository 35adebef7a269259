# The client (client/): the CLI and the files users take away (exports,
# pictures, reports), exercised through the real binaries; the Python client
# package; spreading a batch over several servers.
ridgeline_add_test(cli_test SOURCES cli_test.cc
  LIBS ridgeline_client_lib ridgeline_server_process)
target_compile_definitions(cli_test PRIVATE RIDGELINE_VERSION="${PROJECT_VERSION}")
add_dependencies(cli_test ridgeline ridgeline-server)

# VTK's own reader on the .vtp export (Debian's python3-vtk9).
add_test(NAME vtk_export_test
  COMMAND ${RIDGELINE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/vtk_export_test.py
          $<TARGET_FILE:ridgeline> ${PROJECT_SOURCE_DIR}/tests/data/fandisk.off)
set_tests_properties(vtk_export_test PROPERTIES TIMEOUT 120)

ridgeline_add_test(render_test SOURCES render_test.cc
  LIBS ridgeline_client_lib ridgeline_test_fixtures PkgConfig::CAIRO)

# The HTML report in a real headless Chromium (Debian's chromium).
find_program(RIDGELINE_CHROMIUM chromium)
if(RIDGELINE_CHROMIUM)
  add_test(NAME report_chromium_test
    COMMAND ${RIDGELINE_SYSTEM_PYTHON}
            ${CMAKE_CURRENT_SOURCE_DIR}/report_chromium_test.py
            $<TARGET_FILE:ridgeline> ${RIDGELINE_CHROMIUM}
            ${PROJECT_SOURCE_DIR}/tests/data)
  set_tests_properties(report_chromium_test PROPERTIES TIMEOUT 180)
endif()

ridgeline_add_test(result_json_reader_test SOURCES result_json_reader_test.cc
  LIBS ridgeline_client_lib ridgeline_test_fixtures)
ridgeline_add_test(json_writer_test SOURCES json_writer_test.cc LIBS ridgeline_client_lib)

# The Python client package (client/python) against a real server, its
# stubs generated in tests/proto.
if(RIDGELINE_PYTHON_STUBS)
  add_test(NAME python_package_test
    COMMAND ${CMAKE_COMMAND} -E env
            PYTHONPATH=${PROJECT_SOURCE_DIR}/client/python:${RIDGELINE_PYTHON_STUBS_DIR}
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

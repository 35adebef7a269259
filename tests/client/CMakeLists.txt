# The CLI and the files users take away (exports, pictures, reports),
# exercised through the real binaries.
ridgeline_add_test(cli_test SOURCES cli_test.cc
  LIBS ridgeline_client_lib ridgeline_server_process)
target_compile_definitions(cli_test PRIVATE RIDGELINE_VERSION="${PROJECT_VERSION}")
add_dependencies(cli_test ridgeline ridgeline-server)

# VTK's own reader on the .vtp export (Debian's python3-vtk9).
set(RIDGELINE_SYSTEM_PYTHON /usr/bin/python3 CACHE FILEPATH
    "The Python whose grpcio is Debian's python3-grpcio")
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

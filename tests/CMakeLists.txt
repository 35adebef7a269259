# Test binaries, one per stage or component, each registered with CTest.
# Tests read no data from outside the repository: what they need is in
# tests/data (with its attribution) or built in code by tests/fixtures.

# ridgeline_add_test(NAME SOURCES a.cc b.cc LIBS lib1 lib2 [PROPERTIES ...])
# ONE_PROCESS: run the binary as one CTest test instead of one process per
# test case (for suites whose shared set-up dominates, like the accuracy
# suite's).
function(ridgeline_add_test name)
  cmake_parse_arguments(ARG "ONE_PROCESS" "" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    RIDGELINE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data"
    RIDGELINE_BINARY_DIR="${PROJECT_BINARY_DIR}"
    RIDGELINE_DRACO_DECODER="$<TARGET_FILE:ridgeline-draco-decoder>")
  add_dependencies(${name} ridgeline-draco-decoder)
  ridgeline_strict_warnings(${name})
  if(ARG_ONE_PROCESS)
    add_test(NAME ${name} COMMAND ${name})
    if(ARG_PROPERTIES)
      set_tests_properties(${name} PROPERTIES ${ARG_PROPERTIES})
    endif()
  elseif(ARG_PROPERTIES)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${ARG_PROPERTIES})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# The system Python (Debian's python3-grpcio, python3-vtk9) runs the Python
# tests; the Python stubs of the wire protocol, generated in tests/proto,
# land in RIDGELINE_PYTHON_STUBS_DIR for the tests in tests/server and
# tests/client.
set(RIDGELINE_SYSTEM_PYTHON /usr/bin/python3 CACHE FILEPATH
    "The Python whose grpcio is Debian's python3-grpcio")
find_program(RIDGELINE_GRPC_PYTHON_PLUGIN grpc_python_plugin)
set(RIDGELINE_PYTHON_STUBS_DIR ${CMAKE_CURRENT_BINARY_DIR}/python)
if(RIDGELINE_GRPC_PYTHON_PLUGIN AND EXISTS ${RIDGELINE_SYSTEM_PYTHON})
  set(RIDGELINE_PYTHON_STUBS ON)
else()
  set(RIDGELINE_PYTHON_STUBS OFF)
endif()

# One directory per part of the tree they test: tests/core for core/,
# tests/proto for the wire library, tests/server and tests/client for the
# two programs (their parts in process, and real processes end to end).
foreach(area fixtures core proto server client fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# Benchmarks reuse the fixtures library, so they live under tests/.
if(RIDGELINE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

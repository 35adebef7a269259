cmake_minimum_required(VERSION 3.25)
project(ridgeline VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(RIDGELINE_BUILD_TESTS "Build the test suite" ON)
option(RIDGELINE_BUILD_BENCHMARKS "Build the benchmarks" ON)
# CI's second build (tests/fuzz/run-ci.sh): clang with ASan+UBSan on every
# target and libFuzzer coverage, plus the fuzzer binaries.
option(RIDGELINE_FUZZ "Sanitized build with the libFuzzer targets (clang)" OFF)
if(RIDGELINE_FUZZ)
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link
                      -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every dependency comes from Debian 12 packages (deploy/install-deps.sh).
find_package(absl CONFIG REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)
find_package(Threads REQUIRED)

# Warnings as errors on our own targets only; generated code gets warnings off.
# The sanitizer build (clang) warns but does not fail: gcc's -Werror build is
# the gate, and clang knows neither gcc's pragmas nor all of its warnings.
function(ridgeline_strict_warnings target)
  if(RIDGELINE_FUZZ)
    target_compile_options(${target} PRIVATE -Wall -Wextra
                           -Wno-unknown-warning-option)
  else()
    target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
  endif()
endfunction()

add_subdirectory(core)

# The wire, server and client layers need gRPC, protobuf and Draco; core does not.
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)
find_package(draco CONFIG REQUIRED)
find_package(OpenSSL REQUIRED)
add_subdirectory(proto)
add_subdirectory(server)
add_subdirectory(client)

if(RIDGELINE_BUILD_TESTS)
  enable_testing()
  find_package(GTest CONFIG REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

# ridgeline_core: the detector. OpenMesh + Abseil only: no gRPC, protobuf or
# Draco may appear here (adapters live in proto/, server/, client/).
add_library(ridgeline_core
  detect_options.cc
  mesh_file_reader.cc
  mesh_intake.cc
  vertex_weld.cc
)
target_include_directories(ridgeline_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(ridgeline_core PUBLIC _USE_MATH_DEFINES)
target_link_libraries(ridgeline_core
  PUBLIC
    OpenMeshCore
    absl::status
    absl::statusor
    absl::strings
    absl::time
    Threads::Threads
)
ridgeline_strict_warnings(ridgeline_core)

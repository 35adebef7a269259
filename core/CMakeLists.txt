# ridgeline_core: the detector. OpenMesh + Abseil only: no gRPC, protobuf or
# Draco may appear here (adapters live in proto/, server/, client/).
add_library(ridgeline_core
  box_tree.cc
  corner_matching.cc
  curve_breaking.cc
  curve_correspondence.cc
  curve_growing.cc
  curve_index.cc
  curve_matching.cc
  detect.cc
  detect_and_match.cc
  detect_options.cc
  edge_contrast.cc
  edge_strength.cc
  falseness.cc
  feature_matching.cc
  feature_topology.cc
  line_smoothing.cc
  local_noise.cc
  hub_index.cc
  matching_mesh.cc
  measures.cc
  mesh_file_reader.cc
  mesh_intake.cc
  polyline.cc
  stage_clock.cc
  topology_to_input.cc
  url_thresholds.cc
  vertex_strength.cc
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

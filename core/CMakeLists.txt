# ridgeline_core: the detector. OpenMesh + Abseil only: no gRPC, protobuf or
# Draco may appear here (adapters live in proto/, server/, client/).
add_library(ridgeline_core
  asserted_features.cc
  box_tree.cc
  corner_matching.cc
  corner_bridges.cc
  corner_connectors.cc
  crease_gaps.cc
  broad_flats.cc
  crease_lines.cc
  curve_breaking.cc
  curve_continuation.cc
  curve_detection.cc
  curve_correspondence.cc
  curve_growing.cc
  geometric_order.cc
  curve_index.cc
  curve_matching.cc
  detect.cc
  detect_and_match.cc
  detect_options.cc
  edge_across.cc
  edge_contrast.cc
  edge_strength.cc
  far_rims.cc
  falseness.cc
  fitted_creases.cc
  lone_crease.cc
  feature_geometry.cc
  feature_matching.cc
  feature_topology.cc
  line_smoothing.cc
  local_noise.cc
  noise_amplitude.cc
  hub_index.cc
  inscribed_cylinder.cc
  locality_order.cc
  matching_mesh.cc
  measures.cc
  mesh_file_reader.cc
  noisy_growing.cc
  obj_reader.cc
  off_reader.cc
  ply_header.cc
  ply_reader.cc
  smooth_folds.cc
  stl_reader.cc
  text_cursor.cc
  mesh_intake.cc
  intake_edges.cc
  intake_faces.cc
  intake_fans.cc
  intake_halfedges.cc
  intake_orientation.cc
  patch_segmentation.cc
  piece_spans.cc
  polyline.cc
  prepared_mesh.cc
  second_look.cc
  straight_lines.cc
  smooth_turning.cc
  stage_clock.cc
  topology_to_input.cc
  trihedral_corners.cc
  turn_corners.cc
  url_thresholds.cc
  vertex_strength.cc
  vertex_weld.cc
)
target_include_directories(ridgeline_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(ridgeline_core PUBLIC _USE_MATH_DEFINES)
target_link_libraries(ridgeline_core
  PUBLIC
    OpenMeshCore
    absl::flat_hash_map
    absl::status
    absl::statusor
    absl::strings
    absl::time
    Threads::Threads
)
# fast_float (header-only): correctly rounded text -> double, far faster
# than strtod and locale-free.
find_package(FastFloat CONFIG REQUIRED)
target_link_libraries(ridgeline_core PRIVATE FastFloat::fast_float)
ridgeline_strict_warnings(ridgeline_core)

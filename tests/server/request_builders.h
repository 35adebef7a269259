#ifndef RIDGELINE_TESTS_SERVER_REQUEST_BUILDERS_H_
#define RIDGELINE_TESTS_SERVER_REQUEST_BUILDERS_H_

// Request messages the server's tests build by hand, one field at a time:
// headers that declare sizes (and the Draco encoding every valid header
// has), and chunks. For a whole Detect stream of a real mesh, with its
// digest, see tests/server/raw_detect.h.

#include <cstdint>
#include <string>

#include "ridgeline/v1/feature_service.pb.h"

namespace ridgeline {

// A Detect header declaring `total_bytes` (0: none) under `request_id`
// ("": the server makes one up).
inline v1::DetectRequest DetectHeaderOf(uint64_t total_bytes,
                                        const std::string& request_id = "") {
  v1::DetectRequest r;
  r.mutable_header()->set_request_id(request_id);
  r.mutable_header()->set_encoding(v1::MESH_ENCODING_DRACO);
  r.mutable_header()->set_total_bytes(total_bytes);
  return r;
}

inline v1::DetectRequest DetectChunkOf(const std::string& bytes) {
  v1::DetectRequest r;
  r.set_chunk(bytes);
  return r;
}

// A Match header declaring each mesh's size, without digests.
inline v1::MatchRequest MatchHeaderOf(uint64_t total_a, uint64_t total_b) {
  v1::MatchRequest r;
  r.mutable_header()->set_encoding(v1::MESH_ENCODING_DRACO);
  r.mutable_header()->mutable_mesh_a()->set_total_bytes(total_a);
  r.mutable_header()->mutable_mesh_b()->set_total_bytes(total_b);
  return r;
}

inline v1::MatchRequest ChunkA(const std::string& bytes) {
  v1::MatchRequest r;
  r.set_chunk_a(bytes);
  return r;
}

inline v1::MatchRequest ChunkB(const std::string& bytes) {
  v1::MatchRequest r;
  r.set_chunk_b(bytes);
  return r;
}

}  // namespace ridgeline

#endif  // RIDGELINE_TESTS_SERVER_REQUEST_BUILDERS_H_

#ifndef RIDGELINE_TESTS_PROTO_DRACO_BOMBS_H_
#define RIDGELINE_TESTS_PROTO_DRACO_BOMBS_H_

#include <cstdint>
#include <string>

namespace ridgeline {

// Draco's varint: 7 bits a byte, low first.
inline void AppendVarint(uint64_t value, std::string* out) {
  do {
    const uint8_t low = value & 0x7f;
    value >>= 7;
    out->push_back(static_cast<char>(low | (value != 0 ? 0x80 : 0)));
  } while (value != 0);
}

// A Draco 2.2 triangle-mesh header with no metadata, for `method` (0
// sequential, 1 edgebreaker).
inline std::string DracoMeshHeader(uint8_t method) {
  std::string out("DRACO");
  out += {2, 2, 1, static_cast<char>(method), 0, 0};
  return out;
}

// The memory bomb: an edgebreaker header that declares `faces` faces (and
// as many symbols, and vertices) and carries no data. Draco zero-fills
// about 24 bytes per declared face before it finds the data missing.
inline std::string EdgebreakerBomb(uint32_t faces) {
  std::string out = DracoMeshHeader(1);
  out.push_back(0);           // Standard traversal.
  AppendVarint(faces, &out);  // Vertices.
  AppendVarint(faces, &out);  // Faces.
  out.push_back(0);           // No attribute data.
  AppendVarint(faces, &out);  // Symbols.
  AppendVarint(0, &out);      // Split symbols.
  return out;
}

// The same for sequential coding: one face, `points` points.
inline std::string SequentialBomb(uint32_t points) {
  std::string out = DracoMeshHeader(0);
  AppendVarint(1, &out);
  AppendVarint(points, &out);
  out.push_back(1);  // Uncompressed indices.
  out.append(12, '\0');
  return out;
}

}  // namespace ridgeline

#endif  // RIDGELINE_TESTS_PROTO_DRACO_BOMBS_H_

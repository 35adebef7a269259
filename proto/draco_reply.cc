#include "proto/draco_reply.h"

#include <algorithm>
#include <cstring>
#include <utility>

#include "absl/strings/str_cat.h"
#include "proto/draco_codec.h"

namespace ridgeline {
namespace {

constexpr char kMagic[8] = {'R', 'L', 'D', 'R', 'A', 'C', 'O', '1'};
constexpr uint32_t kMeshReply = 0;
constexpr uint32_t kErrorReply = 1;
constexpr uint32_t kMaxMessageBytes = 4096;
constexpr int64_t kHeaderBytes = sizeof(kMagic) + sizeof(uint32_t);
constexpr int64_t kVertexBytes = 3 * sizeof(double);
constexpr int64_t kFaceBytes = 3 * sizeof(uint32_t);

template <typename T>
void Append(const T& value, std::string* out) {
  out->append(reinterpret_cast<const char*>(&value), sizeof(T));
}

// Sequential reads off a reply; every read is checked against its end.
class ReplyReader {
 public:
  explicit ReplyReader(absl::string_view bytes) : rest_(bytes) {}

  template <typename T>
  bool Read(T* value) {
    if (rest_.size() < sizeof(T)) return false;
    std::memcpy(value, rest_.data(), sizeof(T));
    rest_.remove_prefix(sizeof(T));
    return true;
  }
  absl::string_view rest() const { return rest_; }

 private:
  absl::string_view rest_;
};

absl::Status Malformed(absl::string_view what) {
  return absl::InvalidArgumentError(
      absl::StrCat("malformed decoder reply: ", what));
}

absl::StatusOr<MeshArrays> ParseMesh(ReplyReader reader, int64_t max_vertices,
                                     int64_t max_faces) {
  uint64_t vertices = 0, faces = 0;
  if (!reader.Read(&vertices) || !reader.Read(&faces)) {
    return Malformed("truncated mesh counts");
  }
  if (vertices > static_cast<uint64_t>(max_vertices) ||
      faces > static_cast<uint64_t>(max_faces)) {
    return Malformed(absl::StrCat(vertices, " vertices and ", faces,
                                  " faces exceed the caps"));
  }
  const uint64_t body = vertices * kVertexBytes + faces * kFaceBytes;
  if (reader.rest().size() != body) {
    return Malformed(absl::StrCat(reader.rest().size(), " bytes of mesh data ",
                                  "where the counts need ", body));
  }
  MeshArrays mesh;
  mesh.positions.resize(vertices);
  mesh.triangles.resize(faces);
  const char* data = reader.rest().data();
  if (vertices > 0)
    std::memcpy(mesh.positions.data(), data, vertices * kVertexBytes);
  if (faces > 0) {
    std::memcpy(mesh.triangles.data(), data + vertices * kVertexBytes,
                faces * kFaceBytes);
  }
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    for (const uint32_t v : mesh.triangles[f]) {
      if (v >= vertices) {
        return Malformed(
            absl::StrCat("face ", f, " uses vertex ", v, " of ", vertices));
      }
    }
  }
  return mesh;
}

absl::Status ParseError(ReplyReader reader) {
  uint32_t code = 0, length = 0;
  if (!reader.Read(&code) || !reader.Read(&length)) {
    return Malformed("truncated error");
  }
  const auto status_code = static_cast<absl::StatusCode>(code);
  if (status_code != absl::StatusCode::kInvalidArgument &&
      status_code != absl::StatusCode::kResourceExhausted) {
    return Malformed(absl::StrCat("error code ", code));
  }
  if (length > kMaxMessageBytes || reader.rest().size() != length) {
    return Malformed(absl::StrCat("an error message of ", length, " bytes in ",
                                  reader.rest().size()));
  }
  return absl::Status(status_code, reader.rest());
}

}  // namespace

std::string EncodeDracoReply(const absl::StatusOr<MeshArrays>& decoded) {
  std::string out(kMagic, sizeof(kMagic));
  if (!decoded.ok()) {
    Append(kErrorReply, &out);
    Append(static_cast<uint32_t>(decoded.status().code()), &out);
    const absl::string_view message =
        decoded.status().message().substr(0, kMaxMessageBytes);
    Append(static_cast<uint32_t>(message.size()), &out);
    out.append(message.data(), message.size());
    return out;
  }
  const MeshArrays& mesh = *decoded;
  out = DracoMeshReplyHeader(mesh);
  out.reserve(out.size() + mesh.positions.size() * kVertexBytes +
              mesh.triangles.size() * kFaceBytes);
  out.append(reinterpret_cast<const char*>(mesh.positions.data()),
             mesh.positions.size() * kVertexBytes);
  out.append(reinterpret_cast<const char*>(mesh.triangles.data()),
             mesh.triangles.size() * kFaceBytes);
  return out;
}

std::string DracoMeshReplyHeader(const MeshArrays& mesh) {
  std::string out(kMagic, sizeof(kMagic));
  Append(kMeshReply, &out);
  Append(static_cast<uint64_t>(mesh.positions.size()), &out);
  Append(static_cast<uint64_t>(mesh.triangles.size()), &out);
  return out;
}

std::string DecodeToDracoReply(absl::string_view buffer) {
  return EncodeDracoReply(DecodeDracoMesh(buffer));
}

absl::StatusOr<MeshArrays> ParseDracoReply(absl::string_view reply,
                                           int64_t max_vertices,
                                           int64_t max_faces) {
  ReplyReader reader(reply);
  char magic[sizeof(kMagic)];
  uint32_t kind = 0;
  if (!reader.Read(&magic) || std::memcmp(magic, kMagic, sizeof(kMagic)) != 0) {
    return Malformed(absl::StrCat("no header in ", reply.size(), " bytes"));
  }
  if (!reader.Read(&kind)) return Malformed("no reply kind");
  if (kind == kMeshReply) return ParseMesh(reader, max_vertices, max_faces);
  if (kind == kErrorReply) return ParseError(reader);
  return Malformed(absl::StrCat("reply kind ", kind));
}

std::optional<DracoReplyCounts> PeekDracoReplyCounts(absl::string_view prefix) {
  ReplyReader reader(prefix);
  char magic[sizeof(kMagic)];
  uint32_t kind = 0;
  DracoReplyCounts counts;
  if (!reader.Read(&magic) || std::memcmp(magic, kMagic, sizeof(kMagic)) != 0 ||
      !reader.Read(&kind) || kind != kMeshReply ||
      !reader.Read(&counts.vertices) || !reader.Read(&counts.faces)) {
    return std::nullopt;
  }
  return counts;
}

int64_t MaxDracoReplyBytes(int64_t max_vertices, int64_t max_faces) {
  const int64_t error = 2 * sizeof(uint32_t) + kMaxMessageBytes;
  const int64_t mesh = 2 * sizeof(uint64_t) + max_vertices * kVertexBytes +
                       max_faces * kFaceBytes;
  return kHeaderBytes + std::max(error, mesh);
}

}  // namespace ridgeline

#include <algorithm>
#include <string>

#include "server/detect_upload.h"
#include "tests/fuzz/fuzz_targets.h"

namespace ridgeline {
namespace {

// The next message of the stream at `*at`, or false at the end.
bool NextMessage(const uint8_t* data, size_t size, size_t* at,
                 v1::DetectRequest* message) {
  if (*at + 2 > size) return false;
  const uint8_t tag = data[(*at)++];
  const size_t length = data[(*at)++];
  message->Clear();
  if (tag == 0) {
    const size_t total = length | (*at < size ? data[(*at)++] << 8 : 0);
    message->mutable_header()->set_encoding(v1::MESH_ENCODING_DRACO);
    message->mutable_header()->set_total_bytes(total);
    return true;
  }
  const size_t take = std::min(length, size - *at);
  const char* bytes = reinterpret_cast<const char*>(data + *at);
  *at += take;
  if (tag == 1) {
    message->set_chunk(std::string(bytes, take));
  } else {
    message->ParseFromArray(bytes, static_cast<int>(take));
  }
  return true;
}

}  // namespace

int FuzzDetectUpload(const uint8_t* data, size_t size) {
  DetectUpload upload(/*max_upload_bytes=*/1 << 16);
  size_t at = 0;
  v1::DetectRequest message;
  while (NextMessage(data, size, &at, &message)) {
    if (!upload.Accept(message).ok()) return 0;
    // The invariant the server's memory bound rests on.
    if (upload.have_header() &&
        upload.mesh().buffer().size() > upload.mesh().total_bytes()) {
      __builtin_trap();
    }
  }
  upload.Complete().IgnoreError();
  return 0;
}

}  // namespace ridgeline

#include "tests/server/raw_detect.h"

#include "absl/time/clock.h"
#include "grpcpp/client_context.h"
#include "grpcpp/create_channel.h"
#include "grpcpp/security/credentials.h"
#include "proto/sha256.h"
#include "ridgeline/v1/feature_service.grpc.pb.h"

namespace ridgeline {

RawOutcome RawDetect(const std::shared_ptr<grpc::Channel>& channel,
                     const std::vector<v1::DetectRequest>& requests,
                     const RawOptions& options) {
  auto stub = v1::FeatureService::NewStub(channel);
  grpc::ClientContext context;
  if (!options.token.empty()) {
    context.AddMetadata("authorization", "Bearer " + options.token);
  }
  if (options.deadline.has_value()) {
    context.set_deadline(absl::ToChronoTime(absl::Now() + *options.deadline));
  }
  auto stream = stub->Detect(&context);
  bool open = true;
  for (const v1::DetectRequest& r : requests) {
    if (!(open = stream->Write(r))) break;
  }
  if (open && options.close_writes) stream->WritesDone();
  RawOutcome out;
  v1::DetectResponse response;
  while (stream->Read(&response)) out.responses.push_back(response);
  out.status = stream->Finish();
  for (const auto& [key, value] : context.GetServerTrailingMetadata()) {
    out.trailers.emplace(std::string(key.data(), key.size()),
                         std::string(value.data(), value.size()));
  }
  return out;
}

std::shared_ptr<grpc::Channel> PlainChannel(const std::string& target) {
  return grpc::CreateChannel(target, grpc::InsecureChannelCredentials());
}

v1::DetectRequest Header(const std::string& encoded) {
  v1::DetectRequest r;
  r.mutable_header()->set_encoding(v1::MESH_ENCODING_DRACO);
  r.mutable_header()->set_total_bytes(encoded.size());
  r.mutable_header()->set_sha256(Sha256Digest(encoded));
  return r;
}

std::vector<v1::DetectRequest> Requests(const std::string& encoded,
                                        size_t chunk_bytes) {
  std::vector<v1::DetectRequest> out = {Header(encoded)};
  for (size_t at = 0; at < encoded.size(); at += chunk_bytes) {
    out.emplace_back().set_chunk(encoded.substr(at, chunk_bytes));
  }
  return out;
}

}  // namespace ridgeline

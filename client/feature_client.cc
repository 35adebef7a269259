#include "client/feature_client.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <random>
#include <thread>
#include <tuple>
#include <utility>

#include "absl/strings/cord.h"
#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "absl/time/clock.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include "grpcpp/create_channel.h"
#include "grpcpp/security/credentials.h"
#include "grpcpp/support/channel_arguments.h"
#include "proto/grpc_status.h"
#include "proto/match_conversion.h"
#include "proto/sha256.h"
#include "proto/wire_conversion.h"
#include "ridgeline/v1/feature_service.grpc.pb.h"

namespace ridgeline {
namespace {

constexpr char kRetryAfterPayload[] = "type.ridgeline.dev/retry-after-ms";

bool IsIpv4HostPort(absl::string_view s) {
  const size_t colon = s.rfind(':');
  if (colon == absl::string_view::npos) return false;
  const std::vector<absl::string_view> octets =
      absl::StrSplit(s.substr(0, colon), '.');
  if (octets.size() != 4) return false;
  for (absl::string_view o : octets) {
    int value;
    if (!absl::SimpleAtoi(o, &value) || value < 0 || value > 255) return false;
  }
  int port;
  return absl::SimpleAtoi(s.substr(colon + 1), &port);
}

bool IsIpv6HostPort(absl::string_view s) {
  return absl::StartsWith(s, "[") && absl::StrContains(s, "]:");
}

// The gRPC targets to open channels to: one when gRPC can resolve the whole
// list itself (a scheme, or IP literals), else one per entry.
std::vector<std::string> ChannelTargets(absl::string_view target) {
  std::vector<std::string> entries =
      absl::StrSplit(target, ',', absl::SkipWhitespace());
  for (std::string& e : entries) e = std::string(absl::StripAsciiWhitespace(e));
  if (entries.size() <= 1 || absl::StrContains(target, ":///")) {
    return {std::string(target)};
  }
  if (std::all_of(entries.begin(), entries.end(),
                  [](const std::string& e) { return IsIpv4HostPort(e); })) {
    return {absl::StrCat("ipv4:", absl::StrJoin(entries, ","))};
  }
  if (std::all_of(entries.begin(), entries.end(),
                  [](const std::string& e) { return IsIpv6HostPort(e); })) {
    return {absl::StrCat("ipv6:", absl::StrJoin(entries, ","))};
  }
  return entries;
}

std::shared_ptr<grpc::ChannelCredentials> Credentials(
    const ConnectionOptions& options) {
  if (!options.tls) return grpc::InsecureChannelCredentials();
  grpc::SslCredentialsOptions ssl;
  ssl.pem_root_certs = options.ca_pem;
  ssl.pem_private_key = options.key_pem;
  ssl.pem_cert_chain = options.cert_pem;
  return grpc::SslCredentials(ssl);
}

void SetDeadline(grpc::ClientContext* context,
                 const std::optional<absl::Duration>& deadline) {
  if (deadline.has_value()) {
    context->set_deadline(absl::ToChronoTime(absl::Now() + *deadline));
  }
}

// Writes `encoded` as chunk messages of at most `chunk` bytes, `set(request,
// bytes)` putting each into its field; stops at the first failed write (the
// server ended the call; Finish() tells why). Returns whether the stream is
// still open.
template <typename Request, typename Stream, typename SetChunk>
bool WriteChunks(Stream& stream, absl::string_view encoded, size_t chunk,
                 const SetChunk& set) {
  for (size_t at = 0; at < encoded.size(); at += chunk) {
    Request request;
    set(request, std::string(encoded.substr(at, chunk)));
    if (!stream.Write(request)) return false;
  }
  return true;
}

// Reads a whole response stream (Detect's or Match's) into `assembler`,
// reporting progress, then ends the call. The server's status wins over a
// protocol error, and a busy server's retry hint travels on as a payload.
template <typename Response, typename Stream, typename Assembler,
          typename Progress>
auto ReadResponses(Stream& stream, grpc::ClientContext& context,
                   const Progress& progress, Assembler assembler)
    -> decltype(std::move(assembler).Finish()) {
  absl::Status protocol = absl::OkStatus();
  Response response;
  while (stream.Read(&response)) {
    if (response.has_progress() && progress) {
      progress(response.progress().stage(), response.progress().fraction());
    }
    if (protocol.ok()) protocol = assembler.Add(response);
  }
  absl::Status status = FromGrpcStatus(stream.Finish());
  if (!status.ok()) {
    const auto& trailers = context.GetServerTrailingMetadata();
    auto it = trailers.find("retry-after-ms");
    if (it != trailers.end()) {
      status.SetPayload(
          kRetryAfterPayload,
          absl::Cord(std::string(it->second.data(), it->second.size())));
    }
    return status;
  }
  if (!protocol.ok()) {
    return absl::InternalError(
        absl::StrCat("the server broke the protocol: ", protocol.message()));
  }
  return std::move(assembler).Finish();
}

}  // namespace

std::optional<absl::Duration> RetryAfter(const absl::Status& status) {
  const auto payload = status.GetPayload(kRetryAfterPayload);
  int64_t ms;
  if (!payload.has_value() || !absl::SimpleAtoi(std::string(*payload), &ms)) {
    return std::nullopt;
  }
  return absl::Milliseconds(ms);
}

absl::StatusOr<std::unique_ptr<FeatureClient>> FeatureClient::Connect(
    const ConnectionOptions& options) {
  if (absl::StripAsciiWhitespace(options.target).empty()) {
    return absl::InvalidArgumentError("no server target given");
  }
  grpc::ChannelArguments args;
  args.SetLoadBalancingPolicyName("round_robin");
  args.SetMaxReceiveMessageSize(16 << 20);
  const std::shared_ptr<grpc::ChannelCredentials> credentials =
      Credentials(options);
  std::vector<std::shared_ptr<grpc::Channel>> channels;
  for (const std::string& target : ChannelTargets(options.target)) {
    channels.push_back(grpc::CreateCustomChannel(target, credentials, args));
  }
  return std::unique_ptr<FeatureClient>(
      new FeatureClient(std::move(channels), options.token));
}

std::shared_ptr<grpc::Channel> FeatureClient::NextChannel() {
  return channels_[next_.fetch_add(1) % channels_.size()];
}

void FeatureClient::PrepareContext(
    grpc::ClientContext* context,
    const std::optional<absl::Duration>& deadline) const {
  SetDeadline(context, deadline);
  if (!token_.empty())
    context->AddMetadata("authorization", "Bearer " + token_);
}

absl::StatusOr<DetectionResult> FeatureClient::Detect(absl::string_view encoded,
                                                      const DetectCall& call) {
  auto stub = v1::FeatureService::NewStub(NextChannel());
  grpc::ClientContext context;
  PrepareContext(&context, call.deadline);
  auto stream = stub->Detect(&context);

  v1::DetectRequest header;
  v1::DetectHeader* h = header.mutable_header();
  h->set_request_id(call.request_id);
  *h->mutable_parameters() = call.parameters;
  h->set_encoding(v1::MESH_ENCODING_DRACO);
  h->set_total_bytes(encoded.size());
  if (call.send_sha256) h->set_sha256(Sha256Digest(encoded));
  // A failed write means the server already ended the call; its status
  // comes from Finish() below.
  const size_t chunk = std::max<size_t>(call.chunk_bytes, 1);
  const bool open =
      stream->Write(header) &&
      WriteChunks<v1::DetectRequest>(
          *stream, encoded, chunk, [](v1::DetectRequest& r, std::string bytes) {
            r.set_chunk(std::move(bytes));
          });
  if (open) stream->WritesDone();

  return ReadResponses<v1::DetectResponse>(*stream, context, call.progress,
                                           ResultAssembler());
}

absl::StatusOr<DetectionResult> FeatureClient::DetectWithRetry(
    absl::string_view encoded, const DetectCall& call,
    const RetryPolicy& policy, int* attempts) {
  thread_local std::mt19937 rng(std::random_device{}());
  absl::Duration backoff = policy.initial_backoff;
  for (int attempt = 1;; ++attempt) {
    if (attempts != nullptr) *attempts = attempt;
    absl::StatusOr<DetectionResult> result = Detect(encoded, call);
    if (result.ok()) return result;
    const absl::Status& s = result.status();
    const std::optional<absl::Duration> hint = RetryAfter(s);
    const bool retryable =
        s.code() == absl::StatusCode::kUnavailable ||
        (s.code() == absl::StatusCode::kResourceExhausted && hint.has_value());
    if (!retryable || attempt >= policy.max_attempts) return result;
    // Full jitter keeps a batch of refused clients from returning together.
    std::uniform_real_distribution<double> jitter(0.5, 1.5);
    absl::Duration wait =
        std::max(backoff, hint.value_or(absl::ZeroDuration()));
    wait = wait * jitter(rng);
    if (policy.on_retry) policy.on_retry(attempt, s, wait);
    std::this_thread::sleep_for(absl::ToChronoMilliseconds(wait));
    backoff = std::min(backoff * 2, policy.max_backoff);
  }
}

absl::StatusOr<MatchReport> FeatureClient::Match(absl::string_view encoded_a,
                                                 absl::string_view encoded_b,
                                                 const MatchCall& call) {
  auto stub = v1::FeatureService::NewStub(NextChannel());
  grpc::ClientContext context;
  PrepareContext(&context, call.deadline);
  auto stream = stub->Match(&context);

  v1::MatchRequest header;
  v1::MatchHeader* h = header.mutable_header();
  h->set_request_id(call.request_id);
  h->set_encoding(v1::MESH_ENCODING_DRACO);
  *h->mutable_parameters() = call.match_parameters;
  for (const auto& [upload, encoded, parameters] :
       {std::tuple{h->mutable_mesh_a(), encoded_a, &call.parameters_a},
        std::tuple{h->mutable_mesh_b(), encoded_b, &call.parameters_b}}) {
    upload->set_total_bytes(encoded.size());
    if (call.send_sha256) upload->set_sha256(Sha256Digest(encoded));
    *upload->mutable_parameters() = *parameters;
  }
  const size_t chunk = std::max<size_t>(call.chunk_bytes, 1);
  const bool open =
      stream->Write(header) &&
      WriteChunks<v1::MatchRequest>(*stream, encoded_a, chunk,
                                    [](v1::MatchRequest& r, std::string bytes) {
                                      r.set_chunk_a(std::move(bytes));
                                    }) &&
      WriteChunks<v1::MatchRequest>(*stream, encoded_b, chunk,
                                    [](v1::MatchRequest& r, std::string bytes) {
                                      r.set_chunk_b(std::move(bytes));
                                    });
  if (open) stream->WritesDone();

  return ReadResponses<v1::MatchResponse>(*stream, context, call.progress,
                                          MatchAssembler());
}

absl::StatusOr<std::string> FeatureClient::Health(absl::string_view service,
                                                  absl::Duration deadline) {
  auto stub = grpc::health::v1::Health::NewStub(NextChannel());
  grpc::ClientContext context;
  SetDeadline(&context, deadline);
  grpc::health::v1::HealthCheckRequest request;
  request.set_service(std::string(service));
  grpc::health::v1::HealthCheckResponse response;
  const absl::Status status =
      FromGrpcStatus(stub->Check(&context, request, &response));
  if (!status.ok()) return status;
  return grpc::health::v1::HealthCheckResponse::ServingStatus_Name(
      response.status());
}

}  // namespace ridgeline

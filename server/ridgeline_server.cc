#include "server/ridgeline_server.h"

#include <chrono>
#include <string>
#include <thread>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/match.h"
#include "absl/time/clock.h"
#include "grpcpp/ext/proto_server_reflection_plugin.h"
#include "grpcpp/health_check_service_interface.h"
#include "grpcpp/security/server_credentials.h"
#include "grpcpp/server_builder.h"

namespace ridgeline {
namespace {

constexpr char kServiceName[] = "ridgeline.v1.FeatureService";
// 4 MiB of chunk plus room for the message's tag and length fields.
constexpr int kMaxRequestMessageBytes = (4 << 20) + 64;

std::shared_ptr<grpc::ServerCredentials> Credentials(
    const ServerOptions& options) {
  if (!options.tls.has_value()) return grpc::InsecureServerCredentials();
  const TlsConfig& tls = *options.tls;
  grpc::SslServerCredentialsOptions ssl(
      tls.client_ca_pem.has_value()
          ? GRPC_SSL_REQUEST_AND_REQUIRE_CLIENT_CERTIFICATE_AND_VERIFY
          : GRPC_SSL_DONT_REQUEST_CLIENT_CERTIFICATE);
  if (tls.client_ca_pem.has_value()) ssl.pem_root_certs = *tls.client_ca_pem;
  ssl.pem_key_cert_pairs.push_back({tls.private_key_pem, tls.cert_chain_pem});
  return grpc::SslServerCredentials(ssl);
}

}  // namespace

absl::StatusOr<std::unique_ptr<RidgelineServer>> RidgelineServer::Start(
    const ServerOptions& options) {
  std::unique_ptr<RidgelineServer> server(new RidgelineServer());
  server->options_ = options;
  server->service_ = std::make_unique<FeatureService>(options);

  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  const std::string host = absl::StrContains(options.address, ':') &&
                                   !absl::StartsWith(options.address, "[")
                               ? absl::StrCat("[", options.address, "]")
                               : options.address;
  const std::string address = absl::StrCat(host, ":", options.port);
  // gRPC sets SO_REUSEPORT by default: a second server on a used port
  // would start and silently share it.
  builder.AddChannelArgument(GRPC_ARG_ALLOW_REUSEPORT, 0);
  // A chunk of exactly kMaxChunkBytes (the proto's "at most 4 MiB") plus
  // its field framing must fit gRPC's message limit.
  builder.SetMaxReceiveMessageSize(kMaxRequestMessageBytes);
  builder.AddListeningPort(address, Credentials(options), &server->port_);
  builder.RegisterService(server->service_.get());
  server->server_ = builder.BuildAndStart();
  if (server->server_ == nullptr || server->port_ == 0) {
    return absl::UnavailableError(absl::StrCat("could not listen on ", address));
  }
  server->server_->GetHealthCheckService()->SetServingStatus(kServiceName,
                                                             true);
  return server;
}

RidgelineServer::~RidgelineServer() { Drain(); }

void RidgelineServer::Drain() {
  if (drained_) return;
  drained_ = true;
  server_->GetHealthCheckService()->SetServingStatus(false);
  service_->BeginDrain();
  const absl::Time give_up = absl::Now() + options_.drain_grace;
  while (service_->InFlight() > 0 && absl::Now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  service_->StopAll();
  // Stopped detections end within a stop-token check; give them a moment to
  // send their status, then cancel whatever is left (idle connections would
  // otherwise hold Shutdown until its deadline).
  const absl::Time stopped_by = absl::Now() + absl::Seconds(3);
  while (service_->InFlight() > 0 && absl::Now() < stopped_by) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  server_->Shutdown(std::chrono::system_clock::now());
  server_->Wait();
  service_.reset();  // Joins the workers.
}

}  // namespace ridgeline

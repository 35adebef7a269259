#include "server/ridgeline_server.h"

#include <chrono>
#include <exception>
#include <string>
#include <thread>
#include <utility>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "core/status_macros.h"
#include "grpcpp/ext/proto_server_reflection_plugin.h"
#include "grpcpp/health_check_service_interface.h"
#include "grpcpp/security/server_credentials.h"
#include "grpcpp/server_builder.h"
#include "server/isolated_decode.h"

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

std::string HostPort(const std::string& address, int port) {
  const std::string host =
      absl::StrContains(address, ':') && !absl::StartsWith(address, "[")
          ? absl::StrCat("[", address, "]")
          : address;
  return absl::StrCat(host, ":", port);
}

// A second gRPC server with only grpc.health.v1.Health (EnableDefault-
// HealthCheckService is on), always plaintext: Kubernetes' gRPC probes and
// the image's HEALTHCHECK cannot speak TLS.
std::unique_ptr<grpc::Server> StartHealthServer(const std::string& address,
                                                int* port) {
  grpc::ServerBuilder builder;
  builder.AddChannelArgument(GRPC_ARG_ALLOW_REUSEPORT, 0);
  builder.AddListeningPort(address, grpc::InsecureServerCredentials(), port);
  std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  if (server == nullptr || *port == 0) return nullptr;
  server->GetHealthCheckService()->SetServingStatus(kServiceName, true);
  return server;
}

// Serves /metrics over HTTP with civetweb (prometheus-cpp's exposer).
absl::StatusOr<std::unique_ptr<prometheus::Exposer>> StartExposer(
    const std::string& address, FeatureService& service) {
  std::unique_ptr<prometheus::Exposer> exposer;
  try {
    exposer = std::make_unique<prometheus::Exposer>(address, 1);
  } catch (const std::exception& e) {
    return absl::UnavailableError(
        absl::StrCat("could not serve metrics on ", address, ": ", e.what()));
  }
  exposer->RegisterCollectable(service.metrics().registry());
  exposer->RegisterCollectable(service.metrics().gauges());
  return exposer;
}

}  // namespace

absl::StatusOr<std::unique_ptr<RidgelineServer>> RidgelineServer::Start(
    const ServerOptions& options) {
  std::unique_ptr<RidgelineServer> server(new RidgelineServer());
  server->options_ = options;
  std::string& decoder = server->options_.draco_decoder;
  if (decoder.empty()) decoder = DefaultDracoDecoderPath();
  RIDGELINE_RETURN_IF_ERROR(CheckDracoDecoder(decoder));
  server->service_ = std::make_unique<FeatureService>(server->options_);

  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  const std::string address = HostPort(options.address, options.port);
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
    return absl::UnavailableError(
        absl::StrCat("could not listen on ", address));
  }
  server->server_->GetHealthCheckService()->SetServingStatus(kServiceName,
                                                             true);
  if (options.health_port >= 0) {
    const std::string health = HostPort(options.address, options.health_port);
    server->health_server_ = StartHealthServer(health, &server->health_port_);
    if (server->health_server_ == nullptr) {
      return absl::UnavailableError(
          absl::StrCat("could not listen on ", health));
    }
  }
  if (options.metrics_port >= 0) {
    absl::StatusOr<std::unique_ptr<prometheus::Exposer>> exposer = StartExposer(
        HostPort(options.address, options.metrics_port), *server->service_);
    if (!exposer.ok()) return exposer.status();
    server->exposer_ = *std::move(exposer);
    server->metrics_port_ = server->exposer_->GetListeningPorts().at(0);
  }
  return server;
}

RidgelineServer::~RidgelineServer() { Drain(); }

void RidgelineServer::Drain() {
  if (drained_) return;
  drained_ = true;
  // A Start that failed before gRPC listened has nothing to drain; its
  // workers are joined when service_ goes.
  if (server_ == nullptr) return;
  server_->GetHealthCheckService()->SetServingStatus(false);
  if (health_server_ != nullptr) {
    health_server_->GetHealthCheckService()->SetServingStatus(false);
  }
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
  if (health_server_ != nullptr) {
    health_server_->Shutdown(std::chrono::system_clock::now());
    health_server_->Wait();
  }
  exposer_.reset();  // Before the metrics it serves.
  service_.reset();  // Joins the workers.
}

}  // namespace ridgeline

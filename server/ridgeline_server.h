#ifndef RIDGELINE_SERVER_RIDGELINE_SERVER_H_
#define RIDGELINE_SERVER_RIDGELINE_SERVER_H_

#include <memory>

#include "absl/status/statusor.h"
#include "grpcpp/server.h"
#include "prometheus/exposer.h"
#include "server/feature_service.h"
#include "server/server_options.h"

namespace ridgeline {

// A running Ridgeline server: FeatureService, grpc.health.v1.Health and
// server reflection (v1alpha) on one port, plain or TLS (mTLS when a client
// CA is given); optionally a plaintext health-only port and a Prometheus
// /metrics port.
class RidgelineServer {
 public:
  // Binds and starts serving. Unavailable if the address cannot be bound.
  static absl::StatusOr<std::unique_ptr<RidgelineServer>> Start(
      const ServerOptions& options);

  // Drains, if Drain() was not called.
  ~RidgelineServer();

  // The bound port (the OS's choice when options.port was 0).
  int port() const { return port_; }
  // The bound health-only and metrics ports; -1 when not served.
  int health_port() const { return health_port_; }
  int metrics_port() const { return metrics_port_; }
  // Effective sizes, defaults resolved.
  int workers() const { return service_->workers(); }
  int64_t memory_budget_bytes() const {
    return service_->memory_budget_bytes();
  }

  // Graceful stop: health (both ports) turns NOT_SERVING, the
  // ridgeline_draining gauge 1, new Detect calls get
  // UNAVAILABLE, running ones get options.drain_grace to finish; the rest
  // are stopped (UNAVAILABLE); then the server shuts down. Blocks until
  // done. Idempotent.
  void Drain();

 private:
  RidgelineServer() = default;

  ServerOptions options_;
  std::unique_ptr<FeatureService> service_;
  std::unique_ptr<grpc::Server> server_;
  std::unique_ptr<grpc::Server> health_server_;
  std::unique_ptr<prometheus::Exposer> exposer_;
  int port_ = 0;
  int health_port_ = -1;
  int metrics_port_ = -1;
  bool drained_ = false;
};

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_RIDGELINE_SERVER_H_

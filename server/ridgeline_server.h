#ifndef RIDGELINE_SERVER_RIDGELINE_SERVER_H_
#define RIDGELINE_SERVER_RIDGELINE_SERVER_H_

#include <memory>

#include "absl/status/statusor.h"
#include "grpcpp/server.h"
#include "server/feature_service.h"
#include "server/server_options.h"

namespace ridgeline {

// A running Ridgeline server: FeatureService, grpc.health.v1.Health and
// server reflection (v1alpha) on one port, plain or TLS (mTLS when a client
// CA is given).
class RidgelineServer {
 public:
  // Binds and starts serving. Unavailable if the address cannot be bound.
  static absl::StatusOr<std::unique_ptr<RidgelineServer>> Start(
      const ServerOptions& options);

  // Drains, if Drain() was not called.
  ~RidgelineServer();

  // The bound port (the OS's choice when options.port was 0).
  int port() const { return port_; }

  // Graceful stop: health turns NOT_SERVING, new Detect calls get
  // UNAVAILABLE, running ones get options.drain_grace to finish; the rest
  // are stopped (UNAVAILABLE); then the server shuts down. Blocks until
  // done. Idempotent.
  void Drain();

 private:
  RidgelineServer() = default;

  ServerOptions options_;
  std::unique_ptr<FeatureService> service_;
  std::unique_ptr<grpc::Server> server_;
  int port_ = 0;
  bool drained_ = false;
};

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_RIDGELINE_SERVER_H_

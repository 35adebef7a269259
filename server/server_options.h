#ifndef RIDGELINE_SERVER_SERVER_OPTIONS_H_
#define RIDGELINE_SERVER_SERVER_OPTIONS_H_

#include <cstdint>
#include <optional>
#include <string>

#include "absl/time/time.h"

namespace ridgeline {

// PEM texts (not paths) for TLS; main.cc reads the files.
struct TlsConfig {
  std::string cert_chain_pem;
  std::string private_key_pem;
  // Set: clients must present a certificate signed by this CA (mTLS).
  std::optional<std::string> client_ca_pem;
};

// Everything the server can be told. main.cc fills it from flags; the
// defaults here are the documented ones (README, --help).
struct ServerOptions {
  std::string address = "127.0.0.1";
  int port = 50051;  // 0: the OS picks a free port (see bound_port()).

  // Detection threads; 0: the cgroup CPU quota, else one per usable core
  // (server/resources.h).
  int workers = 0;
  int queue_length = 4;  // Admitted requests beyond `workers` that may wait.

  int64_t max_upload_bytes = int64_t{256} << 20;  // Encoded mesh, bytes.
  int64_t max_vertices = 20'000'000;
  int64_t max_faces = 40'000'000;
  // A request's upload plus detection may take at most this long, whatever
  // deadline the client set (or none).
  absl::Duration max_request_duration = absl::Minutes(10);
  // On SIGTERM: running requests get this long before they are cancelled.
  absl::Duration drain_grace = absl::Seconds(20);

  // Memory admitted requests may hold at once (uploads plus the detection
  // estimate, server/memory_budget.h), bytes; 0: 3/4 of the cgroup memory
  // limit, else of physical memory.
  int64_t memory_budget_bytes = 0;

  // Prometheus text exposition at http://address:metrics_port/metrics;
  // -1: none, 0: the OS picks a port.
  int metrics_port = -1;
  // A plaintext port serving only grpc.health.v1.Health (probes and the
  // image's HEALTHCHECK when the main port is TLS); -1: none, 0: the OS
  // picks.
  int health_port = -1;
  // Bounds on a call's phases (server/call_time_bounds.h): an upload
  // silent this long ends; past that, it must average this rate; a
  // response write the client does not take within `write_timeout` cancels
  // the call.
  absl::Duration upload_idle_timeout = absl::Seconds(30);
  int64_t min_upload_bytes_per_second = 16 << 10;
  absl::Duration write_timeout = absl::Seconds(30);

  // The ridgeline-draco-decoder executable every upload is decoded in
  // (server/isolated_decode.h); empty: the one next to this process's
  // executable. The server refuses to start without it.
  std::string draco_decoder;

  std::optional<TlsConfig> tls;
  // Set: every Detect and Match needs `authorization: Bearer <token>` with
  // this token.
  std::optional<std::string> bearer_token;
};

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_SERVER_OPTIONS_H_

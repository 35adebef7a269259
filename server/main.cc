// ridgeline-server: serves ridgeline.v1.FeatureService, grpc.health.v1.Health
// and reflection. Flags live here and only here. SIGTERM or SIGINT drains
// (see RidgelineServer::Drain) and exits 0.
#include <signal.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/status/statusor.h"
#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/time/time.h"
#include "server/ridgeline_server.h"
#include "server/server_options.h"
#include "server/malloc_policy.h"

ABSL_FLAG(std::string, address, "127.0.0.1",
          "Address to listen on (\"0.0.0.0\" or \"::\" for every interface).");
ABSL_FLAG(int, port, 50051, "TCP port; 0 lets the OS choose a free one.");
ABSL_FLAG(std::string, port_file, "",
          "If set, the bound port is written to this file (atomically) once "
          "the server is listening.");
ABSL_FLAG(int, workers, 0,
          "Detection worker threads; 0 means one per CPU core.");
ABSL_FLAG(int, queue_length, 4,
          "Requests that may wait for a worker; beyond workers + "
          "queue_length in flight, requests get RESOURCE_EXHAUSTED at once.");
ABSL_FLAG(int64_t, max_upload_bytes, int64_t{256} << 20,
          "Largest encoded mesh accepted, in bytes (default 256 MiB).");
ABSL_FLAG(int64_t, max_vertices, 20'000'000, "Largest mesh accepted, vertices.");
ABSL_FLAG(int64_t, max_faces, 40'000'000, "Largest mesh accepted, faces.");
ABSL_FLAG(absl::Duration, max_request_duration, absl::Minutes(10),
          "Longest a request (upload + detection) may take, whatever the "
          "client's deadline; then DEADLINE_EXCEEDED.");
ABSL_FLAG(absl::Duration, drain_grace, absl::Seconds(20),
          "On SIGTERM, how long running requests may go on before they are "
          "cancelled.");
ABSL_FLAG(absl::Duration, upload_idle_timeout, absl::Seconds(30),
          "An upload that sends nothing for this long ends "
          "(DEADLINE_EXCEEDED).");
ABSL_FLAG(int64_t, min_upload_rate, 16 << 10,
          "Past the first --upload_idle_timeout, an upload must average at "
          "least this many bytes per second (DEADLINE_EXCEEDED otherwise).");
ABSL_FLAG(absl::Duration, write_timeout, absl::Seconds(30),
          "A client that takes no response for this long is cancelled.");
ABSL_FLAG(std::string, tls_cert, "",
          "PEM certificate chain; with --tls_key, serve TLS only.");
ABSL_FLAG(std::string, tls_key, "", "PEM private key for --tls_cert.");
ABSL_FLAG(std::string, client_ca, "",
          "PEM CA bundle; if set (needs TLS), clients must present a "
          "certificate it signed (mTLS).");
ABSL_FLAG(std::string, token_file, "",
          "File holding the bearer token; if set, every Detect needs "
          "`authorization: Bearer <token>`.");

namespace {

absl::StatusOr<std::string> ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot read ", path));
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

absl::StatusOr<ridgeline::ServerOptions> OptionsFromFlags() {
  ridgeline::ServerOptions o;
  o.address = absl::GetFlag(FLAGS_address);
  o.port = absl::GetFlag(FLAGS_port);
  o.workers = absl::GetFlag(FLAGS_workers);
  o.queue_length = absl::GetFlag(FLAGS_queue_length);
  o.max_upload_bytes = absl::GetFlag(FLAGS_max_upload_bytes);
  o.max_vertices = absl::GetFlag(FLAGS_max_vertices);
  o.max_faces = absl::GetFlag(FLAGS_max_faces);
  o.max_request_duration = absl::GetFlag(FLAGS_max_request_duration);
  o.drain_grace = absl::GetFlag(FLAGS_drain_grace);
  o.upload_idle_timeout = absl::GetFlag(FLAGS_upload_idle_timeout);
  o.min_upload_bytes_per_second = absl::GetFlag(FLAGS_min_upload_rate);
  o.write_timeout = absl::GetFlag(FLAGS_write_timeout);
  if (o.upload_idle_timeout <= absl::ZeroDuration() ||
      o.min_upload_bytes_per_second < 0 ||
      o.write_timeout <= absl::ZeroDuration()) {
    return absl::InvalidArgumentError(
        "--upload_idle_timeout and --write_timeout must be positive, "
        "--min_upload_rate at least 0");
  }
  if (o.port < 0 || o.port > 65535 || o.workers < 0 || o.queue_length < 0 ||
      o.max_upload_bytes <= 0 || o.max_vertices <= 0 || o.max_faces <= 0 ||
      o.max_request_duration <= absl::ZeroDuration() ||
      o.drain_grace < absl::ZeroDuration()) {
    return absl::InvalidArgumentError(
        "--port must be in [0, 65535], counts and limits positive, "
        "durations positive");
  }
  const std::string cert = absl::GetFlag(FLAGS_tls_cert);
  const std::string key = absl::GetFlag(FLAGS_tls_key);
  const std::string ca = absl::GetFlag(FLAGS_client_ca);
  if (cert.empty() != key.empty()) {
    return absl::InvalidArgumentError("--tls_cert and --tls_key go together");
  }
  if (!ca.empty() && cert.empty()) {
    return absl::InvalidArgumentError("--client_ca needs --tls_cert/--tls_key");
  }
  if (!cert.empty()) {
    ridgeline::TlsConfig tls;
    absl::StatusOr<std::string> c = ReadFile(cert);
    if (!c.ok()) return c.status();
    absl::StatusOr<std::string> k = ReadFile(key);
    if (!k.ok()) return k.status();
    tls.cert_chain_pem = *c;
    tls.private_key_pem = *k;
    if (!ca.empty()) {
      absl::StatusOr<std::string> a = ReadFile(ca);
      if (!a.ok()) return a.status();
      tls.client_ca_pem = *a;
    }
    o.tls = tls;
  }
  const std::string token_file = absl::GetFlag(FLAGS_token_file);
  if (!token_file.empty()) {
    absl::StatusOr<std::string> token = ReadFile(token_file);
    if (!token.ok()) return token.status();
    const std::string trimmed(absl::StripAsciiWhitespace(*token));
    if (trimmed.empty()) {
      return absl::InvalidArgumentError(
          absl::StrCat("the token file ", token_file, " is empty"));
    }
    o.bearer_token = trimmed;
  }
  return o;
}

bool WritePortFile(const std::string& path, int port) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << port << "\n";
    if (!out) return false;
  }
  return std::rename(tmp.c_str(), path.c_str()) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  ridgeline::TuneMallocForDetection();
  absl::SetProgramUsageMessage(
      "Ridgeline feature-detection gRPC server.\n"
      "  ridgeline-server --port=50051 [--workers=N] [--tls_cert=... "
      "--tls_key=...]");
  absl::ParseCommandLine(argc, argv);
  absl::StatusOr<ridgeline::ServerOptions> options = OptionsFromFlags();
  if (!options.ok()) {
    std::fprintf(stderr, "ridgeline-server: %s\n",
                 std::string(options.status().message()).c_str());
    return 2;
  }

  // Every thread started from here on inherits the blocked mask, so the
  // signals reach only the sigwait below.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  absl::StatusOr<std::unique_ptr<ridgeline::RidgelineServer>> server =
      ridgeline::RidgelineServer::Start(*options);
  if (!server.ok()) {
    std::fprintf(stderr, "ridgeline-server: %s\n",
                 std::string(server.status().message()).c_str());
    return 1;
  }
  std::fprintf(stderr,
               "ridgeline-server: listening on %s:%d (%s%s), pid %d\n",
               options->address.c_str(), (*server)->port(),
               options->tls.has_value() ? "TLS" : "plaintext",
               options->tls.has_value() && options->tls->client_ca_pem
                   ? ", client certificates required"
                   : "",
               static_cast<int>(getpid()));
  const std::string port_file = absl::GetFlag(FLAGS_port_file);
  if (!port_file.empty() && !WritePortFile(port_file, (*server)->port())) {
    std::fprintf(stderr, "ridgeline-server: cannot write %s\n",
                 port_file.c_str());
    return 1;
  }

  int signal_number = 0;
  sigwait(&signals, &signal_number);
  std::fprintf(stderr, "ridgeline-server: signal %d, draining\n",
               signal_number);
  (*server)->Drain();
  std::fprintf(stderr, "ridgeline-server: drained, exiting\n");
  return 0;
}

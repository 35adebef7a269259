// ridgeline-server: serves ridgeline.v1.FeatureService, grpc.health.v1.Health
// and reflection. Flags live here and only here; each can also be set from
// the environment as RIDGELINE_<FLAG NAME IN CAPITALS> (the command line
// wins). SIGTERM or SIGINT drains (see RidgelineServer::Drain) and exits 0.
// Everything it writes is one logfmt line per event (server/logging.h).
#include <signal.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "absl/flags/commandlineflag.h"
#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/reflection.h"
#include "absl/flags/usage.h"
#include "absl/status/statusor.h"
#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/time/time.h"
#include "server/logging.h"
#include "server/malloc_policy.h"
#include "server/resources.h"
#include "server/ridgeline_server.h"
#include "server/server_options.h"

ABSL_FLAG(std::string, address, "127.0.0.1",
          "Address to listen on (\"0.0.0.0\" or \"::\" for every interface).");
ABSL_FLAG(int, port, 50051, "TCP port; 0 lets the OS choose a free one.");
ABSL_FLAG(std::string, port_file, "",
          "If set, the bound port is written to this file (atomically) once "
          "the server is listening.");
ABSL_FLAG(int, workers, 0,
          "Detection worker threads; 0 means the cgroup CPU quota (rounded "
          "down), else one per usable CPU core.");
ABSL_FLAG(int, queue_length, 4,
          "Requests that may wait for a worker; beyond workers + "
          "queue_length in flight, requests get RESOURCE_EXHAUSTED at once.");
ABSL_FLAG(int64_t, max_upload_bytes, int64_t{256} << 20,
          "Largest encoded mesh accepted, in bytes (default 256 MiB).");
ABSL_FLAG(int64_t, max_vertices, 20'000'000,
          "Largest mesh accepted, vertices.");
ABSL_FLAG(int64_t, max_faces, 40'000'000, "Largest mesh accepted, faces.");
ABSL_FLAG(std::string, memory_budget, "",
          "Memory admitted requests may hold at once: uploads plus ~400 B "
          "per face detected; a request that cannot fit gets "
          "RESOURCE_EXHAUSTED. Bytes or a quantity (1536Mi, 2Gi); empty: "
          "3/4 of the cgroup memory limit, else of physical memory.");
ABSL_FLAG(int, metrics_port, -1,
          "Serve Prometheus metrics at http://<address>:<port>/metrics; -1: "
          "off, 0: the OS picks a port (logged at startup).");
ABSL_FLAG(int, health_port, -1,
          "Also serve grpc.health.v1.Health alone, plaintext, on this port "
          "(for probes when the main port is TLS); -1: off, 0: the OS picks.");
ABSL_FLAG(std::string, log_level, "info",
          "Lowest level logged: debug, info, warning or error (gRPC's own "
          "lines included).");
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
ABSL_FLAG(std::string, draco_decoder, "",
          "The ridgeline-draco-decoder executable each upload is decoded in "
          "(a Draco crash then fails one request, not the server); empty: "
          "the one next to this executable.");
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

// RIDGELINE_<NAME> for each flag defined in this file, applied before the
// command line is parsed so that the command line wins. A value the flag
// cannot parse is an error naming the variable.
absl::Status ApplyEnvironment() {
  for (const auto& [name, flag] : absl::GetAllFlags()) {
    if (!absl::EndsWith(flag->Filename(), "server/main.cc")) continue;
    const std::string variable =
        absl::StrCat("RIDGELINE_", absl::AsciiStrToUpper(name));
    const char* value = std::getenv(variable.c_str());
    if (value == nullptr) continue;
    std::string error;
    if (!flag->ParseFrom(value, &error)) {
      return absl::InvalidArgumentError(
          absl::StrCat(variable, "=\"", value, "\": ", error));
    }
  }
  return absl::OkStatus();
}

// TLS (--tls_cert, --tls_key, --client_ca) and the bearer token
// (--token_file), read from their files into `*o`.
absl::Status SecurityFromFlags(ridgeline::ServerOptions* o) {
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
    o->tls = tls;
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
    o->bearer_token = trimmed;
  }
  return absl::OkStatus();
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
  o.metrics_port = absl::GetFlag(FLAGS_metrics_port);
  o.health_port = absl::GetFlag(FLAGS_health_port);
  o.draco_decoder = absl::GetFlag(FLAGS_draco_decoder);
  if (const std::string budget = absl::GetFlag(FLAGS_memory_budget);
      !budget.empty()) {
    absl::StatusOr<int64_t> bytes = ridgeline::ParseByteSize(budget);
    if (!bytes.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat("--memory_budget: ", bytes.status().message()));
    }
    o.memory_budget_bytes = *bytes;
  }
  if (o.metrics_port < -1 || o.metrics_port > 65535 || o.health_port < -1 ||
      o.health_port > 65535) {
    return absl::InvalidArgumentError(
        "--metrics_port and --health_port must be -1 (off) or in [0, 65535]");
  }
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
  if (absl::Status s = SecurityFromFlags(&o); !s.ok()) return s;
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

// One startup line with everything an operator wants to check.
void LogListening(const ridgeline::ServerOptions& o,
                  const ridgeline::RidgelineServer& server) {
  const ridgeline::CgroupLimits cgroup = ridgeline::ReadOwnCgroupLimits();
  ridgeline::LogLine line(ridgeline::LogLevel::kInfo, "listening");
  line.Add("address", o.address)
      .Add("port", server.port())
      .AddWord("tls", !o.tls.has_value()                 ? "off"
                      : o.tls->client_ca_pem.has_value() ? "mtls"
                                                         : "on")
      .AddWord("token", o.bearer_token.has_value() ? "required" : "off")
      .Add("health_port", server.health_port())
      .Add("metrics_port", server.metrics_port())
      .Add("workers", server.workers())
      .Add("queue_length", o.queue_length)
      .Add("memory_budget_bytes", server.memory_budget_bytes())
      .AddWord("cgroup_cpus", cgroup.cpus ? absl::StrCat(*cgroup.cpus) : "none")
      .AddWord("cgroup_memory_bytes", cgroup.memory_bytes
                                          ? absl::StrCat(*cgroup.memory_bytes)
                                          : "none")
      .Add("pid", static_cast<int64_t>(getpid()))
      .Write();
}

int Fail(const char* event, absl::string_view message, int code) {
  ridgeline::LogLine(ridgeline::LogLevel::kError, event)
      .Add("message", message)
      .Write();
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  ridgeline::TuneMallocForDetection();
  ridgeline::RouteGrpcLogsToLogfmt();
  absl::SetProgramUsageMessage(
      "Ridgeline feature-detection gRPC server.\n"
      "  ridgeline-server --port=50051 [--workers=N] [--tls_cert=... "
      "--tls_key=...]\n"
      "Every flag can also be set as RIDGELINE_<FLAG>, e.g. "
      "RIDGELINE_METRICS_PORT=9090.");
  if (absl::Status env = ApplyEnvironment(); !env.ok()) {
    return Fail("bad_configuration", env.message(), 2);
  }
  absl::ParseCommandLine(argc, argv);
  absl::StatusOr<ridgeline::LogLevel> level =
      ridgeline::ParseLogLevel(absl::GetFlag(FLAGS_log_level));
  if (!level.ok())
    return Fail("bad_configuration", level.status().message(), 2);
  ridgeline::SetMinLogLevel(*level);
  absl::StatusOr<ridgeline::ServerOptions> options = OptionsFromFlags();
  if (!options.ok()) {
    return Fail("bad_configuration", options.status().message(), 2);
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
  if (!server.ok()) return Fail("start_failed", server.status().message(), 1);
  LogListening(*options, **server);
  const std::string port_file = absl::GetFlag(FLAGS_port_file);
  if (!port_file.empty() && !WritePortFile(port_file, (*server)->port())) {
    return Fail("start_failed", absl::StrCat("cannot write ", port_file), 1);
  }

  int signal_number = 0;
  sigwait(&signals, &signal_number);
  ridgeline::LogLine(ridgeline::LogLevel::kInfo, "draining")
      .AddWord("signal", signal_number == SIGTERM ? "SIGTERM" : "SIGINT")
      .Write();
  (*server)->Drain();
  ridgeline::LogLine(ridgeline::LogLevel::kInfo, "drained").Write();
  return 0;
}

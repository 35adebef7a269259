// ridgeline: the command-line client.
//   ridgeline detect --server HOST:PORT [options] FILES...
//   ridgeline detect --local MESH -o OUT.json
//   ridgeline health --server HOST:PORT
//   ridgeline match A B [--local | --server HOST:PORT] -o OUT.json
// Flags live here and only here. Flag names accept '-' for '_'
// (--out-dir == --out_dir).
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/status/statusor.h"
#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/time/time.h"
#include "client/batch_runner.h"
#include "client/feature_client.h"
#include "client/match_json.h"
#include "client/match_runner.h"
#include "client/progress_display.h"

ABSL_FLAG(std::string, server, "",
          "Server target: host:port, a comma-separated list of them, or "
          "dns:///name:port (spread with round_robin).");
ABSL_FLAG(std::string, local, "",
          "Run the detector in-process on this mesh instead of calling a "
          "server (same JSON as remote).");
ABSL_FLAG(std::string, o, "", "Output JSON file (one input only).");
ABSL_FLAG(std::string, out_dir, ".",
          "Directory for <stem>.json outputs when -o is not given.");
ABSL_FLAG(int, jobs, 1, "Files sent concurrently.");
ABSL_FLAG(absl::Duration, deadline, absl::Minutes(5),
          "Deadline of each attempt of each file.");
ABSL_FLAG(int, retries, 4,
          "Retries on UNAVAILABLE or a busy server (RESOURCE_EXHAUSTED with a "
          "retry hint), with exponential backoff.");
ABSL_FLAG(bool, tls, false, "Use TLS (implied by --ca, --cert).");
ABSL_FLAG(std::string, ca, "", "PEM CA bundle to verify the server with.");
ABSL_FLAG(std::string, cert, "", "PEM client certificate (mTLS).");
ABSL_FLAG(std::string, key, "", "PEM private key for --cert.");
ABSL_FLAG(std::string, token_file, "",
          "File with the bearer token to send as `authorization: Bearer`.");
ABSL_FLAG(std::optional<int>, quantization_bits, std::nullopt,
          "Quantize positions to this many bits (1-30) for a smaller upload; "
          "unset: lossless float64 positions.");
ABSL_FLAG(std::string, encoding, "sequential",
          "Draco connectivity coding: sequential (fast; the default, since "
          "lossless float64 positions dominate the size) or edgebreaker "
          "(smaller connectivity, several times slower to encode; best with "
          "--quantization_bits). Results are identical either way.");
ABSL_FLAG(int, chunk_kib, 256, "Upload chunk size, KiB (64-1024 is good).");
ABSL_FLAG(bool, timings, true,
          "Include per-stage timings in the JSON (they vary run to run).");
ABSL_FLAG(bool, progress, true,
          "Show progress on stderr (a bar on a terminal, lines otherwise).");
ABSL_FLAG(std::string, service, "",
          "health: the service to ask about (\"\" = the whole server).");
// The ten detection parameters; unset means the server's default
// (DetectOptions{} in core/detect_options.h).
ABSL_FLAG(std::optional<double>, face_angle_upper_deg, std::nullopt,
          "theta_u for face angles, degrees.");
ABSL_FLAG(std::optional<double>, face_angle_lower_deg, std::nullopt,
          "theta_l for face angles, degrees.");
ABSL_FLAG(std::optional<double>, face_angle_ratio, std::nullopt,
          "r for face angles.");
ABSL_FLAG(std::optional<double>, angle_defect_upper_deg, std::nullopt,
          "theta_u for angle defects, degrees.");
ABSL_FLAG(std::optional<double>, angle_defect_lower_deg, std::nullopt,
          "theta_l for angle defects, degrees.");
ABSL_FLAG(std::optional<double>, angle_defect_ratio, std::nullopt,
          "r for angle defects.");
ABSL_FLAG(std::optional<double>, edge_angle_upper_deg, std::nullopt,
          "theta_u for edge angles, degrees.");
ABSL_FLAG(std::optional<double>, edge_angle_lower_deg, std::nullopt,
          "theta_l for edge angles, degrees.");
ABSL_FLAG(std::optional<double>, edge_angle_ratio, std::nullopt,
          "r for edge angles.");
ABSL_FLAG(std::optional<int>, short_length_edges, std::nullopt,
          "l, the short-falseness length in edges.");
ABSL_FLAG(std::optional<bool>, adaptive_rules, std::nullopt,
          "Ridgeline's CAD-mesh departures from the paper; "
          "false runs the paper's algorithm exactly.");

// Matching (ridgeline match); the detection flags above apply to both meshes.
ABSL_FLAG(std::optional<double>, corner_tolerance_rel, std::nullopt,
          "match: 0-features match within this fraction of the smaller local "
          "edge length, infinity norm (default 0.5).");
ABSL_FLAG(std::optional<double>, curve_tolerance_rel, std::nullopt,
          "match: a curve's test point matches within this fraction of the "
          "longer edge involved, infinity norm (default 0.25).");
ABSL_FLAG(double, scale_b, 1.0,
          "match: multiply mesh B's coordinates by this first (1000 brings a "
          "metre export to millimetres).");

namespace {

constexpr char kUsage[] =
    "Ridgeline feature detection client.\n"
    "  ridgeline detect --server HOST:PORT [options] FILES...\n"
    "  ridgeline detect --local MESH -o OUT.json\n"
    "  ridgeline health --server HOST:PORT\n"
    "  ridgeline match A B [--local | --server HOST:PORT] -o OUT.json\n"
    "Inputs: .obj .off .ply .stl .drc";

absl::StatusOr<std::string> ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot read ", path));
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int Fail(const std::string& message) {
  std::fprintf(stderr, "ridgeline: %s\n", message.c_str());
  return 2;
}

ridgeline::v1::DetectParameters ParametersFromFlags() {
  ridgeline::v1::DetectParameters p;
  if (auto v = absl::GetFlag(FLAGS_face_angle_upper_deg)) p.set_face_angle_upper_deg(*v);
  if (auto v = absl::GetFlag(FLAGS_face_angle_lower_deg)) p.set_face_angle_lower_deg(*v);
  if (auto v = absl::GetFlag(FLAGS_face_angle_ratio)) p.set_face_angle_ratio(*v);
  if (auto v = absl::GetFlag(FLAGS_angle_defect_upper_deg)) p.set_angle_defect_upper_deg(*v);
  if (auto v = absl::GetFlag(FLAGS_angle_defect_lower_deg)) p.set_angle_defect_lower_deg(*v);
  if (auto v = absl::GetFlag(FLAGS_angle_defect_ratio)) p.set_angle_defect_ratio(*v);
  if (auto v = absl::GetFlag(FLAGS_edge_angle_upper_deg)) p.set_edge_angle_upper_deg(*v);
  if (auto v = absl::GetFlag(FLAGS_edge_angle_lower_deg)) p.set_edge_angle_lower_deg(*v);
  if (auto v = absl::GetFlag(FLAGS_edge_angle_ratio)) p.set_edge_angle_ratio(*v);
  if (auto v = absl::GetFlag(FLAGS_short_length_edges)) p.set_short_length_edges(*v);
  if (auto v = absl::GetFlag(FLAGS_adaptive_rules)) p.set_adaptive_rules(*v);
  return p;
}

absl::StatusOr<std::unique_ptr<ridgeline::FeatureClient>> ClientFromFlags() {
  ridgeline::ConnectionOptions c;
  c.target = absl::GetFlag(FLAGS_server);
  if (c.target.empty()) return absl::InvalidArgumentError("--server is required");
  const std::string ca = absl::GetFlag(FLAGS_ca);
  const std::string cert = absl::GetFlag(FLAGS_cert);
  const std::string key = absl::GetFlag(FLAGS_key);
  c.tls = absl::GetFlag(FLAGS_tls) || !ca.empty() || !cert.empty();
  if (cert.empty() != key.empty()) {
    return absl::InvalidArgumentError("--cert and --key go together");
  }
  for (const auto& [path, out] : {std::pair{ca, &c.ca_pem},
                                  std::pair{cert, &c.cert_pem},
                                  std::pair{key, &c.key_pem}}) {
    if (path.empty()) continue;
    absl::StatusOr<std::string> text = ReadText(path);
    if (!text.ok()) return text.status();
    *out = *text;
  }
  const std::string token_file = absl::GetFlag(FLAGS_token_file);
  if (!token_file.empty()) {
    absl::StatusOr<std::string> token = ReadText(token_file);
    if (!token.ok()) return token.status();
    c.token = std::string(absl::StripAsciiWhitespace(*token));
  }
  return ridgeline::FeatureClient::Connect(c);
}

int Health() {
  absl::StatusOr<std::unique_ptr<ridgeline::FeatureClient>> client =
      ClientFromFlags();
  if (!client.ok()) return Fail(client.status().ToString());
  absl::StatusOr<std::string> status = (*client)->Health(
      absl::GetFlag(FLAGS_service), absl::GetFlag(FLAGS_deadline));
  if (!status.ok()) {
    std::printf("%s: %s\n", absl::GetFlag(FLAGS_server).c_str(),
                status.status().ToString().c_str());
    return 1;
  }
  std::printf("%s: %s\n", absl::GetFlag(FLAGS_server).c_str(), status->c_str());
  return *status == "SERVING" ? 0 : 1;
}

int Detect(std::vector<std::string> files) {
  ridgeline::BatchOptions options;
  const std::string local = absl::GetFlag(FLAGS_local);
  std::unique_ptr<ridgeline::FeatureClient> client;
  if (!local.empty()) {
    if (!absl::GetFlag(FLAGS_server).empty()) {
      return Fail("give --server or --local, not both");
    }
    files.insert(files.begin(), local);
  } else {
    absl::StatusOr<std::unique_ptr<ridgeline::FeatureClient>> made =
        ClientFromFlags();
    if (!made.ok()) return Fail(made.status().ToString());
    client = std::move(*made);
    options.client = client.get();
  }
  if (files.empty()) return Fail("no mesh files given");
  options.out_file = absl::GetFlag(FLAGS_o);
  options.out_dir = absl::GetFlag(FLAGS_out_dir);
  if (!options.out_file.empty() && files.size() > 1) {
    return Fail("-o takes one input; use --out_dir for several");
  }
  options.jobs = absl::GetFlag(FLAGS_jobs);
  options.call.parameters = ParametersFromFlags();
  options.call.deadline = absl::GetFlag(FLAGS_deadline);
  const int chunk_kib = absl::GetFlag(FLAGS_chunk_kib);
  if (chunk_kib < 1 || chunk_kib > 3072) return Fail("--chunk_kib must be in [1, 3072]");
  options.call.chunk_bytes = static_cast<size_t>(chunk_kib) * 1024;
  options.retry.max_attempts = 1 + std::max(0, absl::GetFlag(FLAGS_retries));
  const std::string encoding = absl::GetFlag(FLAGS_encoding);
  if (encoding == "edgebreaker") {
    options.encode.method = ridgeline::DracoMethod::kEdgebreaker;
  } else if (encoding == "sequential") {
    options.encode.method = ridgeline::DracoMethod::kSequential;
  } else {
    return Fail("--encoding must be edgebreaker or sequential");
  }
  options.encode.quantization_bits = absl::GetFlag(FLAGS_quantization_bits);
  options.json.include_timings = absl::GetFlag(FLAGS_timings);

  ridgeline::ProgressDisplay display(stderr, isatty(STDERR_FILENO) != 0,
                                     static_cast<int>(files.size()));
  const std::vector<ridgeline::FileOutcome> outcomes = ridgeline::RunBatch(
      files, options, absl::GetFlag(FLAGS_progress) ? &display : nullptr);
  display.Clear();
  bool failed = false;
  for (const auto& o : outcomes) failed = failed || !o.status.ok();
  if (files.size() > 1 || failed) {
    std::printf("\n%s", ridgeline::FormatOutcomeTable(outcomes).c_str());
  }
  return failed ? 1 : 0;
}

// `ridgeline match A B`: in process with --local (no value needed:
// --local=1 or any non-empty value), else on --server.
int Match(const std::vector<std::string>& files) {
  if (files.size() != 2) return Fail("match takes exactly two mesh files");
  ridgeline::MatchRunOptions options;
  std::unique_ptr<ridgeline::FeatureClient> client;
  const bool local = !absl::GetFlag(FLAGS_local).empty();
  if (local == !absl::GetFlag(FLAGS_server).empty()) {
    return Fail("match needs --local or --server (one of them)");
  }
  if (!local) {
    absl::StatusOr<std::unique_ptr<ridgeline::FeatureClient>> made =
        ClientFromFlags();
    if (!made.ok()) return Fail(made.status().ToString());
    client = std::move(*made);
    options.client = client.get();
  }
  options.call.parameters_a = ParametersFromFlags();
  options.call.parameters_b = ParametersFromFlags();
  if (auto v = absl::GetFlag(FLAGS_corner_tolerance_rel)) {
    options.call.match_parameters.set_corner_tolerance_rel(*v);
  }
  if (auto v = absl::GetFlag(FLAGS_curve_tolerance_rel)) {
    options.call.match_parameters.set_curve_tolerance_rel(*v);
  }
  options.call.deadline = absl::GetFlag(FLAGS_deadline);
  const int chunk_kib = absl::GetFlag(FLAGS_chunk_kib);
  if (chunk_kib < 1 || chunk_kib > 3072) return Fail("--chunk_kib must be in [1, 3072]");
  options.call.chunk_bytes = static_cast<size_t>(chunk_kib) * 1024;
  const std::string encoding = absl::GetFlag(FLAGS_encoding);
  if (encoding == "edgebreaker") {
    options.encode.method = ridgeline::DracoMethod::kEdgebreaker;
  } else if (encoding == "sequential") {
    options.encode.method = ridgeline::DracoMethod::kSequential;
  } else {
    return Fail("--encoding must be edgebreaker or sequential");
  }
  options.encode.quantization_bits = absl::GetFlag(FLAGS_quantization_bits);
  options.scale_b = absl::GetFlag(FLAGS_scale_b);

  absl::StatusOr<ridgeline::MatchReport> report =
      ridgeline::RunMatchFiles(files[0], files[1], options);
  if (!report.ok()) {
    std::fprintf(stderr, "ridgeline: match %s %s: %s\n", files[0].c_str(),
                 files[1].c_str(), report.status().ToString().c_str());
    return 1;
  }
  ridgeline::ResultJsonOptions json;
  json.include_timings = absl::GetFlag(FLAGS_timings);
  const std::string text = ridgeline::MatchReportToJson(*report, json);
  const std::string out = absl::GetFlag(FLAGS_o);
  if (out.empty()) {
    std::fwrite(text.data(), 1, text.size(), stdout);
  } else {
    std::ofstream file(out, std::ios::binary);
    file << text;
    if (!file.flush()) return Fail(absl::StrCat("cannot write ", out));
  }
  const ridgeline::MatchResult& m = report->match;
  std::fprintf(stderr,
               "matched %zu of %zu/%zu corners and %zu of %zu/%zu curves; "
               "unmatched: a %zu corners %zu curves, b %zu corners %zu curves\n",
               m.corners.size(), report->detection_a.corners.size(),
               report->detection_b.corners.size(), m.curves.size(),
               report->detection_a.curves.size(),
               report->detection_b.curves.size(), m.a.unmatched_corners.size(),
               m.a.unmatched_curves.size(), m.b.unmatched_corners.size(),
               m.b.unmatched_curves.size());
  return 0;
}

// absl flags want underscores; people type dashes.
std::vector<char*> NormalizeFlagNames(int argc, char** argv,
                                      std::vector<std::string>* storage) {
  storage->reserve(argc);
  std::vector<char*> out;
  for (int i = 0; i < argc; ++i) {
    std::string arg = argv[i];
    if (i > 0 && absl::StartsWith(arg, "--")) {
      const size_t end = std::min(arg.find('='), arg.size());
      for (size_t k = 2; k < end; ++k) {
        if (arg[k] == '-') arg[k] = '_';
      }
    }
    storage->push_back(arg);
  }
  for (std::string& s : *storage) out.push_back(s.data());
  return out;
}

}  // namespace

// Restarts this process once with huge pages for malloc, unless the caller
// set GLIBC_TUNABLES (glibc reads it only at start-up). A --local detection
// of a large mesh touches a few hundred bytes per triangle of fresh memory,
// and on a VM the 4 KiB page faults cost more than the work done in the
// pages: a 1.5M-triangle OBJ takes about half the CPU time with huge pages.
// Should the exec fail, the process simply goes on without them.
void RestartWithHugePages(char** argv) {
  if (std::getenv("GLIBC_TUNABLES") != nullptr) return;
  if (setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1", 0) != 0) return;
  execv("/proc/self/exe", argv);
}

int main(int argc, char** argv) {
  RestartWithHugePages(argv);
  absl::SetProgramUsageMessage(kUsage);
  std::vector<std::string> storage;
  std::vector<char*> normalized = NormalizeFlagNames(argc, argv, &storage);
  std::vector<char*> positional = absl::ParseCommandLine(
      static_cast<int>(normalized.size()), normalized.data());
  if (positional.size() < 2) return Fail(std::string("missing command\n") + kUsage);
  const std::string command = positional[1];
  std::vector<std::string> rest(positional.begin() + 2, positional.end());
  if (command == "detect") return Detect(rest);
  if (command == "match") return Match(rest);
  if (command == "health") {
    if (!rest.empty()) return Fail("health takes no files");
    return Health();
  }
  return Fail(absl::StrCat("unknown command \"", command, "\"\n", kUsage));
}

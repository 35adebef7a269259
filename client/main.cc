// ridgeline: the command-line client.
//   ridgeline detect --server HOST:PORT [options] FILES...
//   ridgeline detect --local MESH -o OUT.json
//   ridgeline health --server HOST:PORT
//   ridgeline match A B [--local | --server HOST:PORT] -o OUT.json
//   ridgeline help [COMMAND]
// Flags live here and only here. Flag names accept '-' for '_'
// (--out-dir == --out_dir). Exit codes: 0 success, 1 a mesh (or the
// server) failed, 2 a usage error, 3 results could not be written.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/status/statusor.h"
#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/time/time.h"
#include "client/batch_runner.h"
#include "client/batch_summary.h"
#include "client/cli_args.h"
#include "client/command_help.h"
#include "client/exports.h"
#include "client/feature_client.h"
#include "client/html_report.h"
#include "client/match_json.h"
#include "client/match_runner.h"
#include "client/mesh_input.h"
#include "client/output_plan.h"
#include "client/progress_display.h"
#include "client/render.h"
#include "client/result_json_reader.h"
#include "core/detect.h"
#include "proto/wire_conversion.h"

ABSL_FLAG(std::string, server, "",
          "Server target: host:port, a comma-separated list of them, or "
          "dns:///name:port (spread with round_robin).");
ABSL_FLAG(bool, local, false,
          "Run the detector in-process instead of calling a server (same "
          "JSON as remote).");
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
ABSL_FLAG(std::string, input_format, "",
          "detect: the format of '-' (standard input): obj, off, ply, stl or "
          "drc.");
ABSL_FLAG(std::string, export, "",
          "detect: also write these beside each JSON, same stem: any of "
          "vtp (VTK XML PolyData for ParaView), ply, obj (the feature lines "
          "for MeshLab, Blender), comma-separated.");
ABSL_FLAG(std::string, summary, "",
          "detect: write per-file rows and totals to this .json or .csv file.");
ABSL_FLAG(std::string, report, "",
          "detect: write an HTML page with one row per mesh (thumbnail, "
          "counts, intake findings, time, status) and totals.");
ABSL_FLAG(std::string, result, "",
          "render: draw the features of this detect JSON (it must be of the "
          "same mesh); unset: detect in-process first.");
ABSL_FLAG(std::string, views, "iso",
          "render: the views, side by side: iso, top, front, side "
          "(comma-separated).");
ABSL_FLAG(int, size, 512, "render: pixels per view (square).");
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
          "Ridgeline's CAD-mesh departures from the paper (default on); "
          "false turns them off. The paper's own algorithm also takes "
          "its theta_l of 15 deg: --edge_angle_lower_deg=15.");
ABSL_FLAG(std::vector<std::string>, rules_off, {},
          "Ridgeline's rules to turn off one by one, comma-separated "
          "(e.g. crease_gaps,second_look; the names are listed below); the "
          "JSON's parameters say which rules ran.");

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

constexpr int kExitMeshFailed = 1;
constexpr int kExitUsage = 2;
constexpr int kExitWriteFailed = 3;

// `ridgeline help COMMAND`: the usage of one command and its flags.
int Help(const std::string& command) {
  absl::StatusOr<std::string> help = ridgeline::CommandHelp(command);
  if (!help.ok()) {
    std::fprintf(stderr, "ridgeline: %s\n%s\n",
                 std::string(help.status().message()).c_str(),
                 ridgeline::CliUsage());
    return kExitUsage;
  }
  std::printf("%s", help->c_str());
  return 0;
}

absl::StatusOr<std::string> ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot read ", path));
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A usage error: the command line itself is wrong.
int Fail(const std::string& message) {
  std::fprintf(stderr, "ridgeline: %s\n", message.c_str());
  return kExitUsage;
}

int FailWrite(const absl::Status& status) {
  std::fprintf(stderr, "ridgeline: %s\n",
               std::string(status.message()).c_str());
  return kExitWriteFailed;
}

// The detection flags as a request's parameters; InvalidArgument for a
// --rules_off name the detector does not know (before any mesh is read).
absl::StatusOr<ridgeline::v1::DetectParameters> ParametersFromFlags() {
  ridgeline::v1::DetectParameters p;
  if (auto v = absl::GetFlag(FLAGS_face_angle_upper_deg))
    p.set_face_angle_upper_deg(*v);
  if (auto v = absl::GetFlag(FLAGS_face_angle_lower_deg))
    p.set_face_angle_lower_deg(*v);
  if (auto v = absl::GetFlag(FLAGS_face_angle_ratio))
    p.set_face_angle_ratio(*v);
  if (auto v = absl::GetFlag(FLAGS_angle_defect_upper_deg))
    p.set_angle_defect_upper_deg(*v);
  if (auto v = absl::GetFlag(FLAGS_angle_defect_lower_deg))
    p.set_angle_defect_lower_deg(*v);
  if (auto v = absl::GetFlag(FLAGS_angle_defect_ratio))
    p.set_angle_defect_ratio(*v);
  if (auto v = absl::GetFlag(FLAGS_edge_angle_upper_deg))
    p.set_edge_angle_upper_deg(*v);
  if (auto v = absl::GetFlag(FLAGS_edge_angle_lower_deg))
    p.set_edge_angle_lower_deg(*v);
  if (auto v = absl::GetFlag(FLAGS_edge_angle_ratio))
    p.set_edge_angle_ratio(*v);
  if (auto v = absl::GetFlag(FLAGS_short_length_edges))
    p.set_short_length_edges(*v);
  if (auto v = absl::GetFlag(FLAGS_adaptive_rules)) p.set_adaptive_rules(*v);
  for (const std::string& name : absl::GetFlag(FLAGS_rules_off)) {
    p.add_rules_off(name);
  }
  if (auto known = ridgeline::OptionsFromProto(p); !known.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("--", known.status().message()));
  }
  return p;
}

absl::StatusOr<std::unique_ptr<ridgeline::FeatureClient>> ClientFromFlags() {
  ridgeline::ConnectionOptions c;
  c.target = absl::GetFlag(FLAGS_server);
  if (c.target.empty())
    return absl::InvalidArgumentError("--server is required");
  const std::string ca = absl::GetFlag(FLAGS_ca);
  const std::string cert = absl::GetFlag(FLAGS_cert);
  const std::string key = absl::GetFlag(FLAGS_key);
  c.tls = absl::GetFlag(FLAGS_tls) || !ca.empty() || !cert.empty();
  if (cert.empty() != key.empty()) {
    return absl::InvalidArgumentError("--cert and --key go together");
  }
  for (const auto& [path, out] :
       {std::pair{ca, &c.ca_pem}, std::pair{cert, &c.cert_pem},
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

// The call settings `detect` and `match` share, from their flags: a client
// of --server unless `local`, the deadline and chunk size of each call, and
// how non-.drc meshes are encoded to send. Returns 0, or the exit code of
// the usage error it printed.
int CallSettingsFromFlags(bool local,
                          std::unique_ptr<ridgeline::FeatureClient>* client,
                          ridgeline::CallSettings* call,
                          ridgeline::DracoEncodeOptions* encode) {
  if (!local) {
    absl::StatusOr<std::unique_ptr<ridgeline::FeatureClient>> made =
        ClientFromFlags();
    if (!made.ok()) return Fail(made.status().ToString());
    *client = std::move(*made);
  }
  call->deadline = absl::GetFlag(FLAGS_deadline);
  const int chunk_kib = absl::GetFlag(FLAGS_chunk_kib);
  if (chunk_kib < 1 || chunk_kib > 3072)
    return Fail("--chunk_kib must be in [1, 3072]");
  call->chunk_bytes = static_cast<size_t>(chunk_kib) * 1024;
  const std::string encoding = absl::GetFlag(FLAGS_encoding);
  if (encoding == "edgebreaker") {
    encode->method = ridgeline::DracoMethod::kEdgebreaker;
  } else if (encoding == "sequential") {
    encode->method = ridgeline::DracoMethod::kSequential;
  } else {
    return Fail("--encoding must be edgebreaker or sequential");
  }
  encode->quantization_bits = absl::GetFlag(FLAGS_quantization_bits);
  return 0;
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

// The checks that need no work done: what can be refused is refused
// before the first mesh is read.
int PlanDetect(const std::vector<std::string>& files,
               ridgeline::BatchOptions& options) {
  if (files.empty()) return Fail("no mesh files given");
  const int stdin_inputs =
      static_cast<int>(std::count(files.begin(), files.end(), "-"));
  if (stdin_inputs > 1) return Fail("'-' (standard input) can be given once");
  if (stdin_inputs == 1 && absl::GetFlag(FLAGS_input_format).empty()) {
    return Fail(
        "'-' reads standard input: give its format with "
        "--input_format=obj|off|ply|stl|drc");
  }
  const std::string out_file = absl::GetFlag(FLAGS_o);
  const std::string out_dir = absl::GetFlag(FLAGS_out_dir);
  if (!out_file.empty() && files.size() > 1) {
    return Fail("-o takes one input; use --out_dir for several");
  }
  absl::StatusOr<std::vector<std::string>> paths =
      ridgeline::PlanJsonPaths(files, out_file, out_dir);
  if (!paths.ok()) return Fail(std::string(paths.status().message()));
  options.json_paths = *std::move(paths);
  absl::StatusOr<std::vector<ridgeline::ExportFormat>> exports =
      ridgeline::ParseExportFormats(absl::GetFlag(FLAGS_export));
  if (!exports.ok()) return Fail(std::string(exports.status().message()));
  options.exports = *std::move(exports);
  std::vector<std::string> folders = {
      out_file.empty() ? out_dir : ridgeline::FolderOf(out_file)};
  const std::string summary = absl::GetFlag(FLAGS_summary);
  if (!summary.empty()) {
    if (!absl::EndsWith(summary, ".json") && !absl::EndsWith(summary, ".csv")) {
      return Fail("--summary must name a .json or .csv file");
    }
    folders.push_back(ridgeline::FolderOf(summary));
  }
  const std::string report = absl::GetFlag(FLAGS_report);
  if (!report.empty()) {
    if (!absl::EndsWith(report, ".html"))
      return Fail("--report must name an .html file");
    folders.push_back(ridgeline::FolderOf(report));
    options.thumbnails = true;
  }
  for (const std::string& folder : folders) {
    absl::Status ready = ridgeline::PrepareOutputFolder(folder);
    if (!ready.ok()) return FailWrite(ready);
  }
  return 0;
}

int Detect(std::vector<std::string> files) {
  ridgeline::BatchOptions options;
  std::unique_ptr<ridgeline::FeatureClient> client;
  const bool local = absl::GetFlag(FLAGS_local);
  if (local && !absl::GetFlag(FLAGS_server).empty()) {
    return Fail("give --server or --local, not both");
  }
  absl::StatusOr<ridgeline::v1::DetectParameters> parameters =
      ParametersFromFlags();
  if (!parameters.ok()) return Fail(std::string(parameters.status().message()));
  options.call.parameters = *parameters;
  if (const int planned = PlanDetect(files, options); planned != 0)
    return planned;
  if (const int refused =
          CallSettingsFromFlags(local, &client, &options.call, &options.encode);
      refused != 0) {
    return refused;
  }
  options.client = client.get();
  options.jobs = absl::GetFlag(FLAGS_jobs);
  options.retry.max_attempts = 1 + std::max(0, absl::GetFlag(FLAGS_retries));
  options.json.include_timings = absl::GetFlag(FLAGS_timings);
  auto stdin_at = std::find(files.begin(), files.end(), "-");
  if (stdin_at != files.end()) {
    absl::StatusOr<std::string> copy =
        ridgeline::CopyStdinToFile(absl::GetFlag(FLAGS_input_format));
    if (!copy.ok()) {
      return copy.status().code() == absl::StatusCode::kInvalidArgument
                 ? Fail(std::string(copy.status().message()))
                 : FailWrite(copy.status());
    }
    *stdin_at = options.stdin_copy = *copy;
  }

  ridgeline::ProgressDisplay display(stderr, isatty(STDERR_FILENO) != 0,
                                     static_cast<int>(files.size()));
  const std::vector<ridgeline::FileOutcome> outcomes = ridgeline::RunBatch(
      files, options, absl::GetFlag(FLAGS_progress) ? &display : nullptr);
  display.Clear();
  ridgeline::RemoveStdinCopy(options.stdin_copy);
  bool failed = false, write_failed = false;
  for (const auto& o : outcomes) {
    failed = failed || !o.status.ok();
    write_failed = write_failed || o.write_failed;
  }
  if (files.size() > 1 || failed) {
    std::printf("\n%s", ridgeline::FormatOutcomeTable(outcomes).c_str());
  }
  const std::string summary = absl::GetFlag(FLAGS_summary);
  if (!summary.empty()) {
    absl::Status written = ridgeline::WriteBatchSummary(summary, outcomes);
    if (!written.ok()) return FailWrite(written);
  }
  const std::string report = absl::GetFlag(FLAGS_report);
  if (!report.empty()) {
    absl::Status written = ridgeline::WriteOutputFile(
        report, ridgeline::BatchReportHtml(outcomes));
    if (!written.ok()) return FailWrite(written);
  }
  if (write_failed) return kExitWriteFailed;
  return failed ? kExitMeshFailed : 0;
}

// `ridgeline match A B`: in process with --local, else on --server.
int Match(const std::vector<std::string>& files) {
  if (files.size() != 2) return Fail("match takes exactly two mesh files");
  ridgeline::MatchRunOptions options;
  std::unique_ptr<ridgeline::FeatureClient> client;
  const bool local = absl::GetFlag(FLAGS_local);
  if (local == !absl::GetFlag(FLAGS_server).empty()) {
    return Fail("match needs --local or --server (one of them)");
  }
  if (const int refused =
          CallSettingsFromFlags(local, &client, &options.call, &options.encode);
      refused != 0) {
    return refused;
  }
  options.client = client.get();
  // The server logs it: a match can be joined to its files.
  options.call.request_id = ridgeline::MakeRequestId(files[0]);
  absl::StatusOr<ridgeline::v1::DetectParameters> parameters =
      ParametersFromFlags();
  if (!parameters.ok()) return Fail(std::string(parameters.status().message()));
  options.call.parameters_a = *parameters;
  options.call.parameters_b = *parameters;
  if (auto v = absl::GetFlag(FLAGS_corner_tolerance_rel)) {
    options.call.match_parameters.set_corner_tolerance_rel(*v);
  }
  if (auto v = absl::GetFlag(FLAGS_curve_tolerance_rel)) {
    options.call.match_parameters.set_curve_tolerance_rel(*v);
  }
  options.scale_b = absl::GetFlag(FLAGS_scale_b);
  const std::string out = absl::GetFlag(FLAGS_o);
  if (!out.empty()) {
    absl::Status ready =
        ridgeline::PrepareOutputFolder(ridgeline::FolderOf(out));
    if (!ready.ok()) return FailWrite(ready);
  }

  absl::StatusOr<ridgeline::MatchReport> report =
      ridgeline::RunMatchFiles(files[0], files[1], options);
  if (!report.ok()) {
    std::fprintf(stderr, "ridgeline: match %s %s: %s\n", files[0].c_str(),
                 files[1].c_str(), report.status().ToString().c_str());
    return kExitMeshFailed;
  }
  ridgeline::ResultJsonOptions json;
  json.include_timings = absl::GetFlag(FLAGS_timings);
  const std::string text = ridgeline::MatchReportToJson(*report, json);
  if (out.empty()) {
    std::fwrite(text.data(), 1, text.size(), stdout);
  } else {
    absl::Status written = ridgeline::WriteOutputFile(out, text);
    if (!written.ok()) return FailWrite(written);
  }
  std::fprintf(stderr, "%s\n", ridgeline::MatchSummaryLine(*report).c_str());
  return 0;
}

// The result to draw: --result's, checked against the mesh, or a fresh
// in-process detection.
absl::StatusOr<ridgeline::DetectionResult> ResultToRender(
    const ridgeline::MeshArrays& mesh) {
  const std::string path = absl::GetFlag(FLAGS_result);
  if (path.empty()) {
    absl::StatusOr<ridgeline::v1::DetectParameters> parameters =
        ParametersFromFlags();
    if (!parameters.ok()) return parameters.status();
    absl::StatusOr<ridgeline::DetectOptions> options =
        ridgeline::OptionsFromProto(*parameters);
    if (!options.ok()) return options.status();
    return ridgeline::DetectFeatures(mesh, *options);
  }
  absl::StatusOr<ridgeline::DetectionResult> result =
      ridgeline::ReadResultJson(path);
  if (result.ok() &&
      (result->vertices != static_cast<int64_t>(mesh.positions.size()) ||
       result->faces != static_cast<int64_t>(mesh.triangles.size()))) {
    return absl::InvalidArgumentError(absl::StrCat(
        path, " is a result for ", result->vertices, " vertices and ",
        result->faces, " faces, not for this mesh (", mesh.positions.size(),
        " and ", mesh.triangles.size(), ")"));
  }
  return result;
}

int Render(const std::vector<std::string>& files) {
  if (files.size() != 1) return Fail("render takes one mesh file");
  const std::string out = absl::GetFlag(FLAGS_o);
  if (!absl::EndsWith(out, ".png") && !absl::EndsWith(out, ".svg")) {
    return Fail("render needs -o OUT.png or -o OUT.svg");
  }
  ridgeline::RenderOptions options;
  absl::StatusOr<std::vector<ridgeline::RenderView>> views =
      ridgeline::ParseRenderViews(absl::GetFlag(FLAGS_views));
  if (!views.ok()) return Fail(std::string(views.status().message()));
  options.views = *views;
  options.panel_pixels = absl::GetFlag(FLAGS_size);
  if (options.panel_pixels < 32 || options.panel_pixels > 4096) {
    return Fail("--size must be in [32, 4096]");
  }
  options.title = files[0].substr(files[0].find_last_of('/') + 1);
  absl::Status ready = ridgeline::PrepareOutputFolder(ridgeline::FolderOf(out));
  if (!ready.ok()) return FailWrite(ready);
  absl::StatusOr<ridgeline::MeshArrays> mesh =
      ridgeline::LoadMeshArrays(files[0]);
  absl::StatusOr<ridgeline::DetectionResult> result =
      mesh.ok() ? ResultToRender(*mesh) : mesh.status();
  if (!result.ok()) {
    std::fprintf(stderr, "ridgeline: render: %s\n",
                 result.status().ToString().c_str());
    return kExitMeshFailed;
  }
  absl::Status drawn = ridgeline::RenderToFile(*mesh, *result, options, out);
  if (!drawn.ok()) return FailWrite(drawn);
  std::printf("%s -> %s\n", files[0].c_str(), out.c_str());
  return 0;
}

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

}  // namespace

int main(int argc, char** argv) {
  RestartWithHugePages(argv);
  absl::StatusOr<ridgeline::CliArgs> args = ridgeline::ParseCliArgs(argc, argv);
  if (!args.ok()) return Fail(std::string(args.status().message()));
  if (args->version) {
    std::printf("ridgeline %s\n", ridgeline::RidgelineVersion());
    return 0;
  }
  const std::vector<std::string>& positional = args->positional;
  const std::string command = positional.empty() ? "" : positional[0];
  if (args->help) return Help(command);
  if (command.empty())
    return Fail(std::string("missing command\n") + ridgeline::CliUsage());
  std::vector<std::string> rest(positional.begin() + 1, positional.end());
  if (command == "help") return Help(rest.empty() ? "" : rest[0]);
  if (command == "detect") return Detect(rest);
  if (command == "match") return Match(rest);
  if (command == "render") return Render(rest);
  if (command == "health") {
    if (!rest.empty()) return Fail("health takes no files");
    return Health();
  }
  return Fail(absl::StrCat("unknown command \"", command, "\"\n",
                           ridgeline::CliUsage()));
}

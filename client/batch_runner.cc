#include "client/batch_runner.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>

#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/time/clock.h"
#include "client/mesh_input.h"
#include "client/output_plan.h"
#include "client/render.h"
#include "core/detect.h"
#include "proto/sha256.h"
#include "proto/wire_conversion.h"

namespace ridgeline {
namespace {

// Shared by the batch's threads: whether the servers looked dead the last
// time a file finished.
struct BatchState {
  std::atomic<bool> servers_down{false};
  std::mutex print_mu;
};

absl::StatusOr<std::string> ReadFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat(path, ": cannot open"));
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

absl::StatusOr<DetectionResult> DetectOne(const std::string& file,
                                          const std::string& label,
                                          const BatchOptions& options,
                                          BatchState& state,
                                          ProgressDisplay* display,
                                          FileOutcome& outcome) {
  DetectCall call = options.call;
  call.request_id = outcome.request_id;
  call.progress = [display, &label](absl::string_view stage, double fraction) {
    if (display != nullptr) display->Update(label, stage, fraction);
  };
  outcome.attempts = 1;
  if (options.client == nullptr) {
    if (display != nullptr) display->Update(label, "read", 0);
    absl::StatusOr<MeshArrays> mesh = LoadMeshArrays(file);
    if (!mesh.ok()) return mesh.status();
    RunControl control;
    control.progress = [&call](std::string_view stage, double fraction) {
      call.progress(absl::string_view(stage.data(), stage.size()), fraction);
    };
    absl::StatusOr<DetectOptions> detect = OptionsFromProto(call.parameters);
    if (!detect.ok()) return detect.status();
    return DetectFeatures(*mesh, *detect, control);
  }
  if (display != nullptr) display->Update(label, "encode", 0);
  absl::StatusOr<std::string> encoded = LoadEncodedMesh(file, options.encode);
  if (!encoded.ok()) return encoded.status();
  if (display != nullptr) display->Update(label, "upload", 0);
  RetryPolicy retry = options.retry;
  if (state.servers_down.load()) retry.max_attempts = 1;
  retry.on_retry = [&](int attempt, const absl::Status& s,
                       absl::Duration wait) {
    std::lock_guard<std::mutex> lock(state.print_mu);
    if (display != nullptr) display->Clear();
    std::fprintf(
        stderr, "%s: attempt %d failed (%s); retrying in %s\n", label.c_str(),
        attempt, s.ToString().c_str(),
        absl::FormatDuration(absl::Trunc(wait, absl::Milliseconds(1))).c_str());
  };
  absl::StatusOr<DetectionResult> result =
      options.client->DetectWithRetry(*encoded, call, retry, &outcome.attempts);
  if (result.ok()) {
    state.servers_down = false;
  } else if (result.status().code() == absl::StatusCode::kUnavailable &&
             outcome.attempts >= options.retry.max_attempts &&
             !state.servers_down.exchange(true)) {
    std::lock_guard<std::mutex> lock(state.print_mu);
    std::fprintf(stderr,
                 "ridgeline: no server answered after %d attempts; later "
                 "files try once each until one succeeds\n",
                 outcome.attempts);
  }
  return result;
}

// Writes the JSON (with its source) and the exports of a finished file.
absl::Status WriteOutputs(const std::string& file, const std::string& label,
                          const DetectionResult& result,
                          const BatchOptions& options, FileOutcome& o) {
  ResultJsonOptions json = options.json;
  absl::StatusOr<std::string> bytes = ReadFileBytes(file);
  if (!bytes.ok()) return bytes.status();
  json.source = ResultSource{
      label, absl::BytesToHexString(Sha256Digest(*bytes)), o.request_id};
  absl::Status written =
      WriteOutputFile(o.json_path, DetectionResultToJson(result, json));
  if (!written.ok() || (options.exports.empty() && !options.thumbnails)) {
    return written;
  }
  // Exports and pictures need coordinates; the server sent none back, so
  // read the mesh here (the same ids either way, client/mesh_input.h).
  absl::StatusOr<MeshArrays> mesh = LoadMeshArrays(file);
  if (!mesh.ok()) return mesh.status();
  if (options.thumbnails) {
    RenderOptions picture;
    picture.panel_pixels = 160;
    picture.legend = false;
    absl::StatusOr<std::string> png = RenderPng(*mesh, result, picture);
    if (png.ok()) o.thumbnail_png = *std::move(png);
  }
  return WriteExports(*mesh, result, o.json_path, options.exports);
}

void Record(const DetectionResult& result, FileOutcome& o) {
  o.vertices = result.vertices;
  o.faces = result.faces;
  o.feature_edges = static_cast<int64_t>(result.edges.size());
  o.feature_vertices = static_cast<int64_t>(result.corners.size());
  o.curves = static_cast<int64_t>(result.curves.size());
  o.patches = static_cast<int64_t>(result.patches.patches.size());
  o.intake = result.intake;
}

}  // namespace

std::string MakeRequestId(const std::string& file) {
  thread_local std::mt19937_64 rng(std::random_device{}());
  const size_t slash = file.find_last_of('/');
  const std::string name =
      file == "-"
          ? "stdin"
          : (slash == std::string::npos ? file : file.substr(slash + 1));
  return absl::StrFormat("%s-%08x", name, static_cast<uint32_t>(rng()));
}

std::string SummaryLine(const std::string& file,
                        const DetectionResult& result) {
  std::map<std::string, int> kinds;
  for (const Corner& c : result.corners) ++kinds[CornerKindName(c.kind)];
  std::vector<std::string> kind_text;
  for (const auto& [kind, count] : kinds) {
    kind_text.push_back(absl::StrCat(count, " ", kind));
  }
  const int64_t closed =
      std::count_if(result.curves.begin(), result.curves.end(),
                    [](const FeatureCurve& c) { return c.closed; });
  return absl::StrCat(
      file, ": ", result.vertices, " vertices, ", result.faces, " faces -> ",
      result.edges.size(), " feature edges, ", result.corners.size(),
      " feature vertices",
      kind_text.empty()
          ? ""
          : absl::StrCat(" (", absl::StrJoin(kind_text, ", "), ")"),
      ", ", result.curves.size(), " curves (", closed, " closed), ",
      result.patches.patches.size(), " patches");
}

std::vector<FileOutcome> RunBatch(const std::vector<std::string>& files,
                                  const BatchOptions& options,
                                  ProgressDisplay* display) {
  std::vector<FileOutcome> outcomes(files.size());
  std::atomic<size_t> next{0};
  BatchState state;
  auto work = [&] {
    for (size_t i = next.fetch_add(1); i < files.size();
         i = next.fetch_add(1)) {
      FileOutcome& o = outcomes[i];
      const std::string& file = files[i];
      o.file = file == options.stdin_copy ? "-" : file;
      o.request_id = MakeRequestId(o.file);
      const absl::Time start = absl::Now();
      absl::StatusOr<DetectionResult> result =
          DetectOne(file, o.file, options, state, display, o);
      if (result.ok()) {
        Record(*result, o);
        o.json_path = options.json_paths[i];
        o.status = WriteOutputs(file, o.file, *result, options, o);
        o.write_failed =
            o.status.code() == absl::StatusCode::kFailedPrecondition;
      } else {
        o.status = result.status();
      }
      o.seconds = absl::ToDoubleSeconds(absl::Now() - start);
      if (display != nullptr) display->Done(o.file);
      std::lock_guard<std::mutex> lock(state.print_mu);
      if (display != nullptr) display->Clear();
      const std::string retries =
          o.attempts > 1 ? absl::StrCat(", ", o.attempts, " attempts") : "";
      if (o.status.ok()) {
        std::printf("%s -> %s (%.2f s%s)\n",
                    SummaryLine(o.file, *result).c_str(), o.json_path.c_str(),
                    o.seconds, retries.c_str());
      } else {
        std::printf("%s: FAILED %s%s\n", o.file.c_str(),
                    o.status.ToString().c_str(), retries.c_str());
      }
      std::fflush(stdout);
    }
  };
  const int threads = std::clamp<int>(
      options.jobs, 1, static_cast<int>(std::max<size_t>(files.size(), 1)));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  return outcomes;
}

std::string OutcomeStatusName(const FileOutcome& o) {
  if (o.status.ok()) return "OK";
  return o.write_failed ? "WRITE_FAILED"
                        : absl::StatusCodeToString(o.status.code());
}

std::string FormatOutcomeTable(const std::vector<FileOutcome>& outcomes) {
  size_t width = 4;
  for (const FileOutcome& o : outcomes) width = std::max(width, o.file.size());
  std::string table =
      absl::StrFormat("%-*s  %-19s %10s %10s %8s %8s %7s %7s %8s %8s\n", width,
                      "file", "status", "vertices", "faces", "edges", "corners",
                      "curves", "patches", "attempts", "seconds");
  for (const FileOutcome& o : outcomes) {
    const std::string status = OutcomeStatusName(o);
    table += absl::StrFormat(
        "%-*s  %-19s %10d %10d %8d %8d %7d %7d %8d %8.2f\n", width, o.file,
        status, o.vertices, o.faces, o.feature_edges, o.feature_vertices,
        o.curves, o.patches, o.attempts, o.seconds);
  }
  return table;
}

}  // namespace ridgeline

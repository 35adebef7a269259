#include "client/batch_runner.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/time/clock.h"
#include "client/mesh_input.h"
#include "core/detect.h"
#include "proto/wire_conversion.h"

namespace ridgeline {
namespace {

std::string Stem(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

absl::StatusOr<DetectionResult> DetectOne(const std::string& file,
                                          const BatchOptions& options,
                                          ProgressDisplay* display) {
  DetectCall call = options.call;
  call.progress = [display, &file](absl::string_view stage, double fraction) {
    if (display != nullptr) display->Update(file, stage, fraction);
  };
  if (options.client == nullptr) {
    if (display != nullptr) display->Update(file, "read", 0);
    absl::StatusOr<MeshArrays> mesh = LoadMeshArrays(file);
    if (!mesh.ok()) return mesh.status();
    RunControl control;
    control.progress = [&call](std::string_view stage, double fraction) {
      call.progress(absl::string_view(stage.data(), stage.size()), fraction);
    };
    return DetectFeatures(*mesh, OptionsFromProto(call.parameters), control);
  }
  if (display != nullptr) display->Update(file, "encode", 0);
  absl::StatusOr<std::string> encoded = LoadEncodedMesh(file, options.encode);
  if (!encoded.ok()) return encoded.status();
  if (display != nullptr) display->Update(file, "upload", 0);
  return options.client->DetectWithRetry(*encoded, call, options.retry);
}

absl::Status WriteFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) return absl::UnavailableError(absl::StrCat("cannot write ", path));
  return absl::OkStatus();
}

}  // namespace

std::string JsonPathFor(const std::string& file, const BatchOptions& options) {
  if (!options.out_file.empty()) return options.out_file;
  return absl::StrCat(options.out_dir.empty() ? "." : options.out_dir, "/",
                      Stem(file), ".json");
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
      kind_text.empty() ? "" : absl::StrCat(" (", absl::StrJoin(kind_text, ", "), ")"),
      ", ", result.curves.size(), " curves (", closed, " closed)");
}

std::vector<FileOutcome> RunBatch(const std::vector<std::string>& files,
                                  const BatchOptions& options,
                                  ProgressDisplay* display) {
  std::vector<FileOutcome> outcomes(files.size());
  std::atomic<size_t> next{0};
  std::mutex print_mu;
  auto work = [&] {
    for (size_t i = next.fetch_add(1); i < files.size(); i = next.fetch_add(1)) {
      FileOutcome& o = outcomes[i];
      o.file = files[i];
      const absl::Time start = absl::Now();
      absl::StatusOr<DetectionResult> result = DetectOne(files[i], options, display);
      if (result.ok()) {
        o.vertices = result->vertices;
        o.faces = result->faces;
        o.feature_edges = static_cast<int64_t>(result->edges.size());
        o.feature_vertices = static_cast<int64_t>(result->corners.size());
        o.curves = static_cast<int64_t>(result->curves.size());
        o.json_path = JsonPathFor(files[i], options);
        o.status = WriteFile(o.json_path,
                             DetectionResultToJson(*result, options.json));
      } else {
        o.status = result.status();
      }
      o.seconds = absl::ToDoubleSeconds(absl::Now() - start);
      if (display != nullptr) display->Done(files[i]);
      std::lock_guard<std::mutex> lock(print_mu);
      if (display != nullptr) display->Clear();
      if (o.status.ok()) {
        std::printf("%s -> %s (%.2f s)\n", SummaryLine(files[i], *result).c_str(),
                    o.json_path.c_str(), o.seconds);
      } else {
        std::printf("%s: FAILED %s\n", files[i].c_str(),
                    o.status.ToString().c_str());
      }
      std::fflush(stdout);
    }
  };
  const int threads =
      std::clamp<int>(options.jobs, 1, static_cast<int>(std::max<size_t>(files.size(), 1)));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  return outcomes;
}

std::string FormatOutcomeTable(const std::vector<FileOutcome>& outcomes) {
  size_t width = 4;
  for (const FileOutcome& o : outcomes) width = std::max(width, o.file.size());
  std::string table = absl::StrFormat(
      "%-*s  %-18s %10s %10s %8s %8s %7s %8s\n", width, "file", "status",
      "vertices", "faces", "edges", "corners", "curves", "seconds");
  for (const FileOutcome& o : outcomes) {
    const std::string status =
        o.status.ok() ? "OK" : absl::StatusCodeToString(o.status.code());
    table += absl::StrFormat("%-*s  %-18s %10d %10d %8d %8d %7d %8.2f\n", width,
                             o.file, status, o.vertices, o.faces,
                             o.feature_edges, o.feature_vertices, o.curves,
                             o.seconds);
  }
  return table;
}

}  // namespace ridgeline

#include "client/batch_summary.h"

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_replace.h"
#include "client/json_writer.h"
#include "client/output_plan.h"

namespace ridgeline {
namespace {

std::string CsvField(absl::string_view text) {
  if (!absl::StrContains(text, ",") && !absl::StrContains(text, "\"") &&
      !absl::StrContains(text, "\n")) {
    return std::string(text);
  }
  return absl::StrCat("\"", absl::StrReplaceAll(text, {{"\"", "\"\""}}), "\"");
}

}  // namespace

BatchTotals SumOutcomes(const std::vector<FileOutcome>& outcomes) {
  BatchTotals t;
  for (const FileOutcome& o : outcomes) {
    ++t.files;
    t.files_ok += o.status.ok();
    t.vertices += o.vertices;
    t.faces += o.faces;
    t.feature_edges += o.feature_edges;
    t.feature_vertices += o.feature_vertices;
    t.curves += o.curves;
    t.patches += o.patches;
    t.attempts += o.attempts;
    t.seconds += o.seconds;
  }
  return t;
}

std::string BatchSummaryJson(const std::vector<FileOutcome>& outcomes) {
  JsonWriter w;
  w.BeginObject();
  w.Key("files");
  w.BeginArray();
  for (const FileOutcome& o : outcomes) {
    w.BeginObject();
    w.Key("file");
    w.String(o.file);
    w.Key("status");
    w.String(OutcomeStatusName(o));
    w.Key("message");
    w.String(o.status.message());
    w.Key("vertices");
    w.Int(o.vertices);
    w.Key("faces");
    w.Int(o.faces);
    w.Key("feature_edges");
    w.Int(o.feature_edges);
    w.Key("feature_vertices");
    w.Int(o.feature_vertices);
    w.Key("curves");
    w.Int(o.curves);
    w.Key("patches");
    w.Int(o.patches);
    w.Key("attempts");
    w.Int(o.attempts);
    w.Key("seconds");
    w.Double(o.seconds);
    w.Key("json");
    w.String(o.json_path);
    w.Key("request_id");
    w.String(o.request_id);
    w.EndObject();
  }
  w.EndArray();
  const BatchTotals t = SumOutcomes(outcomes);
  w.Key("totals");
  w.BeginObject();
  w.Key("files");
  w.Int(t.files);
  w.Key("ok");
  w.Int(t.files_ok);
  w.Key("failed");
  w.Int(t.files - t.files_ok);
  w.Key("vertices");
  w.Int(t.vertices);
  w.Key("faces");
  w.Int(t.faces);
  w.Key("feature_edges");
  w.Int(t.feature_edges);
  w.Key("feature_vertices");
  w.Int(t.feature_vertices);
  w.Key("curves");
  w.Int(t.curves);
  w.Key("patches");
  w.Int(t.patches);
  w.Key("attempts");
  w.Int(t.attempts);
  w.Key("seconds");
  w.Double(t.seconds);
  w.EndObject();
  w.EndObject();
  return w.text() + "\n";
}

std::string BatchSummaryCsv(const std::vector<FileOutcome>& outcomes) {
  std::string out =
      "file,status,message,vertices,faces,feature_edges,feature_vertices,"
      "curves,patches,attempts,seconds,json\n";
  for (const FileOutcome& o : outcomes) {
    absl::StrAppend(&out, CsvField(o.file), ",", OutcomeStatusName(o), ",",
                    CsvField(o.status.message()), ",", o.vertices, ",", o.faces,
                    ",", o.feature_edges, ",", o.feature_vertices, ",",
                    o.curves, ",", o.patches, ",", o.attempts, ",",
                    JsonNumber(o.seconds), ",", CsvField(o.json_path), "\n");
  }
  const BatchTotals t = SumOutcomes(outcomes);
  absl::StrAppend(&out, "TOTAL,", t.files_ok, " of ", t.files, " OK,,",
                  t.vertices, ",", t.faces, ",", t.feature_edges, ",",
                  t.feature_vertices, ",", t.curves, ",", t.patches, ",",
                  t.attempts, ",", JsonNumber(t.seconds), ",\n");
  return out;
}

absl::Status WriteBatchSummary(const std::string& path,
                               const std::vector<FileOutcome>& outcomes) {
  return WriteOutputFile(path, absl::EndsWith(path, ".csv")
                                   ? BatchSummaryCsv(outcomes)
                                   : BatchSummaryJson(outcomes));
}

}  // namespace ridgeline

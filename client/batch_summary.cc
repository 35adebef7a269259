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

// The counts a file's row and the totals share, in the order both print
// them: a FileOutcome's or the BatchTotals' (the same field names).
template <typename Counts>
void WriteCounts(const Counts& c, JsonWriter& w) {
  w.Key("vertices");
  w.Int(c.vertices);
  w.Key("faces");
  w.Int(c.faces);
  w.Key("feature_edges");
  w.Int(c.feature_edges);
  w.Key("feature_vertices");
  w.Int(c.feature_vertices);
  w.Key("curves");
  w.Int(c.curves);
  w.Key("patches");
  w.Int(c.patches);
  w.Key("attempts");
  w.Int(c.attempts);
  w.Key("seconds");
  w.Double(c.seconds);
}

// The same counts as CSV fields, comma-separated.
template <typename Counts>
std::string CsvCounts(const Counts& c) {
  return absl::StrCat(c.vertices, ",", c.faces, ",", c.feature_edges, ",",
                      c.feature_vertices, ",", c.curves, ",", c.patches, ",",
                      c.attempts, ",", JsonNumber(c.seconds));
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
    WriteCounts(o, w);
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
  WriteCounts(t, w);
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
                    CsvField(o.status.message()), ",", CsvCounts(o), ",",
                    CsvField(o.json_path), "\n");
  }
  const BatchTotals t = SumOutcomes(outcomes);
  absl::StrAppend(&out, "TOTAL,", t.files_ok, " of ", t.files, " OK,,",
                  CsvCounts(t), ",\n");
  return out;
}

absl::Status WriteBatchSummary(const std::string& path,
                               const std::vector<FileOutcome>& outcomes) {
  return WriteOutputFile(path, absl::EndsWith(path, ".csv")
                                   ? BatchSummaryCsv(outcomes)
                                   : BatchSummaryJson(outcomes));
}

}  // namespace ridgeline

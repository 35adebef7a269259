#include "client/html_report.h"

#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_replace.h"
#include "client/batch_summary.h"

namespace ridgeline {
namespace {

constexpr char kStyle[] = R"(
body { font-family: "DejaVu Sans", sans-serif; margin: 24px; color: #222; }
h1 { font-size: 20px; }
table { border-collapse: collapse; }
th, td { border: 1px solid #ccc; padding: 4px 8px; text-align: right; }
th { background: #f0f0f0; }
td.file, td.intake, td.status, th.left { text-align: left; }
tr.failed td.status { color: #b00; font-weight: bold; }
tr.ok td.status { color: #070; }
tfoot td { font-weight: bold; background: #f8f8f8; }
img { display: block; width: 160px; }
)";

std::string Escape(absl::string_view text) {
  return absl::StrReplaceAll(
      text, {{"&", "&amp;"}, {"<", "&lt;"}, {">", "&gt;"}, {"\"", "&quot;"}});
}

std::string Cell(const std::string& cls, const std::string& html) {
  return cls.empty() ? absl::StrCat("<td>", html, "</td>")
                     : absl::StrCat("<td class=\"", cls, "\">", html, "</td>");
}

std::string Row(const FileOutcome& o) {
  const std::string picture =
      o.thumbnail_png.empty()
          ? "&ndash;"
          : absl::StrCat("<img alt=\"", Escape(o.file),
                         "\" src=\"data:image/png;base64,",
                         absl::Base64Escape(o.thumbnail_png), "\">");
  std::string status = Escape(OutcomeStatusName(o));
  if (!o.status.ok())
    absl::StrAppend(&status, "<br>", Escape(o.status.message()));
  return absl::StrCat(
      "<tr class=\"", o.status.ok() ? "ok" : "failed", "\">",
      Cell("file", Escape(o.file)), Cell("picture", picture),
      Cell("status", status), Cell("", absl::StrCat(o.vertices)),
      Cell("", absl::StrCat(o.faces)), Cell("", absl::StrCat(o.feature_edges)),
      Cell("", absl::StrCat(o.feature_vertices)),
      Cell("", absl::StrCat(o.curves)), Cell("", absl::StrCat(o.patches)),
      Cell("intake",
           o.status.ok() ? Escape(IntakeFindings(o.intake)) : "&ndash;"),
      Cell("", absl::StrCat(o.attempts)),
      Cell("", absl::StrFormat("%.2f", o.seconds)), "</tr>\n");
}

std::string TotalsRow(const std::vector<FileOutcome>& outcomes) {
  const BatchTotals t = SumOutcomes(outcomes);
  return absl::StrCat(
      "<tr>", Cell("file", absl::StrCat("Total: ", t.files, " files")),
      Cell("", ""),
      Cell("status",
           absl::StrCat(t.files_ok, " OK, ", t.files - t.files_ok, " failed")),
      Cell("", absl::StrCat(t.vertices)), Cell("", absl::StrCat(t.faces)),
      Cell("", absl::StrCat(t.feature_edges)),
      Cell("", absl::StrCat(t.feature_vertices)),
      Cell("", absl::StrCat(t.curves)), Cell("", absl::StrCat(t.patches)),
      Cell("", ""), Cell("", absl::StrCat(t.attempts)),
      Cell("", absl::StrFormat("%.2f", t.seconds)), "</tr>\n");
}

}  // namespace

std::string IntakeFindings(const IntakeReport& r) {
  std::vector<std::string> found;
  auto note = [&found](int64_t count, const char* what) {
    if (count > 0) found.push_back(absl::StrCat(count, " ", what));
  };
  note(r.unreferenced_vertices, "unreferenced vertices");
  note(r.repeated_index_faces, "repeated-index faces");
  note(r.zero_area_faces, "zero-area faces");
  note(r.duplicate_faces, "duplicate faces");
  note(r.flipped_faces, "flipped faces");
  note(r.non_orientable_components, "non-orientable components");
  note(r.non_manifold_edges, "non-manifold edges");
  note(r.non_manifold_vertices, "non-manifold vertices");
  note(r.boundary_edges, "boundary edges");
  if (r.components > 1) note(r.components, "components");
  return found.empty() ? "clean" : absl::StrJoin(found, ", ");
}

std::string BatchReportHtml(const std::vector<FileOutcome>& outcomes) {
  std::string html = absl::StrCat(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<title>Ridgeline batch report</title>\n<style>",
      kStyle,
      "</style>\n</head>\n<body>\n<h1>Ridgeline batch report</h1>\n"
      "<table id=\"results\">\n<thead><tr><th class=\"left\">file</th>"
      "<th>picture</th><th "
      "class=\"left\">status</th><th>vertices</th><th>faces</th><th>feature "
      "edges</th>"
      "<th>corners</th><th>curves</th><th>patches</th><th "
      "class=\"left\">intake</th>"
      "<th>attempts</th><th>seconds</th></tr></thead>\n<tbody>\n");
  for (const FileOutcome& o : outcomes) absl::StrAppend(&html, Row(o));
  absl::StrAppend(&html, "</tbody>\n<tfoot>\n", TotalsRow(outcomes),
                  "</tfoot>\n</table>\n</body>\n</html>\n");
  return html;
}

}  // namespace ridgeline

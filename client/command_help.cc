#include "client/command_help.h"

#include <vector>

#include "absl/strings/str_cat.h"
#include "client/cli_args.h"
#include "core/detect_options.h"

namespace ridgeline {
namespace {

constexpr char kUsage[] =
    "Ridgeline feature detection client.\n"
    "  ridgeline detect --server HOST:PORT [options] FILES...\n"
    "  ridgeline detect --local MESH -o OUT.json\n"
    "  ridgeline health --server HOST:PORT\n"
    "  ridgeline match A B [--local | --server HOST:PORT] -o OUT.json\n"
    "  ridgeline render MESH [--result R.json] -o OUT.png|OUT.svg "
    "[--views iso,top,front,side]\n"
    "  ridgeline help [COMMAND]    (or COMMAND --help)\n"
    "  ridgeline --version\n"
    "Inputs: .obj .off .ply .stl .drc, or - (stdin) with --input_format.\n"
    "Exit codes: 0 success, 1 a mesh or the server failed, 2 usage error,\n"
    "3 results could not be written.";

const std::vector<std::string>& DetectionFlags() {
  static const auto* flags = new std::vector<std::string>{
      "face_angle_upper_deg",   "face_angle_lower_deg",   "face_angle_ratio",
      "angle_defect_upper_deg", "angle_defect_lower_deg", "angle_defect_ratio",
      "edge_angle_upper_deg",   "edge_angle_lower_deg",   "edge_angle_ratio",
      "short_length_edges",     "adaptive_rules",         "rules_off"};
  return *flags;
}

const std::vector<std::string>& ConnectionFlags() {
  static const auto* flags = new std::vector<std::string>{
      "server", "tls", "ca", "cert", "key", "token_file", "deadline"};
  return *flags;
}

// The names --rules_off takes, as a help paragraph.
std::string RuleNames() {
  std::string out = "\nRules --rules_off takes (docs/DETECTOR.md):\n ";
  size_t column = 1;
  for (const DetectOptions::NamedRule& r : DetectOptions::RuleFields()) {
    const size_t width = std::string(r.name).size() + 1;
    if (column + width > 78) {
      absl::StrAppend(&out, "\n ");
      column = 1;
    }
    absl::StrAppend(&out, " ", r.name);
    column += width;
  }
  return out + "\n";
}

}  // namespace

const char* CliUsage() { return kUsage; }

absl::StatusOr<std::string> CommandHelp(const std::string& command) {
  std::string usage;
  std::vector<std::string> flags;
  if (command == "detect") {
    usage =
        "ridgeline detect --server HOST:PORT [flags] FILES...\n"
        "ridgeline detect --local [flags] FILES...\n"
        "Detects the features of each mesh and writes <out_dir>/<stem>.json\n"
        "(or -o for one input); see client/JSON_SCHEMA.md.";
    flags = {
        "local",        "o",         "out_dir", "jobs",    "retries",
        "input_format", "export",    "summary", "report",  "quantization_bits",
        "encoding",     "chunk_kib", "timings", "progress"};
  } else if (command == "match") {
    usage =
        "ridgeline match A B [--local | --server HOST:PORT] [-o OUT.json]\n"
        "Detects both meshes' features and matches them.";
    flags = {"local",
             "o",
             "corner_tolerance_rel",
             "curve_tolerance_rel",
             "scale_b",
             "quantization_bits",
             "encoding",
             "chunk_kib",
             "timings"};
  } else if (command == "render") {
    usage =
        "ridgeline render MESH [--result R.json] -o OUT.png|OUT.svg "
        "[--views iso,top,front,side]\n"
        "Draws the shaded mesh tinted by patch, each curve in its own colour\n"
        "and the corners marked by kind, with a legend.";
    return FormatCommandHelp(usage, {"o", "result", "views", "size"});
  } else if (command == "health") {
    usage = "ridgeline health --server HOST:PORT [--service NAME]";
    flags = ConnectionFlags();
    flags.push_back("service");
    return FormatCommandHelp(usage, flags);
  } else if (command.empty() || command == "help") {
    return absl::StrCat(kUsage, "\n");
  } else {
    return absl::NotFoundError(
        absl::StrCat("no help for unknown command \"", command, "\""));
  }
  flags.insert(flags.end(), ConnectionFlags().begin(), ConnectionFlags().end());
  flags.insert(flags.end(), DetectionFlags().begin(), DetectionFlags().end());
  return FormatCommandHelp(usage, flags) + RuleNames();
}

}  // namespace ridgeline

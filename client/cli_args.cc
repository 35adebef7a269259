#include "client/cli_args.h"

#include "absl/flags/commandlineflag.h"
#include "absl/flags/reflection.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"

namespace ridgeline {
namespace {

std::string Normalized(absl::string_view name) {
  std::string out(name);
  for (char& c : out) {
    if (c == '-') c = '_';
  }
  return out;
}

// Applies one flag argument (without its dashes); may consume argv[*i + 1].
absl::Status ApplyFlag(absl::string_view arg, int argc, char** argv, int* i,
                       CliArgs* out) {
  const size_t eq = arg.find('=');
  const std::string name = Normalized(arg.substr(0, eq));
  if (name == "help" || name == "h" || name == "helpfull") {
    out->help = true;
    return absl::OkStatus();
  }
  if (name == "version") {
    out->version = true;
    return absl::OkStatus();
  }
  absl::CommandLineFlag* flag = absl::FindCommandLineFlag(name);
  std::string value;
  if (flag == nullptr && absl::StartsWith(name, "no") &&
      eq == absl::string_view::npos) {
    flag = absl::FindCommandLineFlag(name.substr(2));
    if (flag == nullptr || !flag->IsOfType<bool>()) flag = nullptr;
    value = "false";
  } else if (flag != nullptr && eq != absl::string_view::npos) {
    value = std::string(arg.substr(eq + 1));
  } else if (flag != nullptr && flag->IsOfType<bool>()) {
    value = "true";
  } else if (flag != nullptr) {
    if (*i + 1 >= argc) {
      return absl::InvalidArgumentError(
          absl::StrCat("--", name, " needs a value"));
    }
    value = argv[++*i];
  }
  if (flag == nullptr) {
    return absl::InvalidArgumentError(
        absl::StrCat("unknown flag --", name, " (see ridgeline --help)"));
  }
  std::string error;
  if (!flag->ParseFrom(value, &error)) {
    return absl::InvalidArgumentError(
        absl::StrCat("--", name, "=", value, ": ", error));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<CliArgs> ParseCliArgs(int argc, char** argv) {
  CliArgs out;
  bool flags_done = false;
  for (int i = 1; i < argc; ++i) {
    const absl::string_view arg = argv[i];
    if (flags_done || arg == "-" || !absl::StartsWith(arg, "-")) {
      out.positional.emplace_back(arg);
      continue;
    }
    if (arg == "--") {
      flags_done = true;
      continue;
    }
    const absl::string_view body =
        arg.substr(absl::StartsWith(arg, "--") ? 2 : 1);
    absl::Status applied = ApplyFlag(body, argc, argv, &i, &out);
    if (!applied.ok()) return applied;
  }
  return out;
}

std::string FormatCommandHelp(const std::string& usage,
                              const std::vector<std::string>& flags) {
  std::string out = usage + "\n\nFlags ('-' and '_' alike in names):\n";
  for (const std::string& name : flags) {
    const absl::CommandLineFlag* flag = absl::FindCommandLineFlag(name);
    if (flag == nullptr) continue;
    std::string line = absl::StrCat("  --", name);
    if (!flag->IsOfType<bool>()) absl::StrAppend(&line, "=VALUE");
    const std::string def = flag->DefaultValue();
    if (!def.empty()) absl::StrAppend(&line, "  (default ", def, ")");
    absl::StrAppend(&out, line, "\n");
    std::string text = "      ";
    for (absl::string_view word :
         absl::StrSplit(flag->Help(), ' ', absl::SkipEmpty())) {
      if (text.size() + word.size() > 78 && text.size() > 6) {
        absl::StrAppend(&out, text, "\n");
        text = "      ";
      }
      absl::StrAppend(&text, text.size() > 6 ? " " : "", word);
    }
    absl::StrAppend(&out, text, "\n");
  }
  return out;
}

}  // namespace ridgeline

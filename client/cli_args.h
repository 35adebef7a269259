#ifndef RIDGELINE_CLIENT_CLI_ARGS_H_
#define RIDGELINE_CLIENT_CLI_ARGS_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace ridgeline {

// The command line after flags were applied to their absl flags.
struct CliArgs {
  std::vector<std::string> positional;  // Command first, then operands.
  bool help = false;                    // --help, -h or --helpfull anywhere.
  bool version = false;                 // --version anywhere.
};

// Applies every flag in argv[1..] to the registered absl flags; what is
// not a flag is positional ("-" alone is positional: standard input; "--"
// ends the flags). Flags: --name=value or --name value, one or two
// leading dashes, '-' and '_' alike in names; a bool flag alone is true
// (it never takes the next argument), --noname is false.
// InvalidArgument naming the problem for an unknown flag, a missing value
// or a value the flag's type rejects: the CLI exits 2 on it.
absl::StatusOr<CliArgs> ParseCliArgs(int argc, char** argv);

// A subcommand's help: its usage lines, then each of `flags` with its
// default and help text, wrapped at 80 columns.
std::string FormatCommandHelp(const std::string& usage,
                              const std::vector<std::string>& flags);

}  // namespace ridgeline

#endif  // RIDGELINE_CLIENT_CLI_ARGS_H_

#ifndef RIDGELINE_CLIENT_COMMAND_HELP_H_
#define RIDGELINE_CLIENT_COMMAND_HELP_H_

#include <string>

#include "absl/status/statusor.h"

namespace ridgeline {

// The CLI's overview: its commands, inputs and exit codes.
const char* CliUsage();

// `ridgeline help COMMAND`: the command's usage, then each of its flags
// with its default and help text as the flag itself registers them (the
// flags live in client/main.cc); for detect and match also the names
// --rules_off takes, from DetectOptions::RuleFields(). "" and "help" give
// CliUsage(). NotFound naming the command if there is no such command.
absl::StatusOr<std::string> CommandHelp(const std::string& command);

}  // namespace ridgeline

#endif  // RIDGELINE_CLIENT_COMMAND_HELP_H_

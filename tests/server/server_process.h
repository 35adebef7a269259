#ifndef RIDGELINE_TESTS_SERVER_SERVER_PROCESS_H_
#define RIDGELINE_TESTS_SERVER_SERVER_PROCESS_H_

#include <sys/types.h>

#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace ridgeline {

// A real ridgeline-server process on 127.0.0.1 with an OS-chosen port
// (--port=0 --port_file), its stderr captured to a file. The destructor
// SIGKILLs it if still running.
class ServerProcess {
 public:
  // Starts the server with `extra_flags` and `environment` ("NAME=value"
  // entries added to this process's environment) and waits (up to 30 s)
  // until it listens.
  static absl::StatusOr<ServerProcess> Start(
      const std::vector<std::string>& extra_flags = {},
      const std::vector<std::string>& environment = {});

  ServerProcess(ServerProcess&& other) noexcept;
  ServerProcess& operator=(ServerProcess&&) = delete;
  ~ServerProcess();

  int port() const { return port_; }
  std::string target() const { return "127.0.0.1:" + std::to_string(port_); }
  pid_t pid() const { return pid_; }

  // Sends SIGTERM and waits up to `timeout_seconds`; the exit code, or -1 if
  // it was killed by a signal or had to be killed.
  int Terminate(double timeout_seconds = 30);
  void SendSignal(int signal_number);
  // Waits up to `timeout_seconds` for the process to exit (then kills it);
  // its exit code, or -1 as for Terminate.
  int WaitForExit(double timeout_seconds);

  // What the server wrote to stderr so far.
  std::string Log() const;

 private:
  ServerProcess() = default;

  pid_t pid_ = -1;
  int port_ = 0;
  std::string dir_;
};

// ridgeline-server and ridgeline in the build tree.
std::string ServerBinary();
std::string ClientBinary();

// A fresh directory under the test's temp dir.
std::string MakeTempDir(const std::string& prefix);

// Runs `argv` to completion, returning its exit code and its stdout in
// `out` (stderr is appended to `err` if non-null).
int RunProcess(const std::vector<std::string>& argv, std::string* out,
               std::string* err = nullptr);

}  // namespace ridgeline

#endif  // RIDGELINE_TESTS_SERVER_SERVER_PROCESS_H_

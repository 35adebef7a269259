#include "tests/server/server_process.h"

#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "gtest/gtest.h"

namespace ridgeline {
namespace {

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<char*> Argv(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args)
    argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  return argv;
}

}  // namespace

std::string ServerBinary() {
  return std::string(RIDGELINE_BINARY_DIR) + "/server/ridgeline-server";
}
std::string ClientBinary() {
  return std::string(RIDGELINE_BINARY_DIR) + "/client/ridgeline";
}

std::string MakeTempDir(const std::string& prefix) {
  std::string pattern = ::testing::TempDir() + "/" + prefix + "XXXXXX";
  char* made = mkdtemp(pattern.data());
  return made == nullptr ? ::testing::TempDir() : std::string(made);
}

absl::StatusOr<ServerProcess> ServerProcess::Start(
    const std::vector<std::string>& extra_flags,
    const std::vector<std::string>& environment) {
  ServerProcess server;
  server.dir_ = MakeTempDir("ridgeline_server_");
  const std::string port_file = server.dir_ + "/port";
  const std::string log_file = server.dir_ + "/stderr.log";
  std::vector<std::string> args = {ServerBinary(), "--address=127.0.0.1",
                                   "--port=0", "--port_file=" + port_file};
  args.insert(args.end(), extra_flags.begin(), extra_flags.end());
  const pid_t pid = fork();
  if (pid < 0) return absl::InternalError("fork failed");
  if (pid == 0) {
    const int fd = open(log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) dup2(fd, STDERR_FILENO);
    for (const std::string& variable : environment) {
      putenv(const_cast<char*>(variable.c_str()));  // Lives until exec.
    }
    std::vector<char*> argv = Argv(args);
    execv(argv[0], argv.data());
    _exit(127);
  }
  server.pid_ = pid;
  const auto give_up =
      std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < give_up) {
    int port = 0;
    if (absl::SimpleAtoi(absl::StripAsciiWhitespace(ReadAll(port_file)),
                         &port) &&
        port > 0) {
      server.port_ = port;
      return server;
    }
    int status;
    if (waitpid(pid, &status, WNOHANG) == pid) {
      server.pid_ = -1;
      return absl::InternalError(
          absl::StrCat("the server exited early (",
                       WIFSIGNALED(status)
                           ? absl::StrCat("killed by signal ", WTERMSIG(status))
                           : absl::StrCat("exit code ", WEXITSTATUS(status)),
                       "): ", ReadAll(log_file)));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return absl::DeadlineExceededError("the server did not write its port file");
}

ServerProcess::ServerProcess(ServerProcess&& other) noexcept
    : pid_(other.pid_), port_(other.port_), dir_(std::move(other.dir_)) {
  other.pid_ = -1;
}

ServerProcess::~ServerProcess() {
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
}

int ServerProcess::Terminate(double timeout_seconds) {
  SendSignal(SIGTERM);
  return WaitForExit(timeout_seconds);
}

void ServerProcess::SendSignal(int signal_number) {
  if (pid_ > 0) kill(pid_, signal_number);
}

int ServerProcess::WaitForExit(double timeout_seconds) {
  if (pid_ <= 0) return -1;
  const auto give_up =
      std::chrono::steady_clock::now() +
      std::chrono::milliseconds(static_cast<int64_t>(timeout_seconds * 1000));
  int status = 0;
  while (std::chrono::steady_clock::now() < give_up) {
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid_, SIGKILL);
  waitpid(pid_, nullptr, 0);
  pid_ = -1;
  return -1;
}

std::string ServerProcess::Log() const { return ReadAll(dir_ + "/stderr.log"); }

int RunProcess(const std::vector<std::string>& args, std::string* out,
               std::string* err) {
  const std::string dir = MakeTempDir("ridgeline_run_");
  const std::string out_file = dir + "/stdout";
  const std::string err_file = dir + "/stderr";
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    const int o = open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (o >= 0) dup2(o, STDOUT_FILENO);
    if (e >= 0) dup2(e, STDERR_FILENO);
    std::vector<char*> argv = Argv(args);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (out != nullptr) *out = ReadAll(out_file);
  if (err != nullptr) *err += ReadAll(err_file);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace ridgeline

#include "server/isolated_decode.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstring>
#include <optional>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "core/status_macros.h"
#include "proto/draco_reply.h"

extern char** environ;

namespace ridgeline {
namespace {

// Closes the descriptor when it goes.
class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() { Reset(); }
  int get() const { return fd_; }
  void Reset() {
    if (fd_ >= 0) close(fd_);
    fd_ = -1;
  }
  int Release() { return std::exchange(fd_, -1); }

 private:
  int fd_ = -1;
};

// A spawned child: killed and reaped when it goes, unless Wait() reaped it.
class Child {
 public:
  explicit Child(pid_t pid) : pid_(pid) {}
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  ~Child() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      int status = 0;
      while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
      }
    }
  }
  // The wait status once the child has exited, or -1 if it is still
  // running at `give_up` (it is then left to the destructor).
  int Wait(absl::Time give_up) {
    while (true) {
      int status = 0;
      const pid_t done = waitpid(pid_, &status, WNOHANG);
      if (done == pid_) {
        pid_ = -1;
        return status;
      }
      if (done < 0 && errno != EINTR) return -1;
      if (absl::Now() >= give_up) return -1;
      absl::SleepFor(absl::Microseconds(200));
    }
  }

 private:
  pid_t pid_;
};

absl::Status SpawnError(const std::string& path, int error) {
  return absl::InternalError(absl::StrCat("cannot start the Draco decoder ",
                                          path, ": ", std::strerror(error)));
}

// Starts `path` with `stdin_fd` and `stdout_fd` as its stdin and stdout,
// every signal at its default and none blocked (the server blocks some in
// its threads).
absl::StatusOr<pid_t> Spawn(const std::string& path, int stdin_fd,
                            int stdout_fd) {
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attr;
  posix_spawn_file_actions_init(&actions);
  posix_spawnattr_init(&attr);
  posix_spawn_file_actions_adddup2(&actions, stdin_fd, STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, stdout_fd, STDOUT_FILENO);
  sigset_t none, all;
  sigemptyset(&none);
  sigfillset(&all);
  sigdelset(&all, SIGKILL);
  sigdelset(&all, SIGSTOP);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &all);
  posix_spawnattr_setflags(&attr,
                           POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  char* argv[] = {const_cast<char*>(path.c_str()), nullptr};
  pid_t pid = -1;
  const int error =
      posix_spawn(&pid, path.c_str(), &actions, &attr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (error != 0) return SpawnError(path, error);
  return pid;
}

// Why the exchange ended early, if it did.
absl::Status StopStatus(const IsolatedDecodeOptions& options,
                        absl::Time give_up) {
  if (options.stop != nullptr) {
    absl::Status stopped = options.stop->Check();
    if (!stopped.ok()) {
      return absl::Status(
          stopped.code(),
          absl::StrCat(stopped.message(), " (while decoding the mesh)"));
    }
  }
  if (absl::Now() >= give_up) {
    return absl::DeadlineExceededError(absl::StrCat(
        "decoding the mesh took over ",
        absl::FormatDuration(options.time_limit), "; the decoder was killed"));
  }
  return absl::OkStatus();
}

// ResourceExhausted, naming the cap and its flag, when the counts at the
// start of a reply declare a mesh over the caps: the rest is not worth
// reading.
absl::Status CheckCounts(const DracoReplyCounts& counts,
                         const IsolatedDecodeOptions& options) {
  if (counts.vertices > static_cast<uint64_t>(options.max_vertices)) {
    return absl::ResourceExhaustedError(
        absl::StrCat("the mesh has ", counts.vertices,
                     " vertices; this server accepts at most ",
                     options.max_vertices, " (--max_vertices)"));
  }
  if (counts.faces > static_cast<uint64_t>(options.max_faces)) {
    return absl::ResourceExhaustedError(absl::StrCat(
        "the mesh has ", counts.faces, " faces; this server accepts at most ",
        options.max_faces, " (--max_faces)"));
  }
  return absl::OkStatus();
}

// Reads what `from_child` has into the end of `reply`, straight into
// place (a 1M-face reply is 24 MiB); true at the end of the reply. Past
// `max_reply` bytes, or over the caps, an error.
absl::StatusOr<bool> ReadSome(int from_child, int64_t max_reply,
                              const IsolatedDecodeOptions& options,
                              std::string* reply) {
  constexpr int64_t kReadBytes = int64_t{1} << 20;
  const size_t used = reply->size();
  const bool had_counts = PeekDracoReplyCounts(*reply).has_value();
  reply->resize(used +
                static_cast<size_t>(std::min(
                    kReadBytes, max_reply + 1 - static_cast<int64_t>(used))));
  const ssize_t got =
      read(from_child, reply->data() + used, reply->size() - used);
  reply->resize(used + static_cast<size_t>(std::max<ssize_t>(got, 0)));
  if (got == 0) return true;
  // EAGAIN: nothing yet. Another error: the reply so far is judged as is.
  if (got < 0) return errno != EAGAIN && errno != EINTR;
  if (static_cast<int64_t>(reply->size()) > max_reply) {
    return absl::InvalidArgumentError(
        absl::StrCat("malformed decoder reply: longer than the ", max_reply,
                     " bytes a mesh within the caps needs"));
  }
  // The counts are checked once, when the reply first holds them.
  if (had_counts) return false;
  const std::optional<DracoReplyCounts> counts = PeekDracoReplyCounts(*reply);
  if (counts.has_value()) {
    RIDGELINE_RETURN_IF_ERROR(CheckCounts(*counts, options));
    // Within the caps, so bounded by max_reply: one allocation, no regrowth.
    reply->reserve(std::min<uint64_t>(
        max_reply, 32 + 24 * counts->vertices + 12 * counts->faces));
  }
  return false;
}

// Writes `input` to `to_child` and reads `from_child` to its end, both
// non-blocking under one poll, so a child that answers before it has read
// everything cannot deadlock us. Stops at `max_reply` bytes, or when
// StopStatus says so.
absl::Status Exchange(absl::string_view input, int to_child, int from_child,
                      int64_t max_reply, const IsolatedDecodeOptions& options,
                      absl::Time give_up, std::string* reply) {
  Fd input_end(to_child);
  size_t written = 0;
  while (true) {
    if (absl::Status s = StopStatus(options, give_up); !s.ok()) return s;
    pollfd fds[2] = {{from_child, POLLIN, 0}, {input_end.get(), POLLOUT, 0}};
    const int n = poll(fds, input_end.get() >= 0 ? 2 : 1, 20);
    if (n < 0 && errno != EINTR) return SpawnError("(poll)", errno);
    if (input_end.get() >= 0 && fds[1].revents != 0) {
      const ssize_t sent = send(input_end.get(), input.data() + written,
                                input.size() - written, MSG_NOSIGNAL);
      if (sent > 0) written += static_cast<size_t>(sent);
      // All sent (EOF for the child), or it stopped reading: done writing.
      if (written == input.size() ||
          (sent < 0 && errno != EAGAIN && errno != EINTR)) {
        input_end.Reset();
      }
    }
    if (fds[0].revents == 0) continue;
    RIDGELINE_ASSIGN_OR_RETURN(const bool done,
                               ReadSome(from_child, max_reply, options, reply));
    if (done) return absl::OkStatus();
  }
}

absl::Status ExitStatusError(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* name = strsignal(sig);
    return absl::InvalidArgumentError(absl::StrCat(
        "malformed Draco mesh: the decoder ",
        sig == SIGXCPU ? "ran out of CPU time" : "crashed", " on it (signal ",
        sig, name != nullptr ? absl::StrCat(", ", name) : "", ")"));
  }
  return absl::InvalidArgumentError(
      absl::StrCat("malformed Draco mesh: the decoder failed on it (exit "
                   "status ",
                   WEXITSTATUS(status), ")"));
}

}  // namespace

absl::StatusOr<MeshArrays> DecodeDracoMeshIsolated(
    absl::string_view buffer, const IsolatedDecodeOptions& options) {
  const absl::Time give_up = absl::Now() + options.time_limit;
  int input[2], output[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, input) != 0) {
    return SpawnError(options.decoder_path, errno);
  }
  Fd to_child(input[0]), child_stdin(input[1]);
  if (pipe2(output, O_CLOEXEC) != 0) {
    return SpawnError(options.decoder_path, errno);
  }
  Fd from_child(output[0]), child_stdout(output[1]);
  absl::StatusOr<pid_t> pid =
      Spawn(options.decoder_path, child_stdin.get(), child_stdout.get());
  if (!pid.ok()) return pid.status();
  Child child(*pid);
  child_stdin.Reset();
  child_stdout.Reset();
  fcntl(to_child.get(), F_SETFL, O_NONBLOCK);
  fcntl(from_child.get(), F_SETFL, O_NONBLOCK);
  // Fewer wake-ups for a big reply (the default pipe holds 64 KiB); the
  // system's cap may refuse, which costs only speed.
  fcntl(from_child.get(), F_SETPIPE_SZ, 1 << 20);
  std::string reply;
  absl::Status exchanged =
      Exchange(buffer, to_child.Release(), from_child.get(),
               MaxDracoReplyBytes(options.max_vertices, options.max_faces),
               options, give_up, &reply);
  if (!exchanged.ok()) return exchanged;  // `child` kills the decoder.
  // The child has closed its stdout; it exits at once unless it is not
  // ours any more. Ten seconds is plenty on a loaded machine.
  const int status =
      child.Wait(std::min(give_up, absl::Now() + absl::Seconds(10)));
  if (status < 0) {
    RIDGELINE_RETURN_IF_ERROR(StopStatus(options, give_up));
    return absl::InvalidArgumentError(
        "malformed decoder reply: the decoder did not exit after replying");
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return ExitStatusError(status);
  }
  return ParseDracoReply(reply, options.max_vertices, options.max_faces);
}

std::string DefaultDracoDecoderPath() {
  char self[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof(self) - 1);
  if (n <= 0) return "ridgeline-draco-decoder";
  std::string dir(self, static_cast<size_t>(n));
  dir.erase(dir.find_last_of('/') + 1);
  return dir + "ridgeline-draco-decoder";
}

absl::Status CheckDracoDecoder(const std::string& path) {
  struct stat info;
  if (stat(path.c_str(), &info) != 0 || !S_ISREG(info.st_mode) ||
      access(path.c_str(), X_OK) != 0) {
    return absl::FailedPreconditionError(
        absl::StrCat("the Draco decoder ", path,
                     " is not an executable file (see "
                     "--draco_decoder)"));
  }
  return absl::OkStatus();
}

}  // namespace ridgeline

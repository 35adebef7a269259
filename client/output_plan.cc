#include "client/output_plan.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>

#include "absl/strings/str_cat.h"

namespace ridgeline {

std::string InputStem(const std::string& path) {
  if (path == "-") return "stdin";
  const size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

std::string FolderOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

absl::StatusOr<std::vector<std::string>> PlanJsonPaths(
    const std::vector<std::string>& files, const std::string& out_file,
    const std::string& out_dir) {
  std::vector<std::string> paths;
  std::map<std::string, size_t> first_input;
  const std::string dir = out_dir.empty() ? "." : out_dir;
  for (size_t i = 0; i < files.size(); ++i) {
    paths.push_back(out_file.empty()
                        ? absl::StrCat(dir, "/", InputStem(files[i]), ".json")
                        : out_file);
    auto [it, added] = first_input.emplace(paths.back(), i);
    if (!added) {
      return absl::InvalidArgumentError(
          absl::StrCat(files[it->second], " and ", files[i],
                       " would both write ", paths.back(),
                       ": give inputs distinct file names, or run them "
                       "with different --out_dir"));
    }
  }
  return paths;
}

absl::Status PrepareOutputFolder(const std::string& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) {
    return absl::FailedPreconditionError(absl::StrCat(
        "cannot create output folder ", dir, ": ", error.message()));
  }
  const std::string probe =
      absl::StrCat(dir, "/.ridgeline-write-probe-", getpid());
  std::FILE* f = std::fopen(probe.c_str(), "wb");
  if (f == nullptr) {
    return absl::FailedPreconditionError(absl::StrCat(
        "cannot write in output folder ", dir, ": ", std::strerror(errno)));
  }
  std::fclose(f);
  std::remove(probe.c_str());
  return absl::OkStatus();
}

absl::Status WriteOutputFile(const std::string& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) {
    return absl::FailedPreconditionError(
        absl::StrCat("cannot write ", path, ": ", std::strerror(errno)));
  }
  const bool written =
      std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const int saved = errno;
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) {
    return absl::FailedPreconditionError(absl::StrCat(
        "cannot write ", path, ": ", std::strerror(written ? errno : saved)));
  }
  return absl::OkStatus();
}

}  // namespace ridgeline

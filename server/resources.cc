#include "server/resources.h"

#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"

namespace ridgeline {
namespace {

// v1 reports "no limit" as a page-rounded LONG_MAX; anything this large is
// no limit.
constexpr int64_t kUnlimitedMemory = int64_t{1} << 62;

std::optional<std::string> ReadSmallFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  return std::string(absl::StripAsciiWhitespace(text.str()));
}

std::optional<int64_t> ReadInt(const std::string& path) {
  std::optional<std::string> text = ReadSmallFile(path);
  int64_t value = 0;
  if (!text || !absl::SimpleAtoi(*text, &value)) return std::nullopt;
  return value;
}

// "/a/b" -> {"/a/b", "/a", ""}: the group, then each ancestor up to the root.
std::vector<std::string> GroupAndAncestors(absl::string_view path) {
  std::string p(absl::StripSuffix(path, "/"));
  std::vector<std::string> out;
  for (;;) {
    out.push_back(p);
    if (p.empty()) return out;
    p.resize(p.rfind('/'));
  }
}

void KeepTighter(std::optional<double>& cpus, double v) {
  if (v > 0 && (!cpus || v < *cpus)) cpus = v;
}
void KeepTighter(std::optional<int64_t>& bytes, int64_t v) {
  if (v > 0 && v < kUnlimitedMemory && (!bytes || v < *bytes)) bytes = v;
}

void ReadV2Group(const std::string& dir, CgroupLimits& limits) {
  if (std::optional<std::string> cpu = ReadSmallFile(dir + "/cpu.max")) {
    std::vector<std::string> parts = absl::StrSplit(*cpu, ' ');
    double quota = 0, period = 0;
    if (parts.size() == 2 && parts[0] != "max" &&
        absl::SimpleAtod(parts[0], &quota) &&
        absl::SimpleAtod(parts[1], &period) && period > 0) {
      KeepTighter(limits.cpus, quota / period);
    }
  }
  if (std::optional<int64_t> mem = ReadInt(dir + "/memory.max")) {
    KeepTighter(limits.memory_bytes, *mem);
  }
}

void ReadV1CpuGroup(const std::string& dir, CgroupLimits& limits) {
  std::optional<int64_t> quota = ReadInt(dir + "/cpu.cfs_quota_us");
  std::optional<int64_t> period = ReadInt(dir + "/cpu.cfs_period_us");
  if (quota && period && *quota > 0 && *period > 0) {
    KeepTighter(limits.cpus, static_cast<double>(*quota) / *period);
  }
}

void ReadV1MemoryGroup(const std::string& dir, CgroupLimits& limits) {
  if (std::optional<int64_t> mem = ReadInt(dir + "/memory.limit_in_bytes")) {
    KeepTighter(limits.memory_bytes, *mem);
  }
}

// One /proc/self/cgroup line, "hierarchy-id:controllers:path".
void ReadLine(const std::string& root, absl::string_view line,
              CgroupLimits& limits) {
  std::vector<absl::string_view> f =
      absl::StrSplit(line, absl::MaxSplits(':', 2));
  if (f.size() != 3) return;
  const std::vector<absl::string_view> controllers = absl::StrSplit(f[1], ',');
  const auto has = [&](absl::string_view c) {
    return std::find(controllers.begin(), controllers.end(), c) !=
           controllers.end();
  };
  for (const std::string& group : GroupAndAncestors(f[2])) {
    if (f[0] == "0" && f[1].empty()) {
      ReadV2Group(root + group, limits);
      continue;
    }
    // v1 mounts a controller at its name or its joint name (cpu,cpuacct).
    for (const std::string& mount :
         {std::string(f[1]), std::string("cpu"), std::string("memory")}) {
      if (has("cpu") && mount != "memory") {
        ReadV1CpuGroup(root + "/" + mount + group, limits);
      }
      if (has("memory") && mount != "cpu") {
        ReadV1MemoryGroup(root + "/" + mount + group, limits);
      }
    }
  }
}

}  // namespace

absl::StatusOr<int64_t> ParseByteSize(absl::string_view text) {
  struct Suffix {
    const char* name;
    double factor;
  };
  static constexpr Suffix kSuffixes[] = {
      {"Ki", 1024.0},       {"Mi", 1048576.0},
      {"Gi", 1073741824.0}, {"Ti", 1099511627776.0},
      {"k", 1e3},           {"K", 1e3},
      {"M", 1e6},           {"G", 1e9},
      {"T", 1e12}};
  absl::string_view number = absl::StripAsciiWhitespace(text);
  double factor = 1;
  for (const Suffix& s : kSuffixes) {
    if (absl::ConsumeSuffix(&number, s.name)) {
      factor = s.factor;
      break;
    }
  }
  double value = 0;
  if (!absl::SimpleAtod(number, &value) || !(value * factor >= 1) ||
      value * factor > 9e18) {
    return absl::InvalidArgumentError(absl::StrCat(
        "\"", text, "\" is not a size in bytes (e.g. 1073741824, 512Mi, 2Gi)"));
  }
  return static_cast<int64_t>(value * factor);
}

CgroupLimits ReadCgroupLimits(const std::string& root,
                              absl::string_view proc_self_cgroup) {
  CgroupLimits limits;
  for (absl::string_view line :
       absl::StrSplit(proc_self_cgroup, '\n', absl::SkipEmpty())) {
    ReadLine(root, line, limits);
  }
  return limits;
}

CgroupLimits ReadOwnCgroupLimits() {
  return ReadCgroupLimits("/sys/fs/cgroup",
                          ReadSmallFile("/proc/self/cgroup").value_or(""));
}

int UsableCpuCount() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0) {
    return std::max(1, CPU_COUNT(&set));
  }
  return std::max(1L, sysconf(_SC_NPROCESSORS_ONLN));
}

int64_t PhysicalMemoryBytes() {
  return static_cast<int64_t>(sysconf(_SC_PHYS_PAGES)) * sysconf(_SC_PAGESIZE);
}

int DefaultWorkerCount(const CgroupLimits& limits, int usable_cpus) {
  int workers = std::max(1, usable_cpus);
  if (limits.cpus) {
    workers = std::min(workers, static_cast<int>(std::floor(*limits.cpus)));
  }
  return std::max(1, workers);
}

int64_t DefaultMemoryBudget(const CgroupLimits& limits,
                            int64_t physical_bytes) {
  const int64_t total = limits.memory_bytes.value_or(physical_bytes);
  return total / 4 * 3;
}

}  // namespace ridgeline

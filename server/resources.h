#ifndef RIDGELINE_SERVER_RESOURCES_H_
#define RIDGELINE_SERVER_RESOURCES_H_

#include <cstdint>
#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace ridgeline {

// What the control group the process runs in (cgroup v2, or v1's cpu and
// memory controllers) lets it use: a container's CPU quota and memory limit,
// which the node's core count and RAM know nothing of.
struct CgroupLimits {
  std::optional<double> cpus;           // quota / period; unset: no quota.
  std::optional<int64_t> memory_bytes;  // Unset: no limit.
};

// Reads the limits under `root` (normally /sys/fs/cgroup) for the groups
// that `proc_self_cgroup` (the text of /proc/self/cgroup) names. Each group
// and its ancestors are read and the tightest limit wins, since a parent's
// limit binds its children. v2's cpu.max ("max 100000", "150000 100000")
// and memory.max ("max", bytes); v1's cpu.cfs_quota_us / cpu.cfs_period_us
// (-1: none) and memory.limit_in_bytes (a value near 2^63: none). Missing or
// unreadable files mean no limit, so this never fails. Cost: a few small
// file reads.
CgroupLimits ReadCgroupLimits(const std::string& root,
                              absl::string_view proc_self_cgroup);

// ReadCgroupLimits for this process.
CgroupLimits ReadOwnCgroupLimits();

// CPUs this process may run on (its affinity mask), at least 1.
int UsableCpuCount();

// The machine's physical memory, bytes.
int64_t PhysicalMemoryBytes();

// Workers when --workers is 0: the CPU quota rounded down (a CPU-bound
// detection gains nothing from a thread the quota would throttle), capped
// by `usable_cpus`, at least 1.
int DefaultWorkerCount(const CgroupLimits& limits, int usable_cpus);

// --memory_budget when unset: 3/4 of the cgroup limit, or of
// `physical_bytes` without one. The rest is left to gRPC, the allocator's
// slack and the process itself.
int64_t DefaultMemoryBudget(const CgroupLimits& limits, int64_t physical_bytes);

// "1073741824", "512Mi", "2Gi", "1.5G", "800M", "64k": bytes, with an
// optional binary (Ki, Mi, Gi, Ti) or decimal (k, M, G, T) suffix, as
// Kubernetes writes quantities. InvalidArgument for anything else or a
// value that is not positive.
absl::StatusOr<int64_t> ParseByteSize(absl::string_view text);

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_RESOURCES_H_

// Cgroup limits, read from fixture trees in tests/data/cgroup laid out as
// /sys/fs/cgroup is (v2 unified, v1 per controller), and the defaults the
// server derives from them.
#include "server/resources.h"

#include <fstream>
#include <sstream>
#include <string>

#include "gtest/gtest.h"

namespace ridgeline {
namespace {

CgroupLimits Fixture(const std::string& name) {
  const std::string dir =
      std::string(RIDGELINE_TEST_DATA_DIR) + "/cgroup/" + name;
  std::ifstream in(dir + "/proc_self_cgroup");
  std::stringstream text;
  text << in.rdbuf();
  return ReadCgroupLimits(dir + "/sys", text.str());
}

// The container's own cpu.max is "max"; its pod's 1.5 CPUs bind, not the
// node group's 4. Memory: the tighter of the container's 3 GiB and the
// node group's 2 GiB.
TEST(ResourcesTest, V2TakesTheTightestAncestor) {
  const CgroupLimits limits = Fixture("v2");
  ASSERT_TRUE(limits.cpus.has_value());
  EXPECT_DOUBLE_EQ(*limits.cpus, 1.5);
  ASSERT_TRUE(limits.memory_bytes.has_value());
  EXPECT_EQ(*limits.memory_bytes, int64_t{2} << 30);
  EXPECT_EQ(DefaultWorkerCount(limits, 8), 1);
  EXPECT_EQ(DefaultMemoryBudget(limits, int64_t{64} << 30), int64_t{3} << 29);
}

TEST(ResourcesTest, V2WithoutLimits) {
  const CgroupLimits limits = Fixture("v2-unlimited");
  EXPECT_FALSE(limits.cpus.has_value());
  EXPECT_FALSE(limits.memory_bytes.has_value());
  EXPECT_EQ(DefaultWorkerCount(limits, 6), 6);
  EXPECT_EQ(DefaultMemoryBudget(limits, 4000), 3000);
}

// v1: cpu,cpuacct joint mount with a 2.5-CPU quota; memory unlimited in
// the container but 1 GiB in its parent; the name=systemd and v2 lines
// contribute nothing.
TEST(ResourcesTest, V1ControllersAndParents) {
  const CgroupLimits limits = Fixture("v1");
  ASSERT_TRUE(limits.cpus.has_value());
  EXPECT_DOUBLE_EQ(*limits.cpus, 2.5);
  ASSERT_TRUE(limits.memory_bytes.has_value());
  EXPECT_EQ(*limits.memory_bytes, int64_t{1} << 30);
  EXPECT_EQ(DefaultWorkerCount(limits, 16), 2);
  EXPECT_EQ(DefaultWorkerCount(limits, 1), 1);  // Affinity binds too.
}

TEST(ResourcesTest, MissingFilesMeanNoLimit) {
  const CgroupLimits limits =
      ReadCgroupLimits("/nonexistent", "0::/a/b\n3:cpu:/x\n4:memory:/y\n");
  EXPECT_FALSE(limits.cpus.has_value());
  EXPECT_FALSE(limits.memory_bytes.has_value());
  EXPECT_EQ(DefaultWorkerCount(CgroupLimits{0.5, std::nullopt}, 4), 1);
}

TEST(ResourcesTest, ThisProcess) {
  EXPECT_GE(UsableCpuCount(), 1);
  EXPECT_GT(PhysicalMemoryBytes(), 0);
  const CgroupLimits own = ReadOwnCgroupLimits();
  EXPECT_GT(own.memory_bytes.value_or(1), 0);
}

TEST(ResourcesTest, ByteSizes) {
  EXPECT_EQ(*ParseByteSize("1073741824"), int64_t{1} << 30);
  EXPECT_EQ(*ParseByteSize("512Mi"), int64_t{512} << 20);
  EXPECT_EQ(*ParseByteSize("2Gi"), int64_t{2} << 30);
  EXPECT_EQ(*ParseByteSize("1.5G"), 1'500'000'000);
  EXPECT_EQ(*ParseByteSize("64k"), 64'000);
  for (const char* bad : {"", "Gi", "-1Gi", "0", "12 apples", "1e30"}) {
    EXPECT_FALSE(ParseByteSize(bad).ok()) << bad;
  }
}

}  // namespace
}  // namespace ridgeline

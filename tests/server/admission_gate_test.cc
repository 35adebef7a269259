#include "server/admission_gate.h"

#include <atomic>
#include <thread>
#include <vector>

#include "gtest/gtest.h"

namespace ridgeline {
namespace {

TEST(AdmissionGateTest, AdmitsUpToCapacity) {
  AdmissionGate gate(2);
  EXPECT_EQ(gate.capacity(), 2);
  EXPECT_TRUE(gate.TryEnter());
  EXPECT_TRUE(gate.TryEnter());
  EXPECT_FALSE(gate.TryEnter());
  EXPECT_EQ(gate.in_flight(), 2);
  gate.Leave();
  EXPECT_EQ(gate.in_flight(), 1);
  EXPECT_TRUE(gate.TryEnter());
  EXPECT_FALSE(gate.TryEnter());
}

TEST(AdmissionGateTest, ZeroCapacityRefusesEveryone) {
  AdmissionGate gate(0);
  EXPECT_FALSE(gate.TryEnter());
  EXPECT_EQ(gate.in_flight(), 0);
}

TEST(AdmissionSlotTest, ReleasesOnceHoweverOftenAsked) {
  AdmissionGate gate(1);
  AdmissionSlot slot;
  ASSERT_TRUE(slot.TryHold(gate));
  EXPECT_EQ(gate.in_flight(), 1);
  slot.Release();
  slot.Release();
  EXPECT_EQ(gate.in_flight(), 0);
}

TEST(AdmissionSlotTest, RefusedSlotHoldsNothing) {
  AdmissionGate gate(1);
  ASSERT_TRUE(gate.TryEnter());
  {
    AdmissionSlot slot;
    EXPECT_FALSE(slot.TryHold(gate));
    slot.Release();  // Must not give back the place it never had.
  }
  EXPECT_EQ(gate.in_flight(), 1);
}

TEST(AdmissionSlotTest, DestructorReleases) {
  AdmissionGate gate(1);
  {
    AdmissionSlot slot;
    ASSERT_TRUE(slot.TryHold(gate));
  }
  EXPECT_EQ(gate.in_flight(), 0);
}

// A reactor may release from its worker and from OnDone at once: the place
// comes back exactly once.
TEST(AdmissionSlotTest, ConcurrentReleasesGiveBackOnePlace) {
  AdmissionGate gate(64);
  for (int round = 0; round < 200; ++round) {
    AdmissionSlot slot;
    ASSERT_TRUE(slot.TryHold(gate));
    std::thread other([&] { slot.Release(); });
    slot.Release();
    other.join();
    ASSERT_EQ(gate.in_flight(), 0) << "round " << round;
  }
}

// Many callers racing for few places: never more in flight than capacity,
// and every place is back at the end.
TEST(AdmissionGateTest, NeverOverCapacityUnderContention) {
  constexpr int kCapacity = 3;
  AdmissionGate gate(kCapacity);
  std::atomic<int> worst{0};
  std::atomic<int> admitted{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 2000; ++i) {
        AdmissionSlot slot;
        if (!slot.TryHold(gate)) continue;
        ++admitted;
        int seen = gate.in_flight();
        int old = worst.load();
        while (seen > old && !worst.compare_exchange_weak(old, seen)) {
        }
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_LE(worst.load(), kCapacity);
  EXPECT_GT(admitted.load(), 0);
  EXPECT_EQ(gate.in_flight(), 0);
}

}  // namespace
}  // namespace ridgeline

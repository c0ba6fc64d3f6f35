// server/admission.h: slots, the bounded queue, close and idle.
#include "server/admission.h"

#include <gtest/gtest.h>

#include <future>
#include <thread>

namespace sketchlift::server {
namespace {

using namespace std::chrono_literals;

TEST(AdmissionTest, SlotsAreBoundedAndFreedOnDestruction) {
  Admission gate(2, 0);
  auto a = gate.enter(0ms);
  auto b = gate.enter(0ms);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(gate.running(), 2u);
  EXPECT_FALSE(gate.enter(0ms));  // no queue: refused at once
  a.reset();
  EXPECT_EQ(gate.running(), 1u);
  EXPECT_TRUE(gate.enter(0ms));
}

TEST(AdmissionTest, QueuedCallerGetsTheFreedSlotAndAFullQueueRefuses) {
  Admission gate(1, 1);
  auto first = gate.enter(0ms);
  ASSERT_TRUE(first);
  auto waiter = std::async(std::launch::async, [&] { return gate.enter(10s).has_value(); });
  while (gate.waiting() != 1) std::this_thread::sleep_for(1ms);
  EXPECT_FALSE(gate.enter(10s));  // queue of one is full
  first.reset();
  EXPECT_TRUE(waiter.get());
  EXPECT_EQ(gate.waiting(), 0u);
}

TEST(AdmissionTest, WaitRunsOut) {
  Admission gate(1, 4);
  auto first = gate.enter(0ms);
  EXPECT_FALSE(gate.enter(20ms));
  EXPECT_EQ(gate.waiting(), 0u);
}

TEST(AdmissionTest, CloseRefusesNewButKeepsRunningAndWaitIdleSeesTheEnd) {
  Admission gate(1, 1);
  auto first = gate.enter(0ms);
  gate.close();
  EXPECT_FALSE(gate.enter(0ms));
  EXPECT_FALSE(gate.wait_idle(10ms));
  auto done = std::async(std::launch::async, [&] { return gate.wait_idle(10s); });
  first.reset();
  EXPECT_TRUE(done.get());
}

}  // namespace
}  // namespace sketchlift::server

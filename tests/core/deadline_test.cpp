#include "core/deadline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

namespace sketchlift {

TEST(Deadline, NeverExpiresWithoutLimit) {
  const Deadline d;
  EXPECT_FALSE(d.expired());
  EXPECT_NO_THROW(d.check());
  EXPECT_TRUE(std::isinf(d.remaining_seconds()));
}

TEST(Deadline, ExpiresAfterItsTime) {
  const Deadline d(0.01);
  EXPECT_GT(d.remaining_seconds(), 0.0);
  // Sanitizer builds stretch deadlines by SKETCHLIFT_TIME_SCALE (core/deadline.cpp).
#ifdef SKETCHLIFT_TIME_SCALE
  std::this_thread::sleep_for(std::chrono::milliseconds(20 * SKETCHLIFT_TIME_SCALE));
#else
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
#endif
  EXPECT_TRUE(d.expired());
  EXPECT_THROW(d.check("matching"), DeadlineExceeded);
}

TEST(Deadline, CancelFlagStopsAtOnce) {
  std::atomic<bool> cancel{false};
  const Deadline d(1000, &cancel);
  EXPECT_NO_THROW(d.check());
  cancel = true;
  EXPECT_THROW(d.check(), DeadlineExceeded);
}

}  // namespace sketchlift

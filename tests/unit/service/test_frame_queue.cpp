// FrameQueue: bounded, drops the oldest under overload, drains after close.
#include <gtest/gtest.h>

#include "lanegeo/service/frame_queue.hpp"

namespace {

using lanegeo::service::FrameQueue;
using lanegeo::service::QueuedFrame;

QueuedFrame frameAt(double stamp) {
  QueuedFrame f;
  f.frame.stamp = stamp;
  return f;
}

TEST(FrameQueue, DropsTheOldestWhenFullAndCountsIt) {
  FrameQueue q(3);
  EXPECT_FALSE(q.push(frameAt(1)));
  EXPECT_FALSE(q.push(frameAt(2)));
  EXPECT_FALSE(q.push(frameAt(3)));
  EXPECT_TRUE(q.push(frameAt(4)));  // 1 goes
  EXPECT_EQ(q.dropped(), 1U);
  EXPECT_EQ(q.size(), 3U);
  EXPECT_EQ(q.pop(std::chrono::milliseconds(0))->frame.stamp, 2.0);
}

TEST(FrameQueue, PopTimesOutWhenEmptyAndDrainsAfterClose) {
  FrameQueue q(2);
  EXPECT_FALSE(q.pop(std::chrono::milliseconds(5)).has_value());
  q.push(frameAt(7));
  q.close();
  EXPECT_EQ(q.pop(std::chrono::milliseconds(1000))->frame.stamp, 7.0);
  EXPECT_FALSE(q.pop(std::chrono::milliseconds(1000)).has_value());  // closed: no wait
}

}  // namespace

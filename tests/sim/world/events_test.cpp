#include <gtest/gtest.h>

#include "sim/world/events.hpp"

namespace bevsim {
namespace {

TEST(EventLoop, OrdersByTimeThenScheduleOrder) {
  EventLoop loop;
  std::vector<int> order;
  loop.schedule(200, EventKind::tick, [&] { order.push_back(3); });
  loop.schedule(100, EventKind::decide, [&] { order.push_back(1); });
  loop.schedule(100, EventKind::plan, [&] { order.push_back(2); });
  loop.schedule(0, EventKind::score, [&] { order.push_back(0); });
  loop.run();
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3}));
}

TEST(EventLoop, EventsScheduledWhileRunningAtTheSameTimeRunAfterEarlierOnes) {
  EventLoop loop;
  std::vector<std::pair<SimTimeUs, EventKind>> trace;
  loop.trace_into(&trace);
  loop.schedule(0, EventKind::tick, [&] {
    loop.schedule(0, EventKind::score, [] {});
    loop.schedule(100, EventKind::tick, [] {});
  });
  loop.schedule(0, EventKind::decide, [] {});
  loop.run();
  ASSERT_EQ(trace.size(), 4u);
  EXPECT_EQ(trace[0].second, EventKind::tick);
  EXPECT_EQ(trace[1].second, EventKind::decide);  // scheduled before the score event
  EXPECT_EQ(trace[2].second, EventKind::score);
  EXPECT_EQ(trace[3].first, 100);
}

TEST(EventLoop, StopAndUntil) {
  EventLoop loop;
  int ran = 0;
  for (int i = 0; i < 10; ++i) loop.schedule(i * 100, EventKind::tick, [&] { ++ran; });
  loop.run(450);
  EXPECT_EQ(ran, 5);
  EXPECT_EQ(loop.now_us(), 400);
  loop.schedule(600, EventKind::custom, [&] { loop.stop(); });
  loop.run();
  EXPECT_EQ(ran, 7);  // the ticks at 500 and 600 ran; the stop was scheduled after the 600 tick
  EXPECT_GT(loop.pending(), 0u);
}

TEST(SimTime, MicrosecondsRoundToNearest) {
  EXPECT_EQ(to_us(0.1), 100000);
  EXPECT_EQ(to_us(0.3), 300000);
  EXPECT_EQ(to_us(2.9999999), 3000000);
  EXPECT_DOUBLE_EQ(to_seconds(250000), 0.25);
}

}  // namespace
}  // namespace bevsim

// The discrete-event loop that drives a run. One priority queue holds events ordered by
// (time, sequence number): world ticks, policy decisions, planning, scoring and recording.
// Components schedule events and never call each other behind the loop's back.
//
// Times are integer microseconds, so that event order never depends on floating-point
// rounding; the sequence number makes events at the same time run in the order they were
// scheduled. A run is therefore deterministic given its inputs.
#pragma once

#include <cstdint>
#include <functional>
#include <queue>
#include <string>
#include <vector>

namespace bevsim {

using SimTimeUs = std::int64_t;  // µs of scenario time

inline SimTimeUs to_us(double seconds) { return static_cast<SimTimeUs>(seconds * 1e6 + (seconds >= 0 ? 0.5 : -0.5)); }
inline double to_seconds(SimTimeUs us) { return static_cast<double>(us) * 1e-6; }

// What an event does, for tracing and tests.
enum class EventKind : std::uint8_t { tick, decide, plan, score, record, custom };
const char* to_string(EventKind kind);

struct Event {
  SimTimeUs time_us = 0;
  std::uint64_t sequence = 0;
  EventKind kind = EventKind::custom;
  std::function<void()> action;
};

class EventLoop {
 public:
  // Schedules `action` at `time_us` (>= now). Returns the event's sequence number.
  std::uint64_t schedule(SimTimeUs time_us, EventKind kind, std::function<void()> action);
  // Runs events in (time, sequence) order until the queue is empty, stop() is called, or the
  // next event lies after `until_us`.
  void run(SimTimeUs until_us = INT64_MAX);
  // Makes run() return after the current event.
  void stop() { stopped_ = true; }
  SimTimeUs now_us() const { return now_us_; }
  std::size_t pending() const { return queue_.size(); }
  // When set, every executed event is appended here (for tests and traces).
  void trace_into(std::vector<std::pair<SimTimeUs, EventKind>>* trace) { trace_ = trace; }

 private:
  struct Later {
    bool operator()(const Event& a, const Event& b) const {
      return a.time_us != b.time_us ? a.time_us > b.time_us : a.sequence > b.sequence;
    }
  };
  std::priority_queue<Event, std::vector<Event>, Later> queue_;
  std::uint64_t next_sequence_ = 0;
  SimTimeUs now_us_ = 0;
  bool stopped_ = false;
  std::vector<std::pair<SimTimeUs, EventKind>>* trace_ = nullptr;
};

}  // namespace bevsim

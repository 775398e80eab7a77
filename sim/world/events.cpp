#include "sim/world/events.hpp"

#include <cassert>

namespace bevsim {

const char* to_string(EventKind kind) {
  switch (kind) {
    case EventKind::tick: return "tick";
    case EventKind::decide: return "decide";
    case EventKind::plan: return "plan";
    case EventKind::score: return "score";
    case EventKind::record: return "record";
    case EventKind::custom: return "custom";
  }
  return "custom";
}

std::uint64_t EventLoop::schedule(SimTimeUs time_us, EventKind kind, std::function<void()> action) {
  assert(time_us >= now_us_ && "events cannot be scheduled in the past");
  const std::uint64_t seq = next_sequence_++;
  queue_.push(Event{time_us, seq, kind, std::move(action)});
  return seq;
}

void EventLoop::run(SimTimeUs until_us) {
  stopped_ = false;
  while (!queue_.empty() && !stopped_) {
    if (queue_.top().time_us > until_us) break;
    Event event = queue_.top();
    queue_.pop();
    now_us_ = event.time_us;
    if (trace_) trace_->emplace_back(event.time_us, event.kind);
    if (event.action) event.action();
  }
}

}  // namespace bevsim

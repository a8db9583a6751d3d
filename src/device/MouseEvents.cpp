#include "device/MouseEvents.h"

#include <algorithm>
#include <deque>

namespace rglvtk {
namespace device {
namespace {

std::deque<MouseEvent>& queue() {
  static std::deque<MouseEvent> q;
  return q;
}

// Bounds the queue if R does not take events for a long time (a busy
// prompt): the oldest go first.
constexpr std::size_t kMaxQueued = 10000;

MouseEvents::Wake wakeHost = nullptr;

}  // namespace

void MouseEvents::push(const MouseEvent& event) {
  std::deque<MouseEvent>& q = queue();
  if (event.kind == MouseEvent::Kind::Update && !q.empty()) {
    MouseEvent& last = q.back();
    if (last.kind == MouseEvent::Kind::Update && last.device == event.device &&
        last.subscene == event.subscene && last.button == event.button) {
      last = event;
      return;
    }
  }
  q.push_back(event);
  while (q.size() > kMaxQueued) q.pop_front();
  if (wakeHost != nullptr) wakeHost();
}

void MouseEvents::setWake(Wake wake) { wakeHost = wake; }

bool MouseEvents::pending() { return !queue().empty(); }

std::vector<MouseEvent> MouseEvents::take() {
  std::deque<MouseEvent>& q = queue();
  std::vector<MouseEvent> out(q.begin(), q.end());
  q.clear();
  return out;
}

void MouseEvents::dropDevice(int device) {
  std::deque<MouseEvent>& q = queue();
  q.erase(std::remove_if(q.begin(), q.end(),
                         [device](const MouseEvent& e) { return e.device == device; }),
          q.end());
}

}  // namespace device
}  // namespace rglvtk

#include "base/Messages.h"

#include <mutex>

namespace rglvtk {
namespace {

std::mutex queueMutex;
std::vector<std::string> queue;
std::size_t dropped = 0;
constexpr std::size_t kMaxQueued = 50;  // a render loop must not flood R

}  // namespace

void pushMessage(const std::string& text) {
  std::lock_guard<std::mutex> lock(queueMutex);
  if (queue.size() < kMaxQueued) {
    queue.push_back(text);
  } else {
    ++dropped;
  }
}

std::vector<std::string> takeMessages() {
  std::lock_guard<std::mutex> lock(queueMutex);
  std::vector<std::string> out;
  out.swap(queue);
  if (dropped > 0) {
    out.push_back(std::to_string(dropped) + " further VTK messages were dropped");
    dropped = 0;
  }
  return out;
}

}  // namespace rglvtk

#include "base/Interrupt.h"

#include <csignal>
#include <thread>

namespace rglvtk {

namespace {
InterruptCheck installed = nullptr;
std::thread::id owner;
long raiseAt = 0;
}  // namespace

void setInterruptCheck(InterruptCheck check) {
  installed = check;
  owner = std::this_thread::get_id();
}

bool interruptRequested() {
  if (installed == nullptr || std::this_thread::get_id() != owner) return false;
  if (raiseAt > 0 && --raiseAt == 0) std::raise(SIGINT);
  return installed();
}

void throwIfInterrupted() {
  if (interruptRequested()) throw Interrupted();
}

void raiseInterruptAtCheck(long n) { raiseAt = n > 0 ? n : 0; }

}  // namespace rglvtk

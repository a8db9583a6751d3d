#include "base/Interrupt.h"

namespace rglvtk {

namespace {
InterruptCheck installed = nullptr;
}  // namespace

void setInterruptCheck(InterruptCheck check) { installed = check; }

bool interruptRequested() { return installed != nullptr && installed(); }

}  // namespace rglvtk

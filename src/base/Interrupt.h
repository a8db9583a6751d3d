#pragma once
#include <stdexcept>

namespace rglvtk {

// Long C++ work (a supersampled snapshot's tiles) asks between its steps,
// where stopping leaves everything as it was, whether the user pressed
// Ctrl-C. api.cpp installs R's check (pure C++ below it: no R here);
// without one, the answer is no.
using InterruptCheck = bool (*)();
void setInterruptCheck(InterruptCheck check);
bool interruptRequested();

// Thrown at such a step; api.cpp hands it back to R as an interrupt.
struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted") {}
};

}  // namespace rglvtk

#pragma once
#include <stdexcept>

namespace rglvtk {

// Long C++ work (a supersampled snapshot's tiles, a vector export, an
// exporter's loop, a large build, a reader) asks between its steps, where
// stopping leaves everything as it was, whether the user pressed Ctrl-C;
// AtomicFile asks once more before it puts a file in place, so an interrupt
// that came during a step that cannot stop (GL2PS's sort, one render) keeps
// the old file and still reaches R. api.cpp installs R's check (pure C++
// below it: no R here); without one, the answer is no. Only the thread that
// installed the check gets an answer: a worker thread (device/PngWriter)
// never stops on R's behalf.
using InterruptCheck = bool (*)();
void setInterruptCheck(InterruptCheck check);
bool interruptRequested();
// Throws Interrupted when interruptRequested(); for loops, every `every`
// calls of `step` (a counter the loop owns), so that a tight loop pays for
// the check rarely.
void throwIfInterrupted();
inline void throwIfInterrupted(unsigned long& step, unsigned long every) {
  if (++step % every == 0) throwIfInterrupted();
}

// For the tests (tests/testthat/test-interrupts.R): the `n`-th check from
// now raises SIGINT itself, as a terminal's Ctrl-C would, so that a test
// interrupts the work at a known step whatever the machine's speed. 0
// disarms.
void raiseInterruptAtCheck(long n);

// Thrown at such a step; api.cpp hands it back to R as an interrupt.
struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted") {}
};

}  // namespace rglvtk

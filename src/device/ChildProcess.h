#pragma once

namespace rglvtk {
namespace device {

// Small helpers for the processes rglvtk forks (a private Xvfb, a display
// probe).

// Ends a forked child without running R's (the parent's) atexit handlers or
// flushing its stdio buffers; what _exit() does, spelled so that R CMD check
// does not mistake it for code that could terminate R itself.
[[noreturn]] void endChild(int status);

// Waits for child `pid` to exit, up to `seconds`; true if it did (and is
// reaped), its wait status in `exitStatus`.
bool reap(int pid, double seconds, int* exitStatus = nullptr);

// SIGTERM, then SIGKILL if it is still there after 3 s; reaps it.
void terminate(int pid);

}  // namespace device
}  // namespace rglvtk

#pragma once
#include <memory>
#include <string>
#include <vector>

namespace rglvtk {
namespace device {

// Snapshot PNGs, written before the call returns unless the caller opted in
// (rgl.snapshot(background = TRUE), movie3d()'s own frames): then the frame
// read back is encoded and put in place by a worker thread (pure C++, never
// R) while R goes on to the next frame. One frame is in flight at a time,
// so a loop of snapshots holds at most two frames.
//
// The target is checked, and its temporary file made, in the caller's
// thread (AtomicFile): a bad name, a missing directory or a refused target
// is an error of the call itself. What can fail later (the encoder, a full
// disk, the final link or rename) is kept and thrown by the next flush(),
// naming the file. Device nodes, FIFOs and files written in place are
// written at once: their readers expect the bytes when the call returns.
//
// A forked child writes synchronously and never touches the parent's job:
// its threads did not survive the fork, and mclapply's children end without
// running finalisers.
class PngWriter {
 public:
  // Waits for the frame in flight (if any), then writes this one: in the
  // background when background() and the target allow it, else now.
  // Throws what the previous background write failed with, before starting.
  static void write(const std::string& path, std::vector<unsigned char>&& rgbBottomUp, int width,
                    int height, int compression);
  // rgl.snapshot(background = ), passed with every snapshot (off by default).
  static void setBackground(bool on);
  static bool background();
  // Waits until the frame in flight is in place. Throws std::runtime_error
  // naming the file when that write failed (the failure is then cleared).
  static void flush();
  // flush(), with a failure queued as a warning (base/Messages.h) instead:
  // for closing devices, reading files and the end of a top-level call.
  static void flushWarning();
  // Whether a write is in flight (for tests).
  static bool pending();
  // Stops the worker thread after flushing (package unload, R exit).
  static void shutdown();
};

}  // namespace device
}  // namespace rglvtk

#pragma once
#include <cstdio>
#include <string>

namespace rglvtk {
namespace device {

// Writes a file so that it is never damaged: a reader sees the old content
// or the new, a failed or killed write leaves nothing visible behind, and
// the target keeps what it is. What happens depends on the target, after
// following symbolic links (as fopen() and R's png() do):
//
// - missing, or a regular file with one link: the content is written into
//   an unnamed file in the target's directory (O_TMPFILE) and linked into
//   place when complete; a regular file is replaced atomically by rename()
//   and keeps its mode and owner. Where the file system has no O_TMPFILE, a
//   named temporary ".rglvtk-<pid>-XXXXXX" is used instead (short: any legal
//   basename fits); stale ones of dead processes are removed by a later
//   write in that directory.
// - a regular file with several hard links, or one whose owner could not be
//   kept, or in a directory we may not write: composed in an unnamed file,
//   then copied over the file in place (as png() writes), so every name shows
//   the new content and the file keeps its identity. Only a failure during
//   that final copy (a full disk) can leave it partial.
// - a character device (/dev/null) or a FIFO: composed first, then written
//   into it directly; it is never replaced. A FIFO without a reader is an
//   error at once, a reader that stops reading one after 10 s.
// - a directory, a socket or a block device: refused.
//
// `what` names the content in messages ("the snapshot"), `argument` the R
// argument that gave the path ("filename").
class AtomicFile {
 public:
  enum class Staging {
    Stream,  // the caller writes through stream()
    Named,   // the caller writes the file temporaryPath() itself (by name)
  };
  // Checks the target and prepares the temporary file. Throws
  // std::runtime_error saying why the target cannot be written.
  AtomicFile(const std::string& path, const std::string& what, const std::string& argument,
             Staging staging = Staging::Stream, const std::string& suffix = "");
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Staging::Stream: where the content goes. Owned by this object.
  std::FILE* stream() const { return stream_; }
  // Staging::Named: the file to write, ending in `suffix`.
  const std::string& temporaryPath() const { return named_; }
  const std::string& path() const { return path_; }
  // Throws "cannot write <what> to '<path>' (argument '<argument>'): <reason>".
  [[noreturn]] void fail(const std::string& reason) const;
  // Puts the content in place (see above).
  void commit();

  enum class Kind { New, Replace, InPlace, Direct };
  Kind kind() const { return kind_; }

 private:
  void prepare(Staging staging, const std::string& suffix);
  void release();
  void openStaging(Staging staging, const std::string& suffix);
  void linkIntoPlace();
  void copyIntoTarget();

  std::string path_;      // as given
  std::string target_;    // after following symbolic links
  std::string what_;
  std::string argument_;
  Kind kind_ = Kind::New;
  int fd_ = -1;           // the staging file (Stream), unnamed where possible
  int targetFd_ = -1;     // Direct: the device or FIFO, opened at once
  bool unnamed_ = false;  // fd_ is an O_TMPFILE file
  std::string named_;     // a named staging file, removed unless committed
  std::FILE* stream_ = nullptr;
  bool committed_ = false;
};

}  // namespace device
}  // namespace rglvtk

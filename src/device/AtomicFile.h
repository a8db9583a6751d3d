#pragma once
#include <string>

namespace rglvtk {
namespace device {

// A file that appears whole or not at all: it is written under a temporary
// name in the target's directory (so the rename stays on one file system)
// and renamed onto the target by commit(). Destroyed uncommitted, it removes
// the temporary file. `what` names the file in messages ("the snapshot").
class AtomicFile {
 public:
  // Reserves the temporary name, which ends in `suffix` (for writers that
  // append their own extension). Throws std::runtime_error saying why the
  // target cannot be written (a directory, a missing or unwritable folder).
  AtomicFile(const std::string& path, const std::string& what, const std::string& suffix = "");
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // The temporary file: created empty with the permissions fopen would give.
  const std::string& temporaryPath() const { return temporary_; }
  const std::string& path() const { return path_; }
  // Throws "cannot write <what> to '<path>': <reason>".
  [[noreturn]] void fail(const std::string& reason) const;
  // Renames the temporary file onto the target.
  void commit();

 private:
  std::string path_;
  std::string what_;
  std::string temporary_;
  bool committed_ = false;
};

}  // namespace device
}  // namespace rglvtk

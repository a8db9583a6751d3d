#include "device/AtomicFile.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace rglvtk {
namespace device {
namespace {

std::string directoryOf(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string baseOf(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

AtomicFile::AtomicFile(const std::string& path, const std::string& what,
                       const std::string& suffix)
    : path_(path), what_(what) {
  struct stat target {};
  if (stat(path.c_str(), &target) == 0 && S_ISDIR(target.st_mode)) {
    fail("it is a directory");
  }
  std::string name = directoryOf(path) + "/." + baseOf(path) + ".XXXXXX" + suffix;
  const int fd = mkstemps(&name[0], static_cast<int>(suffix.size()));
  if (fd < 0) fail(strerror(errno));
  // mkstemp creates 0600; give the file the permissions a plain fopen would.
  const mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  close(fd);
  temporary_ = name;
}

AtomicFile::~AtomicFile() {
  if (!committed_ && !temporary_.empty()) unlink(temporary_.c_str());
}

void AtomicFile::fail(const std::string& reason) const {
  throw std::runtime_error("cannot write " + what_ + " to '" + path_ + "': " + reason);
}

void AtomicFile::commit() {
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) fail(strerror(errno));
  committed_ = true;
}

}  // namespace device
}  // namespace rglvtk

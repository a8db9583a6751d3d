#include "device/AtomicFile.h"

#include "base/Interrupt.h"

#include <dirent.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <map>
#include <stdexcept>
#include <vector>

namespace rglvtk {
namespace device {
namespace {

constexpr char kPrefix[] = ".rglvtk-";
// A named temporary of a dead process is removed once it is this old: a live
// writer on another host sharing the directory (NFS) keeps its file fresh.
constexpr int kStaleSeconds = 60;
// A directory is searched for stale temporaries at most this often.
constexpr int kRescanSeconds = 60;
// A FIFO or device that takes nothing for this long is given up on.
constexpr int kStallMilliseconds = 10000;

std::string directoryOf(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string temporaryDirectory() {
  const char* dir = std::getenv("TMPDIR");
  struct stat st {};
  if (dir != nullptr && *dir != '\0' && stat(dir, &st) == 0 && S_ISDIR(st.st_mode)) return dir;
  return "/tmp";
}

// O_TMPFILE files are linked into place through /proc/self/fd. Tests set
// RGLVTK_NO_O_TMPFILE to take the named path of file systems without it.
bool unnamedFilesUsable() {
  if (std::getenv("RGLVTK_NO_O_TMPFILE") != nullptr) return false;
  return access("/proc/self/fd", X_OK) == 0;
}

// ".rglvtk-<pid>-" : the prefix of this process's temporary names.
std::string ownPrefix() { return kPrefix + std::to_string(getpid()) + "-"; }

std::string randomTail() {
  // Atomic: the background writer (device/PngWriter.h) names files too.
  static std::atomic<unsigned long> counter{0};
  static const char alphabet[] =
      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  unsigned long v = static_cast<unsigned long>(
                        std::chrono::steady_clock::now().time_since_epoch().count()) ^
                    (++counter * 2654435761ul);
  std::string out(6, 'a');
  for (char& c : out) {
    c = alphabet[v % 62];
    v /= 62;
  }
  return out;
}

// Removes ".rglvtk-<pid>-*" regular files of processes that no longer exist
// and that nobody wrote for kStaleSeconds: what a killed write left behind.
void removeStaleTemporaries(const std::string& dir) {
  static std::map<std::string, std::time_t> lastScan;
  const std::time_t now = std::time(nullptr);
  auto seen = lastScan.find(dir);
  if (seen != lastScan.end() && now - seen->second < kRescanSeconds) return;
  lastScan[dir] = now;
  DIR* d = opendir(dir.c_str());
  if (d == nullptr) return;
  const std::size_t prefixLength = sizeof(kPrefix) - 1;
  while (const dirent* entry = readdir(d)) {
    const char* name = entry->d_name;
    if (std::strncmp(name, kPrefix, prefixLength) != 0) continue;
    char* end = nullptr;
    const long pid = std::strtol(name + prefixLength, &end, 10);
    if (end == name + prefixLength || *end != '-' || pid <= 0 || pid == getpid()) continue;
    if (kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // alive
    struct stat st {};
    if (fstatat(dirfd(d), name, &st, AT_SYMLINK_NOFOLLOW) != 0 || !S_ISREG(st.st_mode)) continue;
    if (now - st.st_mtime < kStaleSeconds) continue;
    unlinkat(dirfd(d), name, 0);
  }
  closedir(d);
}

// Writes all of `data` to `fd`, which may be non-blocking (a FIFO, a tty).
// Returns "" or why it failed.
std::string writeAll(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = write(fd, data, size);
    if (n > 0) {
      data += n;
      size -= static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      pollfd p{fd, POLLOUT, 0};
      const int ready = poll(&p, 1, kStallMilliseconds);
      if (ready < 0 && errno == EINTR) continue;
      if (ready == 0) {
        return "its reader took nothing for " + std::to_string(kStallMilliseconds / 1000) + " s";
      }
      continue;
    }
    if (n < 0 && errno == EPIPE) return "its reader went away";
    return n < 0 ? strerror(errno) : "nothing could be written";
  }
  return "";
}

// Blocks SIGPIPE while it lives (R's handler would longjmp out of a write to
// a FIFO whose reader left) and discards the one our writes raised.
class NoSigpipe {
 public:
  NoSigpipe() {
    sigemptyset(&pipe_);
    sigaddset(&pipe_, SIGPIPE);
    sigset_t pending;
    sigpending(&pending);
    wasPending_ = sigismember(&pending, SIGPIPE) == 1;
    pthread_sigmask(SIG_BLOCK, &pipe_, &old_);
  }
  ~NoSigpipe() {
    if (!wasPending_) {
      const timespec zero{0, 0};
      while (sigtimedwait(&pipe_, nullptr, &zero) == SIGPIPE) {
      }
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  NoSigpipe(const NoSigpipe&) = delete;
  NoSigpipe& operator=(const NoSigpipe&) = delete;

 private:
  sigset_t pipe_;
  sigset_t old_;
  bool wasPending_ = false;
};

}  // namespace

AtomicFile::AtomicFile(const std::string& path, const std::string& what,
                       const std::string& argument, Staging staging, const std::string& suffix)
    : path_(path), target_(path), what_(what), argument_(argument) {
  try {
    prepare(staging, suffix);
  } catch (...) {
    release();  // no destructor runs for a constructor that throws
    throw;
  }
}

void AtomicFile::prepare(Staging staging, const std::string& suffix) {
  // Follow symbolic links to the file they name, as fopen() would.
  for (int depth = 0;; ++depth) {
    struct stat link {};
    if (lstat(target_.c_str(), &link) != 0 || !S_ISLNK(link.st_mode)) break;
    if (depth == 40) fail(strerror(ELOOP));
    std::vector<char> buffer(PATH_MAX + 1);
    const ssize_t n = readlink(target_.c_str(), buffer.data(), buffer.size() - 1);
    if (n < 0) fail(strerror(errno));
    const std::string to(buffer.data(), static_cast<std::size_t>(n));
    target_ = to[0] == '/' ? to : directoryOf(target_) + "/" + to;
  }
  struct stat st {};
  if (stat(target_.c_str(), &st) != 0) {
    if (errno != ENOENT) fail(strerror(errno));
    kind_ = Kind::New;  // a missing folder shows when the staging file is made
  } else if (S_ISDIR(st.st_mode)) {
    fail("it is a directory");
  } else if (S_ISREG(st.st_mode) || S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
    if (faccessat(AT_FDCWD, target_.c_str(), W_OK, AT_EACCESS) != 0) fail(strerror(errno));
    kind_ = !S_ISREG(st.st_mode) ? Kind::Direct : st.st_nlink > 1 ? Kind::InPlace : Kind::Replace;
  } else {
    fail(std::string("it is a ") + (S_ISSOCK(st.st_mode) ? "socket" : "block device") +
         "; only regular files, character devices and FIFOs are written");
  }
  if (kind_ == Kind::Direct) {
    // Opened now: a FIFO nobody reads is an error before any work is done
    // (O_NONBLOCK: ENXIO instead of waiting for a reader for ever).
    targetFd_ = open(target_.c_str(), O_WRONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (targetFd_ < 0) {
      fail(errno == ENXIO && S_ISFIFO(st.st_mode) ? "it is a FIFO that no process reads"
                                                  : strerror(errno));
    }
  }
  openStaging(staging, suffix);
  if (kind_ == Kind::New) {
    const mode_t mask = umask(0);
    umask(mask);
    if (fd_ >= 0) fchmod(fd_, 0666 & ~mask);
    else chmod(named_.c_str(), 0666 & ~mask);
  } else if (kind_ == Kind::Replace) {
    // The replacement keeps the file's owner and mode; where the owner
    // cannot be kept, the file is written in place instead.
    const int fd = fd_ >= 0 ? fd_ : open(named_.c_str(), O_RDONLY | O_CLOEXEC);
    struct stat mine {};
    fstat(fd, &mine);
    if ((mine.st_uid != st.st_uid || mine.st_gid != st.st_gid) &&
        fchown(fd, st.st_uid, st.st_gid) != 0) {
      kind_ = Kind::InPlace;
    }
    fchmod(fd, st.st_mode & 07777);
    if (fd != fd_) close(fd);
  }
  if (staging == Staging::Stream) {
    const int copy = dup(fd_);
    stream_ = copy < 0 ? nullptr : fdopen(copy, "wb");
    if (stream_ == nullptr) {
      if (copy >= 0) close(copy);
      fail(strerror(errno));
    }
  }
}

void AtomicFile::openStaging(Staging staging, const std::string& suffix) {
  // New and replaced files are staged beside the target (rename() and
  // linkat() stay on one file system); copies anywhere, unnamed.
  const bool beside = kind_ == Kind::New || kind_ == Kind::Replace;
  const std::string dir = beside ? directoryOf(target_) : temporaryDirectory();
  // A Replace in a directory we may not write is written in place.
  auto refused = [&](int error) {
    if (kind_ != Kind::Replace || (error != EACCES && error != EPERM)) fail(strerror(error));
    kind_ = Kind::InPlace;
    openStaging(staging, suffix);
  };
  // Also what the instant between linkIntoPlace()'s link and rename left.
  if (beside) removeStaleTemporaries(dir);
  if (staging == Staging::Stream && (!beside || unnamedFilesUsable())) {
    fd_ = open(dir.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
    if (fd_ >= 0) {
      unnamed_ = true;
      return;
    }
    if (errno != EOPNOTSUPP && errno != EISDIR && errno != EINVAL) return refused(errno);
  }
  std::string name = dir + "/" + ownPrefix() + "XXXXXX" + suffix;
  const int fd = mkostemps(&name[0], static_cast<int>(suffix.size()), O_CLOEXEC);
  if (fd < 0) return refused(errno);
  if (staging == Staging::Stream && !beside) {
    unlink(name.c_str());  // a copy's staging file needs no name
    fd_ = fd;
    return;
  }
  named_ = name;
  if (staging == Staging::Stream) {
    fd_ = fd;
  } else {
    close(fd);
  }
}

AtomicFile::~AtomicFile() { release(); }

void AtomicFile::release() {
  if (stream_ != nullptr) std::fclose(stream_);
  if (fd_ >= 0) close(fd_);
  if (targetFd_ >= 0) close(targetFd_);
  if (!named_.empty()) unlink(named_.c_str());
  stream_ = nullptr;
  fd_ = targetFd_ = -1;
  named_.clear();
}

void AtomicFile::fail(const std::string& reason) const {
  throw std::runtime_error("cannot write " + what_ + " to '" + path_ + "' (argument '" +
                           argument_ + "'): " + reason);
}

void AtomicFile::commit() {
  if (committed_) return;
  // Ctrl-C during the work that composed the content (one step that could
  // not stop, such as GL2PS's sort): the old file stays, and the interrupt
  // reaches R (base/Interrupt.h). A worker thread's check always says no.
  throwIfInterrupted();
  if (stream_ != nullptr) {
    const bool ok = std::fflush(stream_) == 0 && !std::ferror(stream_);
    const int error = errno;
    const bool closed = std::fclose(stream_) == 0;
    stream_ = nullptr;
    if (!ok || !closed) fail(strerror(ok ? errno : error));
  }
  if (kind_ == Kind::InPlace || kind_ == Kind::Direct) {
    copyIntoTarget();
  } else if (unnamed_) {
    linkIntoPlace();
  } else {
    if (std::rename(named_.c_str(), target_.c_str()) != 0) fail(strerror(errno));
    named_.clear();
  }
  committed_ = true;
}

void AtomicFile::linkIntoPlace() {
  const std::string proc = "/proc/self/fd/" + std::to_string(fd_);
  if (kind_ == Kind::New) {
    if (linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, target_.c_str(), AT_SYMLINK_FOLLOW) == 0) return;
    if (errno != EEXIST) fail(strerror(errno));
    // Someone created the file meanwhile: replace it like any other.
  }
  // rename() replaces atomically but needs a name to move: the file has one
  // only for this instant (a stale one is removed by a later write here).
  const std::string dir = directoryOf(target_);
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::string name = dir + "/" + ownPrefix() + randomTail();
    if (linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) != 0) {
      if (errno == EEXIST) continue;
      fail(strerror(errno));
    }
    if (std::rename(name.c_str(), target_.c_str()) != 0) {
      const int error = errno;
      unlink(name.c_str());
      fail(strerror(error));
    }
    return;
  }
  fail("no free temporary name in its directory");
}

void AtomicFile::copyIntoTarget() {
  const int source = fd_ >= 0 ? fd_ : open(named_.c_str(), O_RDONLY | O_CLOEXEC);
  if (source < 0) fail(strerror(errno));
  struct Closer {
    int fd;
    bool own;
    ~Closer() {
      if (own) close(fd);
    }
  } closeSource{source, source != fd_};
  if (lseek(source, 0, SEEK_SET) != 0) fail(strerror(errno));
  int target = targetFd_;
  if (target < 0) {
    target = open(target_.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
    if (target < 0) fail(strerror(errno));
  }
  struct Closer closeTarget{target, target != targetFd_};
  NoSigpipe noSigpipe;
  std::vector<char> buffer(1 << 16);
  off_t written = 0;
  for (;;) {
    const ssize_t n = read(source, buffer.data(), buffer.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(strerror(errno));
    if (n == 0) break;
    const std::string why = writeAll(target, buffer.data(), static_cast<std::size_t>(n));
    if (!why.empty()) fail(why);
    written += n;
  }
  // In place over a longer old file: cut what is left of it.
  if (kind_ == Kind::InPlace && ftruncate(target, written) != 0) fail(strerror(errno));
}

}  // namespace device
}  // namespace rglvtk

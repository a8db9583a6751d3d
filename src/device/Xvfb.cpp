#include "device/Xvfb.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <vector>

#include "device/ChildProcess.h"

namespace rglvtk {
namespace device {
namespace {

std::string describeExit(int pid) {
  int status = 0;
  if (reap(pid, 2.0, &status)) {
    if (WIFEXITED(status)) {
      if (WEXITSTATUS(status) == 127) return "could not be executed";
      return "exited with status " + std::to_string(WEXITSTATUS(status));
    }
    if (WIFSIGNALED(status)) return "was killed by signal " + std::to_string(WTERMSIG(status));
  }
  return "closed its display pipe without naming a display";
}

// The private directory and authority file, removed again unless kept.
struct Authority {
  std::string directory;
  std::string file;
  std::string cookie;
  bool kept = false;
  ~Authority() {
    if (kept) return;
    if (!file.empty()) unlink(file.c_str());
    if (!directory.empty()) rmdir(directory.c_str());
  }
};

void putShort(std::string& out, std::size_t n) {
  out += static_cast<char>((n >> 8) & 0xff);
  out += static_cast<char>(n & 0xff);
}

void putCounted(std::string& out, const std::string& bytes) {
  putShort(out, bytes.size());
  out += bytes;
}

// One Xauthority entry (the format of libXau's XauWriteAuth) of family
// FamilyWild with no address and no display number, so it matches whatever
// display number the server picks (-displayfd) for X programs that look the
// cookie up by XAUTHORITY; the server takes every cookie in the file.
std::string authorityEntry(const std::string& cookie) {
  std::string out;
  putShort(out, 0xffff);
  putCounted(out, "");
  putCounted(out, "");
  putCounted(out, "MIT-MAGIC-COOKIE-1");
  putCounted(out, cookie);
  return out;
}

void prepareAuthority(Authority& a) {
  const char* tmp = std::getenv("TMPDIR");
  struct stat st {};
  std::string base = tmp != nullptr && *tmp != '\0' && stat(tmp, &st) == 0 && S_ISDIR(st.st_mode)
                         ? tmp
                         : "/tmp";
  std::string name = base + "/rglvtk-xvfb-XXXXXX";
  if (mkdtemp(&name[0]) == nullptr) {  // mode 0700
    throw std::runtime_error("cannot make a private directory for Xvfb's authority file in '" +
                             base + "': " + strerror(errno));
  }
  a.directory = name;
  const int random = ::open("/dev/urandom", O_RDONLY | O_CLOEXEC);
  char bytes[16];
  std::size_t got = 0;
  while (random >= 0 && got < sizeof(bytes)) {
    const ssize_t n = read(random, bytes + got, sizeof(bytes) - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  if (random >= 0) close(random);
  if (got != sizeof(bytes)) {
    throw std::runtime_error(std::string("cannot read a cookie for Xvfb from /dev/urandom: ") +
                             strerror(errno));
  }
  a.cookie.assign(bytes, sizeof(bytes));
  a.file = a.directory + "/Xauthority";
  const int fd = ::open(a.file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  const std::string entry = authorityEntry(a.cookie);
  const bool written = fd >= 0 && write(fd, entry.data(), entry.size()) ==
                                      static_cast<ssize_t>(entry.size());
  const int savedErrno = errno;
  if (fd >= 0) close(fd);
  if (!written) {
    throw std::runtime_error("cannot write Xvfb's authority file '" + a.file +
                             "': " + strerror(savedErrno));
  }
}

}  // namespace

std::unique_ptr<Xvfb> Xvfb::start(const std::string& program, const std::string& logFile,
                                  double timeoutSeconds) {
  int pipeFds[2];
  if (pipe2(pipeFds, O_CLOEXEC) != 0) {
    throw std::runtime_error(std::string("cannot create a pipe for Xvfb: ") + strerror(errno));
  }
  // The write end is inherited through exec; it must not be close-on-exec.
  const int childFd = pipeFds[1];
  fcntl(childFd, F_SETFD, 0);

  // Everything the child needs is prepared before fork(): after it, only
  // async-signal-safe calls are allowed.
  Authority authority;
  try {
    prepareAuthority(authority);
  } catch (...) {
    close(pipeFds[0]);
    close(pipeFds[1]);
    throw;
  }
  const std::string fdArg = std::to_string(childFd);
  std::vector<std::string> args = {program, "-displayfd", fdArg, "-auth", authority.file,
                                   "-screen", "0", "1280x1024x24", "-nolisten", "tcp",
                                   "-noreset", "+extension", "GLX"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  rlimit limit{};
  getrlimit(RLIMIT_NOFILE, &limit);
  const int maxFd = limit.rlim_cur == RLIM_INFINITY || limit.rlim_cur > 65536
                        ? 65536
                        : static_cast<int>(limit.rlim_cur);
  const pid_t parent = getpid();

  const pid_t pid = fork();
  if (pid < 0) {
    close(pipeFds[0]);
    close(pipeFds[1]);
    throw std::runtime_error(std::string("cannot fork to start Xvfb: ") + strerror(errno));
  }
  if (pid == 0) {
    setsid();                          // not in R's process group: Ctrl-C spares it
    prctl(PR_SET_PDEATHSIG, SIGTERM);  // and it dies with R
    if (getppid() != parent) endChild(1);
    const int devNull = ::open("/dev/null", O_RDONLY);
    const int log = ::open(logFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (devNull >= 0) dup2(devNull, 0);
    if (log >= 0) {
      dup2(log, 1);
      dup2(log, 2);
    }
    // close_range() (Linux 5.9) in two calls; one close() a descriptor
    // where it is missing (up to 65536 of them: tens of milliseconds).
    if ((childFd > 3 && syscall(SYS_close_range, 3u, static_cast<unsigned>(childFd) - 1u, 0u) != 0) ||
        syscall(SYS_close_range, static_cast<unsigned>(childFd) + 1u, ~0u, 0u) != 0) {
      for (int fd = 3; fd < maxFd; ++fd) {
        if (fd != childFd) close(fd);
      }
    }
    // Default signal dispositions for the server, not R's.
    signal(SIGINT, SIG_DFL);
    signal(SIGPIPE, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    execv(program.c_str(), argv.data());
    endChild(127);
  }

  close(pipeFds[1]);
  const int readFd = pipeFds[0];
  std::string number;
  std::string failure;
  bool childGone = false;
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration<double>(timeoutSeconds);
  while (failure.empty()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now())
                          .count();
    if (left <= 0) {
      failure = "did not report a display within " + std::to_string(timeoutSeconds) + " s";
      break;
    }
    pollfd p{readFd, POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(left));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    char buffer[32];
    const ssize_t n = read(readFd, buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      failure = describeExit(pid);
      childGone = true;
      break;
    }
    number.append(buffer, static_cast<std::size_t>(n));
    if (number.find('\n') != std::string::npos) break;
  }
  close(readFd);
  if (!failure.empty()) {
    if (!childGone) terminate(pid);
    throw std::runtime_error("Xvfb (" + program + ") " + failure + "; its log is " + logFile);
  }
  number = number.substr(0, number.find('\n'));
  if (number.empty() || number.find_first_not_of("0123456789") != std::string::npos) {
    terminate(pid);
    throw std::runtime_error("Xvfb reported an unexpected display '" + number + "'");
  }
  authority.kept = true;
  return std::unique_ptr<Xvfb>(
      new Xvfb(pid, ":" + number, authority.cookie, authority.directory, authority.file));
}

Xvfb::Xvfb(int pid, std::string display, std::string cookie, std::string directory,
           std::string authorityFile)
    : pid_(pid),
      owner_(static_cast<int>(getpid())),
      display_(std::move(display)),
      cookie_(std::move(cookie)),
      directory_(std::move(directory)),
      authorityFile_(std::move(authorityFile)) {}

Xvfb::~Xvfb() {
  if (owner_ != static_cast<int>(getpid())) return;
  terminate(pid_);
  unlink(authorityFile_.c_str());
  rmdir(directory_.c_str());
}

bool Xvfb::running() {
  if (owner_ != static_cast<int>(getpid())) return kill(pid_, 0) == 0;
  int status = 0;
  return waitpid(pid_, &status, WNOHANG) == 0;
}

}  // namespace device
}  // namespace rglvtk

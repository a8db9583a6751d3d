#include "device/Xvfb.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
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
  const std::string fdArg = std::to_string(childFd);
  std::vector<std::string> args = {program, "-displayfd", fdArg, "-screen", "0", "1280x1024x24",
                                   "-nolisten", "tcp", "-noreset", "+extension", "GLX"};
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
  return std::unique_ptr<Xvfb>(new Xvfb(pid, ":" + number));
}

Xvfb::Xvfb(int pid, std::string display)
    : pid_(pid), owner_(static_cast<int>(getpid())), display_(std::move(display)) {}

Xvfb::~Xvfb() {
  if (owner_ == static_cast<int>(getpid())) terminate(pid_);
}

bool Xvfb::running() {
  if (owner_ != static_cast<int>(getpid())) return kill(pid_, 0) == 0;
  int status = 0;
  return waitpid(pid_, &status, WNOHANG) == 0;
}

}  // namespace device
}  // namespace rglvtk

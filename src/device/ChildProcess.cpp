#include "device/ChildProcess.h"

#include <signal.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <thread>

namespace rglvtk {
namespace device {

[[noreturn]] void endChild(int status) {
  for (;;) syscall(SYS_exit_group, status);
}

bool reap(int pid, double seconds, int* exitStatus) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration<double>(seconds);
  // Short sleeps first: a child just killed, or one about to exit, is
  // usually gone within a millisecond.
  int sleepMicros = 100;
  do {
    int status = 0;
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) {
      if (exitStatus != nullptr) *exitStatus = status;
      return true;
    }
    if (r < 0 && errno == ECHILD) return true;
    std::this_thread::sleep_for(std::chrono::microseconds(sleepMicros));
    sleepMicros = std::min(2 * sleepMicros, 5000);
  } while (std::chrono::steady_clock::now() < deadline);
  return false;
}

void terminate(int pid) {
  kill(pid, SIGTERM);
  if (!reap(pid, 3.0)) {
    kill(pid, SIGKILL);
    reap(pid, 3.0);
  }
}

}  // namespace device
}  // namespace rglvtk

#pragma once
#include <memory>
#include <string>

namespace rglvtk {
namespace device {

// A private X virtual framebuffer for sessions without a usable display.
// It lives in its own session (Ctrl-C at the R prompt does not reach it) and
// receives SIGTERM if R dies, so it never outlives the R process.
//
// Only its user may connect: it is started with -auth on an X authority file
// holding a fresh MIT-MAGIC-COOKIE-1 (16 bytes of /dev/urandom), mode 0600 in
// a directory of mode 0700, both removed when the server stops. Without
// -auth an X server accepts every local client, any user's.
class Xvfb {
 public:
  // Starts `program` (the Xvfb binary), lets it choose a free display number
  // (-displayfd) and waits until it accepts connections. Its messages go to
  // `logFile`. Throws std::runtime_error on failure, leaving nothing running.
  static std::unique_ptr<Xvfb> start(const std::string& program, const std::string& logFile,
                                     double timeoutSeconds);
  ~Xvfb();  // stops the server (only in the process that started it)
  Xvfb(const Xvfb&) = delete;
  Xvfb& operator=(const Xvfb&) = delete;

  const std::string& display() const { return display_; }
  int pid() const { return pid_; }
  bool running();
  // The cookie (16 raw bytes) clients present, and the authority file that
  // holds it (for X programs the user runs: XAUTHORITY=<file>).
  const std::string& cookie() const { return cookie_; }
  const std::string& authorityFile() const { return authorityFile_; }

 private:
  Xvfb(int pid, std::string display, std::string cookie, std::string directory,
       std::string authorityFile);
  int pid_;
  int owner_;  // the process that started it (a forked child must not stop it)
  std::string display_;
  std::string cookie_;
  std::string directory_;
  std::string authorityFile_;
};

}  // namespace device
}  // namespace rglvtk

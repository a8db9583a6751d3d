#pragma once
#include <memory>
#include <string>

namespace rglvtk {
namespace device {

// A private X virtual framebuffer for sessions without a usable display.
// It lives in its own session (Ctrl-C at the R prompt does not reach it) and
// receives SIGTERM if R dies, so it never outlives the R process.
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

 private:
  Xvfb(int pid, std::string display);
  int pid_;
  int owner_;  // the process that started it (a forked child must not stop it)
  std::string display_;
};

}  // namespace device
}  // namespace rglvtk

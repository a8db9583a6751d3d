#include "base/Memory.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include <sys/resource.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace rglvtk {
namespace {

// The value of a "Key:   123 kB" line of a /proc file, in bytes; < 0 if absent.
double procField(const char* file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.compare(0, key.size(), key) != 0 || line.size() <= key.size() ||
        line[key.size()] != ':') {
      continue;
    }
    std::istringstream fields(line.substr(key.size() + 1));
    double value = -1;
    std::string unit;
    fields >> value >> unit;
    return unit == "kB" ? value * 1024.0 : value;
  }
  return -1;
}

// A cgroup v2 file holding one number ("max" means none); < 0 if absent.
double cgroupValue(const std::string& path) {
  std::ifstream in(path);
  std::string word;
  if (!(in >> word) || word == "max") return -1;
  try {
    return std::stod(word);
  } catch (...) {
    return -1;
  }
}

// The process's own cgroup (v2: the line "0::/path" of /proc/self/cgroup).
std::string cgroupDirectory() {
  std::ifstream in("/proc/self/cgroup");
  std::string line;
  while (std::getline(in, line)) {
    if (line.compare(0, 3, "0::") == 0) return "/sys/fs/cgroup" + line.substr(3);
  }
  return "";
}

}  // namespace

double availableMemory() {
  double available = std::numeric_limits<double>::max();
  const double meminfo = procField("/proc/meminfo", "MemAvailable");
  if (meminfo >= 0) available = meminfo;
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    const double used = procField("/proc/self/status", "VmSize");
    const double room = static_cast<double>(limit.rlim_cur) - (used >= 0 ? used : 0);
    available = std::min(available, std::max(room, 0.0));
  }
  const std::string dir = cgroupDirectory();
  if (!dir.empty()) {
    // Each level of the hierarchy may set a limit; the closest one binding.
    for (std::string d = dir; d.size() >= std::string("/sys/fs/cgroup").size();) {
      const double max = cgroupValue(d + "/memory.max");
      if (max >= 0) {
        const double current = cgroupValue(d + "/memory.current");
        available = std::min(available, std::max(max - (current >= 0 ? current : 0), 0.0));
      }
      const std::size_t slash = d.find_last_of('/');
      if (slash == std::string::npos || d == "/sys/fs/cgroup") break;
      d.erase(slash);
    }
  }
  return available;
}

std::string formatBytes(double bytes) {
  char buffer[32];
  if (bytes >= 1e9) {
    std::snprintf(buffer, sizeof(buffer), "%.*f GB", bytes >= 1e10 ? 0 : 1, bytes / 1e9);
  } else {
    std::snprintf(buffer, sizeof(buffer), "%.0f MB", std::ceil(bytes / 1e6));
  }
  return buffer;
}

std::string formatCount(double n) {
  char buffer[32];
  if (n < 1e5) {
    std::snprintf(buffer, sizeof(buffer), "%.0f", n);
    return buffer;
  }
  std::snprintf(buffer, sizeof(buffer), "%.2g", n);
  std::string s = buffer;  // "1.2e+08"
  const std::size_t e = s.find("e+");
  if (e != std::string::npos) {
    std::size_t digits = e + 2;
    while (digits + 1 < s.size() && s[digits] == '0') ++digits;
    s = s.substr(0, e) + "e" + s.substr(digits);
  }
  return s;
}

void requireMemory(double bytes, const std::string& what) {
  constexpr double kUnchecked = 64e6;
  if (!(bytes >= kUnchecked)) return;
  const double available = availableMemory();
  if (bytes <= available) return;
  throw std::runtime_error(what + " need about " + formatBytes(bytes) +
                           " of memory, but only " + formatBytes(available) +
                           " are available");
}

void releaseFreeMemory() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

}  // namespace rglvtk

#pragma once
#include <cstddef>
#include <string>

namespace rglvtk {

// What the process may still allocate, in bytes: the least of the system's
// MemAvailable (/proc/meminfo), the room left under RLIMIT_AS (ulimit -v)
// and the room left under the cgroup's memory.max (containers, systemd
// slices). Very large when none of them can be read.
double availableMemory();

// "12 GB", "850 MB": a byte count for a message.
std::string formatBytes(double bytes);
// "1.2e+08" -> "1.2e8", "5000": a count for a message.
std::string formatCount(double n);

// Throws std::runtime_error before an allocation that cannot succeed:
// "<what> need about <bytes> of memory, but only <available> are
// available", e.g. what = "1.2e8 points ('x', 'y', 'z')". Requests below
// 64 MB are never checked (the check reads /proc).
void requireMemory(double bytes, const std::string& what);

// Gives freed heap memory back to the system (glibc keeps it otherwise):
// after a large frame or when a device closes.
void releaseFreeMemory();

}  // namespace rglvtk

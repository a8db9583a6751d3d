#include "io/StlReader.h"

#include <cstring>
#include <stdexcept>
#include <string>

#include "io/TextScan.h"

namespace rglvtk {
namespace io {

namespace {

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error(what); }

void checkFacet(std::size_t facet, std::size_t corners) {
  if (facet > 0 && corners != 3) {
    fail("facet " + std::to_string(facet) + " has " + std::to_string(corners) +
         " vertices, not 3 (truncated or malformed file)");
  }
}

}  // namespace

std::vector<double> readAsciiStl(std::string_view bytes) {
  if (std::memchr(bytes.data(), '\0', bytes.size()) != nullptr) {
    fail("holds binary data, not an ASCII STL (use ascii = FALSE)");
  }
  std::vector<double> out;
  Lines lines(bytes);
  InterruptPoll poll;
  std::string_view line;
  bool started = false;
  std::size_t facet = 0, corners = 0;
  while (lines.next(line)) {
    poll.step();
    Words words(line);
    const std::string_view key = words.next();
    if (key.empty()) continue;
    if (!started) {
      if (key.substr(0, 5) != "solid") fail("an ASCII STL file starts with \"solid\"; this one does not");
      started = true;
    }
    if (key == "facet") {
      checkFacet(facet, corners);
      ++facet;
      corners = 0;
    } else if (key == "vertex") {
      const std::string where = "line " + std::to_string(lines.number());
      if (facet == 0) fail(where + ": a vertex before any \"facet\" line");
      double xyz[3];
      for (double& v : xyz) {
        if (!parseDouble(words.next(), v)) fail(where + ": a vertex needs 3 numbers");
      }
      // A fourth corner is counted for the message, not stored.
      if (++corners <= 3) out.insert(out.end(), xyz, xyz + 3);
    }
  }
  if (!started) fail("an ASCII STL file starts with \"solid\"; this one does not");
  checkFacet(facet, corners);
  return out;
}

}  // namespace io
}  // namespace rglvtk

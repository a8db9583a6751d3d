#include "io/ObjReader.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_set>

#include "io/TextScan.h"

namespace rglvtk {
namespace io {

namespace {

[[noreturn]] void fail(std::size_t line, const std::string& what) {
  throw std::runtime_error("line " + std::to_string(line) + ": " + what);
}

// A line's keyword, and what follows it up to a comment.
struct Statement {
  std::string_view key;
  std::string_view rest;
};

Statement split(std::string_view line) {
  Words words(line);
  Statement s;
  s.key = words.next();
  if (s.key.empty() || s.key[0] == '#') return Statement{};
  const std::size_t after = static_cast<std::size_t>(s.key.data() + s.key.size() - line.data());
  s.rest = line.substr(after);
  s.rest = s.rest.substr(0, s.rest.find('#'));
  return s;
}

std::size_t wordCount(std::string_view text, InterruptPoll& poll) {
  Words words(text);
  std::size_t n = 0;
  while (!words.next().empty()) {
    ++n;
    poll.step();
  }
  return n;
}

// The numbers of a v, vt or vn line: the first `min` are needed, up to
// `max` are read (absent or not numbers: NaN); returns how many fields the
// line has.
std::size_t numbers(std::string_view rest, std::size_t min, std::size_t max, double* out, const char* key,
                    const char* what, std::size_t line) {
  Words words(rest);
  std::size_t n = 0;
  for (std::string_view w = words.next(); !w.empty(); w = words.next(), ++n) {
    if (n >= max) continue;
    if (!parseDouble(w, out[n])) {
      if (n < min) fail(line, std::string("'") + key + "' has a value that is not a number");
      out[n] = std::nan("");
    }
  }
  if (n < min) {
    fail(line, std::string("'") + key + "' needs at least " + std::to_string(min) + " numbers (" + what + ")");
  }
  for (std::size_t k = n; k < max; ++k) out[k] = std::nan("");
  return n;
}

// One index of a corner: 0 when absent; resolved, and checked against the
// whole file's `total`.
int cornerIndex(std::string_view text, std::string_view token, std::int64_t definedBefore, std::int64_t total,
                const char* what, std::size_t line) {
  if (text.empty()) return 0;
  std::int64_t i = 0;
  if (!parseInteger(text, i) || i == 0) fail(line, "\"" + excerpt(token) + "\" is not a valid index");
  if (i < 0) i = definedBefore + i + 1;  // no overflow: definedBefore >= 0
  if (i < 1 || i > total) {
    fail(line, "\"" + excerpt(token) + "\" refers to " + what + " " + std::to_string(i) + ", but there are " +
                   std::to_string(total));
  }
  return static_cast<int>(i);
}

}  // namespace

ObjData readObj(const std::vector<std::string_view>& lines) {
  InterruptPoll poll;
  // The totals first: a face may name a vertex defined after it.
  // And the corners, for one allocation each: growing vectors of hundreds
  // of MB step by step costs more than reading the file.
  std::int64_t totalV = 0, totalVt = 0, totalVn = 0;
  std::size_t totalCorners = 0;
  for (std::string_view line : lines) {
    poll.step();
    const Statement s = split(line);
    totalV += s.key == "v";
    totalVt += s.key == "vt";
    totalVn += s.key == "vn";
    if (s.key == "f") {
      const std::size_t n = wordCount(s.rest, poll);
      if (n >= 3) totalCorners += n;
    }
  }
  if (totalV > 2147483647 || totalVt > 2147483647 || totalVn > 2147483647) {
    throw std::runtime_error("has more than 2^31 - 1 vertices, texture coordinates or normals");
  }
  ObjData d;
  d.v.reserve(3 * static_cast<std::size_t>(totalV));
  d.w.reserve(static_cast<std::size_t>(totalV));
  if (totalV > 0) {
    for (auto* v : {&d.vi, &d.ti, &d.ni}) v->reserve(totalCorners);
  }
  std::unordered_set<std::string_view> ignored;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    poll.step();
    const std::size_t line = k + 1;
    const Statement s = split(lines[k]);
    if (s.key.empty()) continue;
    double x[4];
    if (s.key == "v") {
      const std::size_t n = numbers(s.rest, 3, 4, x, "v", "x y z [w]", line);
      d.v.insert(d.v.end(), x, x + 3);
      // "v x y z r g b" (a common extension) has colours, not w, after xyz.
      d.w.push_back(n == 4 && !std::isnan(x[3]) ? x[3] : 1.0);
    } else if (s.key == "vt") {
      numbers(s.rest, 1, 2, x, "vt", "u [v]", line);
      d.vt.insert(d.vt.end(), {x[0], std::isnan(x[1]) ? 0.0 : x[1]});
    } else if (s.key == "vn") {
      numbers(s.rest, 3, 3, x, "vn", "x y z", line);
      d.vn.insert(d.vn.end(), x, x + 3);
    } else if (s.key == "f") {
      if (totalV == 0) continue;  // the error is that there are no vertices
      const std::size_t n = wordCount(s.rest, poll);
      if (n < 3) {
        if (d.shortFaces++ == 0) d.firstShortLine = line;
        continue;
      }
      if (n > 2147483647u) fail(line, "a face of more than 2^31 - 1 corners");
      const std::int64_t nv = static_cast<std::int64_t>(d.w.size());
      const std::int64_t nvt = static_cast<std::int64_t>(d.vt.size() / 2);
      const std::int64_t nvn = static_cast<std::int64_t>(d.vn.size() / 3);
      Words words(s.rest);
      for (std::string_view t = words.next(); !t.empty(); t = words.next()) {
        poll.step();
        // v, v/vt, v//vn, v/vt/vn: what lies before, between and after the slashes.
        const std::size_t a = t.find('/');
        const std::string_view pv = t.substr(0, a);
        std::string_view pt, pn;
        if (a != std::string_view::npos) {
          const std::string_view after = t.substr(a + 1);
          const std::size_t b = after.find('/');
          pt = after.substr(0, b);
          if (b != std::string_view::npos) pn = after.substr(b + 1, after.find('/', b + 1) - b - 1);
        }
        if (pv.empty()) fail(line, "a face corner has no vertex index");
        d.vi.push_back(cornerIndex(pv, t, nv, totalV, "vertex", line));
        d.ti.push_back(cornerIndex(pt, t, nvt, totalVt, "texture coordinate", line));
        d.ni.push_back(cornerIndex(pn, t, nvn, totalVn, "normal", line));
      }
      d.corners.push_back(static_cast<int>(n));
    } else if (ignored.insert(s.key).second) {
      if (d.ignored.size() < 10) d.ignored.emplace_back(s.key);
    }
  }
  // After the lines' own errors, as a file that is no OBJ file has them.
  if (totalV == 0) throw std::runtime_error("has no vertices ('v' lines): is it an OBJ file?");
  d.ignoredCount = ignored.size();
  return d;
}

}  // namespace io
}  // namespace rglvtk

#include "io/PlyReader.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>

#include "base/Memory.h"
#include "io/TextScan.h"

// rglvtk parses PLY files itself; VTK's vtkPLYReader is not used for them.
// That reader trusts its input (lines in fixed buffers, counts that
// allocate before anything is read, the vertices assumed to come first, a
// list read into a number's slot), and its header parser reads some
// headers differently from any check written in front of it ("1e1" is 10
// to one and 1 to the other, a blank line or a long one derails it). A
// check that another parser then disagrees with guarantees nothing, so
// here one parser decides everything, against the bytes really there.

namespace rglvtk {
namespace io {

namespace {

enum class Format { Ascii, BinaryLittle, BinaryBig };

struct Type {
  int size = 0;  // bytes in a binary file
  bool integer = true;
  bool isSigned = false;
};

// What the mesh takes from a vertex property.
enum Role { X, Y, Z, NX, NY, NZ, U, V, Red, Green, Blue, Alpha, Roles };
constexpr int kNoRole = -1;

struct Property {
  std::string name;
  bool list = false;
  Type count;  // a list's length
  Type value;
  int role = kNoRole;
  bool indices = false;  // the face's vertex indices
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> props;
};

struct Header {
  Format format = Format::Ascii;
  std::vector<Element> elements;
  std::size_t bodyStart = 0;
};

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error(what); }

std::string str(std::string_view s) { return std::string(s); }

// PLY's scalar types, under their old and new names.
bool scalarType(std::string_view t, Type& out) {
  struct T {
    const char* a;
    const char* b;
    Type type;
  };
  static const T types[] = {{"char", "int8", {1, true, true}},     {"uchar", "uint8", {1, true, false}},
                            {"short", "int16", {2, true, true}},   {"ushort", "uint16", {2, true, false}},
                            {"int", "int32", {4, true, true}},     {"uint", "uint32", {4, true, false}},
                            {"float", "float32", {4, false, true}}, {"double", "float64", {8, false, true}}};
  for (const T& x : types) {
    if (t == x.a || t == x.b) {
      out = x.type;
      return true;
    }
  }
  return false;
}

// A count as a PLY header must write it: decimal digits, nothing else
// (strtod would take "1e1" and "0x3", which other readers do not).
bool parseCount(std::string_view w, std::uint64_t& out) {
  if (w.empty() || w.size() > 10) return false;
  std::uint64_t n = 0;
  for (char c : w) {
    if (c < '0' || c > '9') return false;
    n = 10 * n + static_cast<std::uint64_t>(c - '0');
  }
  out = n;
  return n <= 2147483647u;
}

Header parseHeader(std::string_view bytes) {
  if (bytes.size() < 4 || bytes.substr(0, 3) != "ply" || (bytes[3] != '\n' && bytes[3] != '\r')) {
    fail("not a PLY file: it does not start with the line \"ply\"");
  }
  Header h;
  bool haveFormat = false;
  Lines lines(bytes);
  std::string_view line;
  lines.next(line);  // "ply"
  InterruptPoll poll;
  for (;;) {
    if (!lines.next(line)) fail("the PLY header has no \"end_header\" line (truncated file?)");
    poll.step();
    Words words(line);
    const std::string_view key = words.next();
    if (key.empty()) continue;
    if (key == "end_header") {
      // A binary body starts after the line's '\n'; without one there is none.
      if (lines.position() > bytes.size()) fail("the PLY header's \"end_header\" line has no line end (truncated file?)");
      break;
    }
    if (key == "comment" || key == "obj_info") continue;
    // At most 5 words after the keyword; one more means the line is wrong.
    std::string_view w[5];
    int n = 0;
    while (n < 5 && !(w[n] = words.next()).empty()) ++n;
    const bool more = !words.empty();
    const std::string where =
        "header line " + std::to_string(lines.number()) + " (\"" + excerpt(line, 60) + "\")";
    if (key == "format") {
      if (n != 2 || more) fail(where + ": expected \"format <type> <version>\"");
      Format f;
      if (w[0] == "ascii") f = Format::Ascii;
      else if (w[0] == "binary_little_endian") f = Format::BinaryLittle;
      else if (w[0] == "binary_big_endian") f = Format::BinaryBig;
      else fail(where + ": unknown format \"" + excerpt(w[0]) + "\"");
      if (haveFormat && f != h.format) fail(where + ": a second \"format\" line, with another format");
      h.format = f;
      haveFormat = true;
    } else if (key == "element") {
      if (n != 2 || more) fail(where + ": expected \"element <name> <count>\"");
      std::uint64_t count = 0;
      if (!parseCount(w[1], count)) {
        fail(where + ": the count must be a whole number from 0 to 2^31 - 1, in decimal digits");
      }
      h.elements.push_back(Element{str(w[0]), count, {}});
    } else if (key == "property") {
      if (h.elements.empty()) fail(where + ": a property before any element");
      Property p;
      if (n == 4 && !more && w[0] == "list") {
        if (!scalarType(w[1], p.count) || !p.count.integer) {
          fail(where + ": a list's count type must be an integer type, not \"" + excerpt(w[1]) + "\"");
        }
        if (!scalarType(w[2], p.value)) fail(where + ": unknown type \"" + excerpt(w[2]) + "\"");
        p.list = true;
        p.name = str(w[3]);
      } else if (n == 2 && !more && w[0] != "list") {
        if (!scalarType(w[0], p.value)) fail(where + ": unknown type \"" + excerpt(w[0]) + "\"");
        p.name = str(w[1]);
      } else {
        fail(where + ": expected \"property <type> <name>\" or \"property list <type> <type> <name>\"");
      }
      h.elements.back().props.push_back(p);
    } else {
      fail(where + ": unknown keyword \"" + excerpt(key) + "\"");
    }
  }
  if (!haveFormat) fail("the PLY header has no \"format\" line");
  h.bodyStart = lines.position();
  return h;
}

// Names the properties the mesh takes, and refuses what would make them
// ambiguous: the same one twice, a list where a number belongs.
void assignRoles(Header& h) {
  static const char* names[] = {"x", "y", "z", "nx", "ny", "nz", nullptr, nullptr, "red", "green", "blue", "alpha"};
  // Texture coordinates under the names writers give them; the first pair
  // the element has both of is taken.
  static const char* uv[][2] = {{"u", "v"}, {"s", "t"}, {"texture_u", "texture_v"}, {"texture_s", "texture_t"}};
  bool seenVertex = false, seenFace = false;
  for (Element& e : h.elements) {
    const bool vertex = e.name == "vertex", face = e.name == "face";
    if ((vertex && seenVertex) || (face && seenFace)) {
      fail("the PLY header declares the element '" + e.name + "' twice");
    }
    seenVertex = seenVertex || vertex;
    seenFace = seenFace || face;
    if (vertex) {
      auto find = [&](const char* name) -> Property* {
        Property* found = nullptr;
        for (Property& p : e.props) {
          if (p.name != name) continue;
          if (found != nullptr) fail(std::string("the PLY 'vertex' element declares the property '") + name + "' twice");
          if (p.list) fail(std::string("the PLY property 'vertex ") + name + "' must be a number, not a list");
          found = &p;
        }
        return found;
      };
      for (int r = 0; r < Roles; ++r) {
        if (names[r] == nullptr) continue;
        if (Property* p = find(names[r])) p->role = r;
      }
      for (const auto& pair : uv) {
        Property* u = find(pair[0]);
        Property* v = find(pair[1]);
        if (u != nullptr && v != nullptr) {
          u->role = U;
          v->role = V;
          break;
        }
      }
    }
    if (face) {
      Property* indices = nullptr;
      for (Property& p : e.props) {
        if (p.name != "vertex_indices" && p.name != "vertex_index") continue;
        if (indices != nullptr) fail("the PLY 'face' element declares its vertex indices twice");
        if (!p.list || !p.value.integer) {
          fail("the PLY property 'face " + p.name + "' must be a list of integers");
        }
        p.indices = true;
        indices = &p;
      }
      if (indices == nullptr) fail("the PLY 'face' element has no list property 'vertex_indices'");
    }
  }
}

// Small sizes in bytes, large ones as formatBytes() rounds them.
std::string bytesText(double n) {
  if (n < 1e6) return std::to_string(static_cast<long long>(n)) + " bytes";
  return formatBytes(n);
}

[[noreturn]] void tooFew(const Element& e, double need, double have) {
  std::ostringstream msg;
  msg << "the header declares " << e.count << " '" << excerpt(e.name) << "' elements, which need at least "
      << bytesText(need) << ", but only " << bytesText(have)
      << " follow the header (truncated file, or a wrong count)";
  fail(msg.str());
}

// An element's name and 1-based row, for messages.
std::string rowName(const Element& e, std::uint64_t row) { return excerpt(e.name) + " " + std::to_string(row + 1); }

// A number from a file for a message: whole when it is one.
std::string numberText(double v) {
  if (std::fabs(v) < 1e15 && v == std::floor(v)) return std::to_string(static_cast<long long>(v));
  std::ostringstream out;
  out << v;
  return out.str();
}

unsigned char colorByte(double v, const Type& t) {
  if (!t.integer) v *= 255;  // floating-point colours go from 0 to 1
  if (!(v > 0)) return 0;
  if (v >= 255) return 255;
  return static_cast<unsigned char>(std::lround(v));
}

// A float property read from text has a float's precision, as from a
// binary file.
double asStored(double v, const Type& t) {
  if (t.integer || t.size == 8 || std::isinf(v)) return v;
  if (std::fabs(v) > FLT_MAX) return v > 0 ? HUGE_VAL : -HUGE_VAL;
  return static_cast<double>(static_cast<float>(v));
}

// The bytes of a binary body, in the file's byte order, never read past `end`.
class BinaryBody {
 public:
  BinaryBody(const unsigned char* p, const unsigned char* end, bool big) : p_(p), end_(end), big_(big) {}
  std::size_t left() const { return static_cast<std::size_t>(end_ - p_); }
  void skip(std::size_t n) { p_ += n; }
  std::int64_t integer(const Type& t) {
    const std::uint64_t u = raw(t.size);
    if (t.isSigned && (u >> (8 * t.size - 1)) != 0) {
      return static_cast<std::int64_t>(u) - (std::int64_t(1) << (8 * t.size));
    }
    return static_cast<std::int64_t>(u);
  }
  double number(const Type& t) {
    if (t.integer) return static_cast<double>(integer(t));
    const std::uint64_t u = raw(t.size);
    if (t.size == 4) {
      const std::uint32_t u32 = static_cast<std::uint32_t>(u);
      float f;
      std::memcpy(&f, &u32, 4);
      return f;
    }
    double d;
    std::memcpy(&d, &u, 8);
    return d;
  }

 private:
  // Callers have checked that `size` bytes are left.
  std::uint64_t raw(int size) {
    std::uint64_t u = 0;
    for (int i = 0; i < size; ++i) u = (u << 8) | p_[big_ ? i : size - 1 - i];
    p_ += size;
    return u;
  }
  const unsigned char* p_;
  const unsigned char* end_;
  bool big_;
};

class MeshBuilder {
 public:
  explicit MeshBuilder(const Header& h) {
    for (const Element& e : h.elements) {
      if (e.name != "vertex") continue;
      vertex_ = &e;
      for (const Property& p : e.props) {
        if (p.role != kNoRole) has_[p.role] = true;
        if (p.role >= Red && p.role <= Alpha) colorType_[p.role - Red] = p.value;
      }
    }
    if (vertex_ == nullptr) fail("the PLY file has no 'vertex' element");
    for (int r : {X, Y, Z}) {
      if (!has_[r]) fail(std::string("the PLY 'vertex' element has no property '") + "xyz"[r] + "'");
    }
    normals_ = has_[NX] && has_[NY] && has_[NZ];
    uv_ = has_[U] && has_[V];
    colors_ = has_[Red] && has_[Green] && has_[Blue] ? (has_[Alpha] ? 4 : 3) : 0;
    mesh_.colorComponents = colors_;
  }

  std::uint64_t vertexCount() const { return vertex_->count; }

  // Called once the bytes are known to hold the vertices.
  void reserveVertices() {
    const double n = static_cast<double>(vertex_->count);
    requireMemory(n * (24.0 + (normals_ ? 24 : 0) + (uv_ ? 16 : 0) + colors_),
                  formatCount(n) + " PLY vertices");
    const std::size_t k = static_cast<std::size_t>(vertex_->count);
    mesh_.points.reserve(3 * k);
    if (normals_) mesh_.normals.reserve(3 * k);
    if (uv_) mesh_.texcoords.reserve(2 * k);
    if (colors_) mesh_.colors.reserve(colors_ * k);
  }

  double* slots() { return slots_; }

  void addVertex() {
    mesh_.points.insert(mesh_.points.end(), {slots_[X], slots_[Y], slots_[Z]});
    if (normals_) mesh_.normals.insert(mesh_.normals.end(), {slots_[NX], slots_[NY], slots_[NZ]});
    if (uv_) mesh_.texcoords.insert(mesh_.texcoords.end(), {slots_[U], slots_[V]});
    for (int c = 0; c < colors_; ++c) mesh_.colors.push_back(colorByte(slots_[Red + c], colorType_[c]));
  }

  // A vertex index of a face, checked against the declared vertex count
  // (the vertices may come after the faces).
  void addCorner(double v, const Element& e, std::uint64_t row) {
    if (!(v >= 0 && v < static_cast<double>(vertex_->count)) || v != std::floor(v)) {
      fail(rowName(e, row) + " refers to vertex index " + numberText(v) + ", but the file has " +
           std::to_string(vertex_->count) + " vertices (0-based)");
    }
    corners_.push_back(static_cast<int>(v));
  }

  void endFace() {
    const std::size_t k = corners_.size();
    if (k == 4) {
      mesh_.quads.insert(mesh_.quads.end(), corners_.begin(), corners_.end());
    } else {
      for (std::size_t j = 1; j + 1 < k; ++j) {
        mesh_.triangles.insert(mesh_.triangles.end(), {corners_[0], corners_[j], corners_[j + 1]});
      }
    }
    corners_.clear();
  }

  PlyMesh take() { return std::move(mesh_); }

 private:
  const Element* vertex_ = nullptr;
  bool has_[Roles] = {};
  Type colorType_[4];
  bool normals_ = false, uv_ = false;
  int colors_ = 0;
  double slots_[Roles] = {};
  std::vector<int> corners_;
  PlyMesh mesh_;
};

void readBinary(const Header& h, std::string_view bytes, MeshBuilder& mesh) {
  const auto* start = reinterpret_cast<const unsigned char*>(bytes.data());
  BinaryBody body(start + h.bodyStart, start + bytes.size(), h.format == Format::BinaryBig);
  InterruptPoll poll;
  for (const Element& e : h.elements) {
    if (e.props.empty()) continue;  // rows of no bytes, however many
    double minRow = 0;
    bool fixed = true;
    for (const Property& p : e.props) {
      minRow += p.list ? p.count.size : p.value.size;
      fixed = fixed && !p.list;
    }
    const double left = static_cast<double>(body.left());
    const double need = static_cast<double>(e.count) * minRow;
    if (need > left) tooFew(e, need, left);
    const bool isVertex = e.name == "vertex";  // one of each, assignRoles() made sure
    const bool isFace = e.name == "face";
    if (fixed && !isVertex) {
      body.skip(static_cast<std::size_t>(need));
      continue;
    }
    if (isVertex) mesh.reserveVertices();
    double* slots = mesh.slots();
    for (std::uint64_t row = 0; row < e.count; ++row) {
      poll.step();
      for (const Property& p : e.props) {
        if (!p.list) {
          if (body.left() < static_cast<std::size_t>(p.value.size)) {
            fail("the file ends inside " + rowName(e, row) + " (truncated file)");
          }
          const double v = body.number(p.value);
          if (p.role != kNoRole) slots[p.role] = v;
          continue;
        }
        if (body.left() < static_cast<std::size_t>(p.count.size)) {
          fail("the file ends inside " + rowName(e, row) + " (truncated file)");
        }
        const std::int64_t n = body.integer(p.count);
        if (n < 0 || static_cast<double>(n) * p.value.size > static_cast<double>(body.left())) {
          fail(rowName(e, row) + ": its list '" + excerpt(p.name) + "' has " + std::to_string(n) +
               " entries, more than the rest of the file holds (truncated or corrupt file)");
        }
        if (isFace && p.indices) {
          for (std::int64_t k = 0; k < n; ++k) mesh.addCorner(static_cast<double>(body.integer(p.value)), e, row);
        } else {
          body.skip(static_cast<std::size_t>(n) * p.value.size);
        }
      }
      if (isVertex) mesh.addVertex();
      if (isFace) mesh.endFace();
    }
  }
}

void readAscii(const Header& h, std::string_view bytes, MeshBuilder& mesh) {
  Lines lines(bytes, h.bodyStart);
  InterruptPoll poll;
  for (const Element& e : h.elements) {
    // An element of no properties has nothing on its lines, blank ones
    // are skipped: it takes no lines, whatever its count.
    if (e.props.empty()) continue;
    // Each value takes a character and a separator at least.
    const double minRow = 2.0 * static_cast<double>(e.props.size());
    const double left = static_cast<double>(bytes.size() - std::min(bytes.size(), lines.position()));
    const double need = static_cast<double>(e.count) * minRow;
    if (need > left + 1) tooFew(e, need, left);
    const bool isVertex = e.name == "vertex";
    const bool isFace = e.name == "face";
    if (isVertex) mesh.reserveVertices();
    double* slots = mesh.slots();
    for (std::uint64_t row = 0; row < e.count; ++row) {
      poll.step();
      std::string_view line;
      Words words(line);
      do {
        if (!lines.next(line)) {
          fail("the file ends before " + rowName(e, row) + " of " + std::to_string(e.count) +
               " (truncated file, or a wrong count in the header)");
        }
        words = Words(line);
      } while (words.empty());
      // Built only for an error: a string per row would cost more than the row.
      auto where = [&] { return rowName(e, row) + " (body line " + std::to_string(lines.number()) + ")"; };
      auto number = [&](const Property& p, const char* what) {
        const std::string_view w = words.next();
        if (w.empty()) fail(where() + ": too few values on the line");
        double v = 0;
        if (!parseDouble(w, v)) fail(where() + ": \"" + excerpt(w, 30) + "\" is not " + what);
        return asStored(v, p.value);
      };
      for (const Property& p : e.props) {
        if (!p.list) {
          const double v = number(p, "a number");
          if (p.role != kNoRole) slots[p.role] = v;
          continue;
        }
        const double n = number(p, "a list count");
        auto mismatch = [&] {
          fail(where() + ": the list '" + excerpt(p.name) + "' has a count that does not match its values");
        };
        if (!(n >= 0) || n != std::floor(n) || n > static_cast<double>(line.size())) mismatch();
        for (double k = 0; k < n; ++k) {
          if (words.empty()) mismatch();
          const double v = number(p, "a number");
          if (isFace && p.indices) mesh.addCorner(v, e, row);
        }
      }
      if (!words.empty()) fail(where() + ": more values than the header declares for a '" + excerpt(e.name) + "'");
      if (isVertex) mesh.addVertex();
      if (isFace) mesh.endFace();
    }
  }
}

}  // namespace

PlyMesh readPly(std::string_view bytes) {
  Header h = parseHeader(bytes);
  assignRoles(h);
  MeshBuilder mesh(h);
  if (h.format == Format::Ascii) readAscii(h, bytes, mesh);
  else readBinary(h, bytes, mesh);
  return mesh.take();
}

}  // namespace io
}  // namespace rglvtk

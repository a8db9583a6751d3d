#include "vtk/PlyReader.h"

#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "base/Memory.h"

namespace rglvtk {
namespace vtk {

namespace {

enum class Format { Ascii, BinaryLittle, BinaryBig };

struct Property {
  std::string name;
  bool list = false;
  int countSize = 0;       // bytes of a list's count
  bool countSigned = false;
  int size = 0;            // bytes of a value
  bool isInteger = true;
  bool isSigned = false;
};

struct Element {
  std::string name;
  double count = 0;
  std::vector<Property> props;
};

struct Header {
  Format format = Format::Ascii;
  std::vector<Element> elements;
  std::size_t bodyStart = 0;
};

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error(what); }

// PLY's scalar types, old and new names: size, integer, signed.
bool scalarType(const std::string& t, Property& p) {
  struct T { const char* a; const char* b; int size; bool integer; bool sign; };
  static const T types[] = {{"char", "int8", 1, true, true},    {"uchar", "uint8", 1, true, false},
                            {"short", "int16", 2, true, true},  {"ushort", "uint16", 2, true, false},
                            {"int", "int32", 4, true, true},    {"uint", "uint32", 4, true, false},
                            {"float", "float32", 4, false, true}, {"double", "float64", 8, false, true}};
  for (const T& x : types) {
    if (t == x.a || t == x.b) {
      p.size = x.size;
      p.isInteger = x.integer;
      p.isSigned = x.sign;
      return true;
    }
  }
  return false;
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

Header parseHeader(const std::string& bytes) {
  if (bytes.compare(0, 3, "ply") != 0 || bytes.size() < 4 || (bytes[3] != '\n' && bytes[3] != '\r')) {
    fail("not a PLY file: it does not start with the line \"ply\"");
  }
  Header h;
  bool haveFormat = false;
  std::size_t pos = 0;
  int lineNo = 0;
  for (;;) {
    const std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) fail("the PLY header has no \"end_header\" line (truncated file?)");
    std::string line = bytes.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos = end + 1;
    ++lineNo;
    const std::vector<std::string> w = words(line);
    if (w.empty() || lineNo == 1) continue;
    const std::string where = "header line " + std::to_string(lineNo) + " (\"" + line.substr(0, 60) + "\")";
    if (w[0] == "end_header") break;
    if (w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "format") {
      if (w.size() != 3) fail(where + ": expected \"format <type> <version>\"");
      if (w[1] == "ascii") h.format = Format::Ascii;
      else if (w[1] == "binary_little_endian") h.format = Format::BinaryLittle;
      else if (w[1] == "binary_big_endian") h.format = Format::BinaryBig;
      else fail(where + ": unknown format \"" + w[1] + "\"");
      haveFormat = true;
    } else if (w[0] == "element") {
      if (w.size() != 3) fail(where + ": expected \"element <name> <count>\"");
      char* stop = nullptr;
      const double n = std::strtod(w[2].c_str(), &stop);
      if (*stop != '\0' || !(n >= 0) || n != std::floor(n) || n > 2147483647.0) {
        fail(where + ": the count must be a whole number from 0 to 2^31 - 1");
      }
      h.elements.push_back(Element{w[1], n, {}});
    } else if (w[0] == "property") {
      if (h.elements.empty()) fail(where + ": a property before any element");
      Property p;
      if (w.size() == 5 && w[1] == "list") {
        Property count;
        if (!scalarType(w[2], count) || !count.isInteger) {
          fail(where + ": a list's count type must be an integer type, not \"" + w[2] + "\"");
        }
        if (!scalarType(w[3], p)) fail(where + ": unknown type \"" + w[3] + "\"");
        p.list = true;
        p.countSize = count.size;
        p.countSigned = count.isSigned;
        p.name = w[4];
      } else if (w.size() == 3) {
        if (!scalarType(w[1], p)) fail(where + ": unknown type \"" + w[1] + "\"");
        p.name = w[2];
      } else {
        fail(where + ": expected \"property <type> <name>\" or \"property list <type> <type> <name>\"");
      }
      h.elements.back().props.push_back(p);
    } else {
      fail(where + ": unknown keyword \"" + w[0] + "\"");
    }
  }
  if (!haveFormat) fail("the PLY header has no \"format\" line");
  h.bodyStart = pos;
  return h;
}

// Decodes an integer of `size` bytes at `p` in the file's byte order.
double readInteger(const char* p, int size, bool isSigned, bool big) {
  std::uint64_t u = 0;
  for (int i = 0; i < size; ++i) {
    const unsigned char b = static_cast<unsigned char>(p[big ? i : size - 1 - i]);
    u = (u << 8) | b;
  }
  if (isSigned && size < 8 && (u >> (8 * size - 1)) != 0) {
    return static_cast<double>(static_cast<std::int64_t>(u) - (std::int64_t(1) << (8 * size)));
  }
  return static_cast<double>(u);
}

bool isFaceIndexList(const Element& e, const Property& p) {
  return e.name == "face" && p.list && p.name == "vertex_indices";
}

// VTK's reader copies a face's corners into a fixed array of this size.
constexpr double maxFaceCorners = 256;

// What VTK's reader assumes of the header without checking: it reads the
// properties it knows by name as scalars (a list there is read into a
// scalar's slot), a face's corners from 'vertex_indices' (without it, it
// frees an uninitialised pointer), and it finds an element or property by
// its first name only.
void checkWhatVtkAssumes(const Header& h) {
  static const char* scalars[] = {"x", "y", "z", "nx", "ny", "nz", "u", "v", "texture_u",
                                  "texture_v", "red", "green", "blue", "alpha", "intensity"};
  for (std::size_t i = 0; i < h.elements.size(); ++i) {
    const Element& e = h.elements[i];
    for (std::size_t j = 0; j < i; ++j) {
      if (h.elements[j].name == e.name) fail("the PLY header declares the element '" + e.name + "' twice");
    }
    for (std::size_t k = 0; k < e.props.size(); ++k) {
      const Property& p = e.props[k];
      for (std::size_t j = 0; j < k; ++j) {
        if (e.props[j].name == p.name) {
          fail("the PLY element '" + e.name + "' declares the property '" + p.name + "' twice");
        }
      }
      if (e.name != "vertex" && e.name != "face") continue;
      for (const char* name : scalars) {
        if (p.name == name && p.list) {
          fail("the PLY property '" + e.name + " " + p.name + "' must be a number, not a list");
        }
      }
      if ((p.name == "vertex_indices" || p.name == "texcoord") && e.name == "face" && !p.list) {
        fail("the PLY property 'face " + p.name + "' must be a list");
      }
    }
    if (e.name == "face" && std::none_of(e.props.begin(), e.props.end(), [&](const Property& p) {
          return isFaceIndexList(e, p);
        })) {
      fail("the PLY 'face' element has no list property 'vertex_indices' (the name VTK's reader needs)");
    }
  }
}

double vertexCount(const Header& h) {
  for (const Element& e : h.elements) if (e.name == "vertex") return e.count;
  return 0;
}

void checkIndex(double v, double nVertices, const Element& e, double row) {
  if (!(v >= 0 && v < nVertices)) {
    std::ostringstream msg;
    msg << e.name << " " << static_cast<long long>(row) + 1 << " refers to vertex index "
        << static_cast<long long>(v) << ", but the file has " << static_cast<long long>(nVertices)
        << " vertices (0-based)";
    fail(msg.str());
  }
}

// A face's texture coordinates (a 'texcoord' list) are read two per
// corner, without looking at the list's length.
struct CornerCounts {
  double indices = -1;
  double texcoords = -1;
  void note(const Element& e, const Property& p, double n) {
    if (e.name != "face") return;
    if (p.name == "vertex_indices") indices = n;
    if (p.name == "texcoord") texcoords = n;
  }
  void check(double row) const {
    if (texcoords >= 0 && indices >= 0 && texcoords != 2 * indices) {
      std::ostringstream msg;
      msg << "face " << static_cast<long long>(row) + 1 << " has " << static_cast<long long>(indices)
          << " corners but " << static_cast<long long>(texcoords)
          << " texture coordinates (2 per corner are needed)";
      fail(msg.str());
    }
  }
};

std::string tooManyCorners(double row, double n) {
  std::ostringstream msg;
  msg << "face " << static_cast<long long>(row) + 1 << " has " << static_cast<long long>(n)
      << " corners; VTK's PLY reader takes at most " << maxFaceCorners;
  return msg.str();
}

// Small sizes in bytes, large ones as formatBytes() rounds them.
std::string bytesText(double n) {
  if (n < 1e6) return std::to_string(static_cast<long long>(n)) + " bytes";
  return formatBytes(n);
}

std::string tooFew(const Element& e, double need, double have) {
  std::ostringstream msg;
  msg << "the header declares " << static_cast<long long>(e.count) << " '" << e.name
      << "' elements, which need at least " << bytesText(need) << ", but only "
      << bytesText(have) << " follow the header (truncated file, or a wrong count)";
  return msg.str();
}

void walkBinary(const Header& h, const std::string& bytes) {
  const bool big = h.format == Format::BinaryBig;
  const double nVertices = vertexCount(h);
  std::size_t pos = h.bodyStart;
  for (const Element& e : h.elements) {
    double minRow = 0;
    for (const Property& p : e.props) minRow += p.list ? p.countSize : p.size;
    const double left = static_cast<double>(bytes.size() - pos);
    if (e.count * minRow > left) fail(tooFew(e, e.count * minRow, left));
    for (double row = 0; row < e.count; ++row) {
      CornerCounts corners;
      for (const Property& p : e.props) {
        if (!p.list) {
          if (pos + p.size > bytes.size()) fail(tooFew(e, e.count * minRow, left));
          pos += p.size;
          continue;
        }
        if (pos + p.countSize > bytes.size()) fail(tooFew(e, e.count * minRow, left));
        const double n = readInteger(bytes.data() + pos, p.countSize, p.countSigned, big);
        pos += p.countSize;
        corners.note(e, p, n);
        if (n < 0 || n * p.size > static_cast<double>(bytes.size() - pos)) {
          std::ostringstream msg;
          msg << e.name << " " << static_cast<long long>(row) + 1 << ": its list '" << p.name
              << "' has " << static_cast<long long>(n)
              << " entries, more than the rest of the file holds (truncated or corrupt file)";
          fail(msg.str());
        }
        if (isFaceIndexList(e, p)) {
          if (!p.isInteger) fail("face vertex indices must be integers");
          if (n > maxFaceCorners) fail(tooManyCorners(row, n));
          for (double k = 0; k < n; ++k) {
            checkIndex(readInteger(bytes.data() + pos, p.size, p.isSigned, big), nVertices, e, row);
            pos += p.size;
          }
        } else {
          pos += static_cast<std::size_t>(n) * p.size;
        }
      }
      corners.check(row);
    }
  }
}

void walkAscii(const Header& h, const std::string& bytes) {
  const double nVertices = vertexCount(h);
  std::size_t pos = h.bodyStart;
  double lineNo = 0;
  for (const Element& e : h.elements) {
    const double minRow = 2.0 * static_cast<double>(e.props.size());
    const double left = static_cast<double>(bytes.size() - pos);
    if (e.count * minRow > left + 1) fail(tooFew(e, e.count * minRow, left));
    for (double row = 0; row < e.count; ++row) {
      if (pos >= bytes.size()) fail(tooFew(e, e.count * minRow, left));
      CornerCounts corners;
      std::size_t end = bytes.find('\n', pos);
      if (end == std::string::npos) end = bytes.size();
      const std::string line = bytes.substr(pos, end - pos);
      pos = end + 1;
      ++lineNo;
      std::ostringstream where;
      where << e.name << " " << static_cast<long long>(row) + 1 << " (body line "
            << static_cast<long long>(lineNo) << ")";
      // VTK's ASCII parser reads a line into a fixed buffer.
      if (line.size() > 4000) fail(where.str() + " is longer than 4000 characters");
      const std::vector<std::string> w = words(line);
      std::size_t k = 0;
      auto number = [&](const char* what) {
        if (k >= w.size()) fail(where.str() + ": too few values on the line");
        char* stop = nullptr;
        const double v = std::strtod(w[k].c_str(), &stop);
        if (*stop != '\0' || std::isnan(v)) {
          fail(where.str() + ": \"" + w[k].substr(0, 30) + "\" is not " + what);
        }
        ++k;
        return v;
      };
      for (const Property& p : e.props) {
        if (!p.list) {
          number("a number");
          continue;
        }
        const double n = number("a list count");
        corners.note(e, p, n);
        if (n < 0 || n != std::floor(n) || n > static_cast<double>(w.size() - k)) {
          fail(where.str() + ": the list '" + p.name + "' has a count that does not match its values");
        }
        if (isFaceIndexList(e, p) && n > maxFaceCorners) fail(tooManyCorners(row, n));
        for (double i = 0; i < n; ++i) {
          const double v = number("a number");
          if (isFaceIndexList(e, p)) checkIndex(v, nVertices, e, row);
        }
      }
      corners.check(row);
    }
  }
}

// Turns VTK's error events during the read into one exception afterwards.
class ErrorCatcher : public vtkCommand {
 public:
  static ErrorCatcher* New() { return new ErrorCatcher; }
  void Execute(vtkObject*, unsigned long, void* data) override {
    if (message.empty() && data != nullptr) message = static_cast<const char*>(data);
  }
  std::string message;
};

}  // namespace

PlyMesh readPly(const std::string& bytes) {
  const Header h = parseHeader(bytes);
  const Element* vertex = nullptr;
  for (const Element& e : h.elements) if (e.name == "vertex") vertex = &e;
  if (vertex == nullptr) fail("the PLY file has no 'vertex' element");
  for (const char* axis : {"x", "y", "z"}) {
    if (std::none_of(vertex->props.begin(), vertex->props.end(),
                     [&](const Property& p) { return p.name == axis && !p.list; })) {
      fail(std::string("the PLY 'vertex' element has no property '") + axis + "'");
    }
  }
  checkWhatVtkAssumes(h);
  if (h.format == Format::Ascii) walkAscii(h, bytes);
  else walkBinary(h, bytes);
  requireMemory(vertex->count * 8.0 * 12.0, formatCount(vertex->count) + " PLY vertices");

  vtkNew<vtkPLYReader> reader;
  vtkNew<ErrorCatcher> catcher;
  reader->AddObserver(vtkCommand::ErrorEvent, catcher);
  reader->ReadFromInputStringOn();
  reader->SetInputString(bytes);
  reader->Update();
  if (!catcher->message.empty()) fail("VTK's PLY reader: " + catcher->message);
  vtkPolyData* poly = reader->GetOutput();
  if (poly == nullptr || poly->GetPoints() == nullptr) {
    if (vertex->count == 0) return PlyMesh{};
    fail("VTK's PLY reader returned no points");
  }

  PlyMesh mesh;
  const vtkIdType n = poly->GetNumberOfPoints();
  mesh.points.resize(3 * static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i) poly->GetPoint(i, &mesh.points[3 * i]);

  vtkCellArray* polys = poly->GetPolys();
  if (polys != nullptr) {
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c) {
      polys->GetCellAtId(c, ids);
      const vtkIdType k = ids->GetNumberOfIds();
      for (vtkIdType j = 0; j < k; ++j) {
        if (ids->GetId(j) < 0 || ids->GetId(j) >= n) fail("a face refers to a vertex that does not exist");
      }
      auto id = [&](vtkIdType j) { return static_cast<int>(ids->GetId(j)); };
      if (k == 4) {
        for (vtkIdType j = 0; j < 4; ++j) mesh.quads.push_back(id(j));
      } else {
        for (vtkIdType j = 1; j + 1 < k; ++j) {
          mesh.triangles.push_back(id(0));
          mesh.triangles.push_back(id(j));
          mesh.triangles.push_back(id(j + 1));
        }
      }
    }
  }

  vtkPointData* pd = poly->GetPointData();
  if (vtkDataArray* normals = pd->GetNormals(); normals != nullptr && normals->GetNumberOfComponents() == 3) {
    mesh.normals.resize(3 * static_cast<std::size_t>(n));
    for (vtkIdType i = 0; i < n; ++i) normals->GetTuple(i, &mesh.normals[3 * i]);
  }
  if (vtkDataArray* tc = pd->GetTCoords(); tc != nullptr && tc->GetNumberOfComponents() == 2) {
    mesh.texcoords.resize(2 * static_cast<std::size_t>(n));
    for (vtkIdType i = 0; i < n; ++i) tc->GetTuple(i, &mesh.texcoords[2 * i]);
  }
  if (vtkDataArray* rgb = pd->GetScalars(); rgb != nullptr &&
      (rgb->GetNumberOfComponents() == 3 || rgb->GetNumberOfComponents() == 4)) {
    const int m = rgb->GetNumberOfComponents();
    mesh.colorComponents = m;
    mesh.colors.resize(static_cast<std::size_t>(m) * n);
    for (vtkIdType i = 0; i < n; ++i) {
      for (int c = 0; c < m; ++c) {
        const double v = rgb->GetComponent(i, c);
        mesh.colors[m * i + c] = static_cast<unsigned char>(std::clamp(v, 0.0, 255.0));
      }
    }
  }
  return mesh;
}

}  // namespace vtk
}  // namespace rglvtk

// The raw-VTK reference for inst/bench/bench.R: the same scenes as the R
// cases, written straight against VTK the way a VTK user would, with no R,
// no scene database and no device layer. bench.R compiles it against the same
// VTK as the package and runs one case per process:
//
//   rawvtk CASE DATADIR OUTDIR
//
// CASE is points, spheres, surface, translucent, orbit, open or memory. It
// prints `phase=seconds` lines (build, render, turn, snapshot; orbit: frames;
// open: open; memory: bytes) that bench.R collects.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <vtkActor.h>
#include <vtkAutoInit.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLSphereMapper.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt32Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

VTK_MODULE_INIT(vtkRenderingOpenGL2);

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::vector<double> readDoubles(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw std::runtime_error("cannot read " + path);
  const std::streamsize bytes = in.tellg();
  in.seekg(0);
  std::vector<double> v(static_cast<std::size_t>(bytes) / sizeof(double));
  in.read(reinterpret_cast<char*>(v.data()), bytes);
  return v;
}

long peakRssBytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      long kb = 0;
      status >> kb;
      return kb * 1024;
    }
  }
  return -1;
}

struct Window {
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  Window() {
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(800, 800);
    window->AddRenderer(renderer);
    renderer->SetBackground(1, 1, 1);
  }
  void render() {
    window->Render();
    window->WaitForCompletion();
  }
  // VTK's documented way to a PNG: re-render, read back, vtkPNGWriter with its
  // default compression.
  void png(const std::string& path) {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->ReadFrontBufferOff();
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputConnection(grab->GetOutputPort());
    writer->SetFileName(path.c_str());
    writer->Write();
  }
};

vtkSmartPointer<vtkPoints> pointsFrom(const std::vector<double>& x, const std::vector<double>& y,
                                      const std::vector<double>& z) {
  vtkNew<vtkDoubleArray> xyz;
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(static_cast<vtkIdType>(x.size()));
  double* p = xyz->GetPointer(0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    p[3 * i] = x[i];
    p[3 * i + 1] = y[i];
    p[3 * i + 2] = z[i];
  }
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(xyz);
  return points;
}

vtkSmartPointer<vtkCellArray> vertexCells(vtkIdType n) {
  vtkNew<vtkTypeInt32Array> connectivity;
  connectivity->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i) connectivity->SetValue(i, static_cast<int>(i));
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(1, connectivity);
  return cells;
}

// The case's data, read before the clock starts: it stands for R's vectors.
struct Data {
  std::vector<double> x, y, z, r, rgb;
  Data(const std::string& dir, const std::string& name) {
    const std::string stem = dir + "/" + (name == "translucent" ? "surface" : name) + "-";
    x = readDoubles(stem + "x.bin");
    y = readDoubles(stem + "y.bin");
    z = readDoubles(stem + "z.bin");
    if (name == "spheres") {
      r = readDoubles(stem + "r.bin");
      rgb = readDoubles(stem + "rgb.bin");  // n x 3, column-major, 0..1
    }
  }
};

vtkSmartPointer<vtkActor> pointsActor(const Data& d) {
  const auto& x = d.x;
  const auto& y = d.y;
  const auto& z = d.z;
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pointsFrom(x, y, z));
  poly->SetVerts(vertexCells(static_cast<vtkIdType>(x.size())));
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0, 0, 1);
  actor->GetProperty()->SetPointSize(1);
  return actor;
}

vtkSmartPointer<vtkActor> spheresActor(const Data& d) {
  const auto& x = d.x;
  const auto& y = d.y;
  const auto& z = d.z;
  const auto& r = d.r;
  const auto& rgb = d.rgb;
  const std::size_t n = x.size();
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pointsFrom(x, y, z));
  poly->SetVerts(vertexCells(static_cast<vtkIdType>(n)));
  vtkNew<vtkFloatArray> radius;
  radius->SetName("radius");
  radius->SetNumberOfValues(static_cast<vtkIdType>(n));
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("colors");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(static_cast<vtkIdType>(n));
  for (std::size_t i = 0; i < n; ++i) {
    radius->SetValue(static_cast<vtkIdType>(i), static_cast<float>(r[i]));
    for (int c = 0; c < 3; ++c) {
      colors->SetValue(static_cast<vtkIdType>(3 * i + c),
                       static_cast<unsigned char>(std::lround(255 * rgb[c * n + i])));
    }
  }
  poly->GetPointData()->AddArray(radius);
  poly->GetPointData()->SetScalars(colors);
  vtkNew<vtkOpenGLSphereMapper> mapper;
  mapper->SetInputData(poly);
  mapper->SetScaleArray("radius");
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

// A height field z[i + nx * j] over x[i], y[j] as shared vertices and quads,
// with area-weighted vertex normals (what vtkPolyDataNormals would give
// without feature splitting, computed directly).
vtkSmartPointer<vtkActor> surfaceActor(const std::vector<double>& x, const std::vector<double>& y,
                                       const std::vector<double>& z, double opacity) {
  const std::size_t nx = x.size(), ny = y.size();
  vtkNew<vtkDoubleArray> xyz;
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(static_cast<vtkIdType>(nx * ny));
  double* p = xyz->GetPointer(0);
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i < nx; ++i) {
      const std::size_t k = i + nx * j;
      p[3 * k] = x[i];
      p[3 * k + 1] = z[k];
      p[3 * k + 2] = y[j];
    }
  }
  vtkNew<vtkPoints> points;
  points->SetData(xyz);
  const std::size_t nq = (nx - 1) * (ny - 1);
  vtkNew<vtkTypeInt32Array> connectivity;
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(4 * nq));
  int* c = connectivity->GetPointer(0);
  std::vector<float> normals(3 * nx * ny, 0.0f);
  std::size_t q = 0;
  for (std::size_t j = 0; j + 1 < ny; ++j) {
    for (std::size_t i = 0; i + 1 < nx; ++i, ++q) {
      const int v[4] = {static_cast<int>(i + nx * j), static_cast<int>(i + 1 + nx * j),
                        static_cast<int>(i + 1 + nx * (j + 1)), static_cast<int>(i + nx * (j + 1))};
      for (int k = 0; k < 4; ++k) c[4 * q + k] = v[k];
      const double* a = p + 3 * v[0];
      const double* b = p + 3 * v[1];
      const double* d = p + 3 * v[3];
      const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
      const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                           u[0] * w[1] - u[1] * w[0]};
      for (int k = 0; k < 4; ++k) {
        for (int e = 0; e < 3; ++e) normals[3 * v[k] + e] += static_cast<float>(n[e]);
      }
    }
  }
  for (std::size_t k = 0; k < nx * ny; ++k) {
    float* n = &normals[3 * k];
    const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len > 0) {
      n[0] /= len;
      n[1] /= len;
      n[2] /= len;
    }
  }
  vtkNew<vtkFloatArray> normalArray;
  normalArray->SetName("normals");
  normalArray->SetNumberOfComponents(3);
  normalArray->SetNumberOfTuples(static_cast<vtkIdType>(nx * ny));
  std::copy(normals.begin(), normals.end(), normalArray->GetPointer(0));
  vtkNew<vtkCellArray> polys;
  polys->SetData(4, connectivity);
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetPolys(polys);
  poly->GetPointData()->SetNormals(normalArray);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.2, 0.6, 0.2);
  actor->GetProperty()->SetOpacity(opacity);
  actor->GetProperty()->SetSpecular(0.3);
  actor->GetProperty()->SetSpecularPower(30);
  return actor;
}

// build, first render, re-render after a 1 degree turn, one PNG.
void sceneCase(const std::string& name, const std::string& data, const std::string& out) {
  const Data d(data, name);
  Window w;
  const auto t0 = Clock::now();
  vtkSmartPointer<vtkActor> actor;
  if (name == "points") {
    actor = pointsActor(d);
  } else if (name == "spheres") {
    actor = spheresActor(d);
  } else {
    const bool translucent = name == "translucent";
    if (translucent) {
      w.renderer->SetUseDepthPeeling(1);
      w.renderer->SetMaximumNumberOfPeels(8);
      w.renderer->SetOcclusionRatio(0);
      w.window->SetAlphaBitPlanes(1);
    }
    actor = surfaceActor(d.x, d.y, d.z, translucent ? 0.5 : 1.0);
  }
  w.renderer->AddActor(actor);
  w.renderer->ResetCamera();
  const double build = since(t0);
  auto t = Clock::now();
  w.render();
  const double render = since(t);
  t = Clock::now();
  w.renderer->GetActiveCamera()->Azimuth(1);
  w.render();
  const double turn = since(t);
  t = Clock::now();
  w.png(out + "/rawvtk-" + name + ".png");
  const double snapshot = since(t);
  std::printf("build=%.6f\nrender=%.6f\nturn=%.6f\nsnapshot=%.6f\n", build, render, turn,
              snapshot);
}

void orbitCase(const std::string& data, const std::string& out) {
  Window w;
  const auto volcano = readDoubles(data + "/volcano-z.bin");
  const std::size_t nx = 87, ny = 61;
  std::vector<double> x(nx), y(ny);
  for (std::size_t i = 0; i < nx; ++i) x[i] = 10.0 * i;
  for (std::size_t j = 0; j < ny; ++j) y[j] = 10.0 * j;
  std::vector<double> z(volcano.size());
  for (std::size_t k = 0; k < z.size(); ++k) z[k] = 2.0 * volcano[k];
  w.renderer->AddActor(surfaceActor(x, y, z, 1.0));
  w.renderer->ResetCamera();
  const auto t0 = Clock::now();
  char file[64];
  for (int frame = 0; frame < 360; ++frame) {
    w.renderer->GetActiveCamera()->Azimuth(1);
    std::snprintf(file, sizeof file, "/orbit-%03d.png", frame);
    w.png(out + file);
  }
  std::printf("frames=%.6f\n", since(t0));
}

void openCase(const std::string& out) {
  const auto t0 = Clock::now();
  Window w;
  w.render();
  w.png(out + "/rawvtk-open.png");
  std::printf("open=%.6f\n", since(t0));
}

void memoryCase(const std::string& data, const std::string& out) {
  // The data as read stands for R's own vectors; everything after is VTK's.
  const auto x = readDoubles(data + "/memory-x.bin");
  const auto y = readDoubles(data + "/memory-y.bin");
  const auto z = readDoubles(data + "/memory-z.bin");
  Window w;
  w.png(out + "/rawvtk-memory-empty.png");  // the GL context, before the baseline
  const long before = peakRssBytes();
  {
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(pointsFrom(x, y, z));
    poly->SetVerts(vertexCells(static_cast<vtkIdType>(x.size())));
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(poly);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0, 0, 1);
    w.renderer->AddActor(actor);
    w.renderer->ResetCamera();
    w.png(out + "/rawvtk-memory.png");
  }
  std::printf("bytes=%ld\n", peakRssBytes() - before);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: rawvtk CASE DATADIR OUTDIR\n");
    return 2;
  }
  try {
    const std::string name = argv[1], data = argv[2], out = argv[3];
    if (name == "points" || name == "spheres" || name == "surface" || name == "translucent") {
      sceneCase(name, data, out);
    } else if (name == "orbit") {
      orbitCase(data, out);
    } else if (name == "open") {
      openCase(out);
    } else if (name == "memory") {
      memoryCase(data, out);
    } else {
      throw std::runtime_error("unknown case " + name);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rawvtk: %s\n", e.what());
    return 1;
  }
  return 0;
}

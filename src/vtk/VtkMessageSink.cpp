#include "vtk/VtkMessageSink.h"

#include <vtkLogger.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

#include "base/Messages.h"

namespace rglvtk {
namespace vtk {
namespace {

// VTK formats messages as "ERROR: In /path/File.cxx, line N\nvtkClass (0x...): text".
// The path means nothing to an R user; keep "vtkClass: text".
std::string tidy(const char* raw) {
  std::string s = raw ? raw : "";
  const std::size_t nl = s.find('\n');
  if (s.compare(0, 4, "ERRO") == 0 || s.compare(0, 4, "Warn") == 0 ||
      s.compare(0, 4, "Gene") == 0) {
    if (nl != std::string::npos) s = s.substr(nl + 1);
  }
  const std::size_t open = s.find(" (0x");
  const std::size_t close = s.find("): ");
  if (open != std::string::npos && close != std::string::npos && open < close) {
    s = s.substr(0, open) + ": " + s.substr(close + 3);
  }
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

class QueueingOutputWindow : public vtkOutputWindow {
 public:
  static QueueingOutputWindow* New();
  vtkTypeMacro(QueueingOutputWindow, vtkOutputWindow);

  void DisplayText(const char* text) override { pushMessage("VTK: " + tidy(text)); }
  void DisplayErrorText(const char* text) override { pushMessage("VTK error: " + tidy(text)); }
  void DisplayWarningText(const char* text) override {
    pushMessage("VTK warning: " + tidy(text));
  }
  void DisplayGenericWarningText(const char* text) override {
    pushMessage("VTK warning: " + tidy(text));
  }
  void DisplayDebugText(const char*) override {}
};

vtkStandardNewMacro(QueueingOutputWindow);

vtkSmartPointer<QueueingOutputWindow> sink;

}  // namespace

void installMessageSink() {
  // VTK 9 also logs every warning and error to stderr through vtkLogger, past
  // the output window: R users must get them once, as R warnings.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  if (!sink) {
    sink = vtkSmartPointer<QueueingOutputWindow>::New();
    vtkOutputWindow::SetInstance(sink);
  }
}

void removeMessageSink() {
  // Before the package's shared library is unloaded: VTK must not keep a
  // pointer to an object whose code is about to disappear.
  if (sink) {
    vtkOutputWindow::SetInstance(nullptr);
    sink = nullptr;
  }
}

void emitThroughVtk(const std::string& text, bool error) {
  if (error) {
    vtkOutputWindowDisplayErrorText(text.c_str());
  } else {
    vtkOutputWindowDisplayWarningText(text.c_str());
  }
}

}  // namespace vtk
}  // namespace rglvtk

#pragma once
#include <string>

namespace rglvtk {
namespace vtk {

// Routes VTK's warnings and errors into the message queue (base/Messages.h)
// instead of stderr, so R users see them once, as R warnings.
void installMessageSink();
void removeMessageSink();
// Sends `text` through VTK's own output-window path, as VTK code would.
void emitThroughVtk(const std::string& text, bool error);

}  // namespace vtk
}  // namespace rglvtk

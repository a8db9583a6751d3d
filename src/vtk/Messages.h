#pragma once
#include <string>
#include <vector>

namespace rglvtk {
namespace vtk {

// VTK's warnings and errors (and our own X error reports) are queued here and
// raised by R as warnings once the C++ call has returned: R's error or warning
// functions must never run inside VTK code, where a longjmp would skip
// destructors and leave VTK in a broken state.
void installMessageSink();
void removeMessageSink();
void pushMessage(const std::string& text);
std::vector<std::string> takeMessages();
// Sends `text` through VTK's own output-window path, as VTK code would.
void emitThroughVtk(const std::string& text, bool error);

}  // namespace vtk
}  // namespace rglvtk

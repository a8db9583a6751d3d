#pragma once
#include <string>
#include <vector>

namespace rglvtk {

// Warnings from below api.cpp (VTK's output window, X errors, failed redraws)
// are queued here and raised by R as warnings once the C++ call has returned:
// R's error or warning functions must never run inside VTK or X callbacks,
// where a longjmp would skip destructors. Pure C++, so every layer may push.
void pushMessage(const std::string& text);
// Everything queued since the last call, oldest first; empties the queue.
std::vector<std::string> takeMessages();

}  // namespace rglvtk

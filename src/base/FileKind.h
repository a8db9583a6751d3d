#pragma once
#include <string>

namespace rglvtk {

// What `path` names after following symbolic links: "missing", "regular",
// "directory", "FIFO", "socket", "character device", "block device" or
// "other". Readers take only regular files by name: opening a FIFO blocks
// until a writer comes, for ever if none does.
std::string fileKind(const std::string& path);

}  // namespace rglvtk

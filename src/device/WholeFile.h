#pragma once
#include <string>
#include <utility>
#include <vector>

namespace rglvtk {
namespace device {

// Files written whole by the exporters (meshes, glTF, VTK XML, movies), with
// the snapshots' guarantees (device/AtomicFile.h): a regular file is replaced
// atomically and keeps its mode, a symbolic link is followed, a hard-linked
// file is written in place, a FIFO or character device is written directly
// and a FIFO without a reader is an error at once, anything else is refused;
// nothing is left behind by a failed or killed write. Errors name `what`
// ("the mesh file") and the R `argument` that gave `path`.
void writeWholeFile(const std::string& path, const std::string& bytes, const std::string& what,
                    const std::string& argument);

// The same with the content of the file `source` (a movie an external
// program made), copied, so `source` may be on another file system.
void copyWholeFile(const std::string& source, const std::string& path, const std::string& what,
                   const std::string& argument);

// Several files (path, bytes) of which the last names the others (a .vtm
// and its blocks): the last is checked first, so a target that cannot be
// written leaves nothing behind, and put in place last. Directories the
// others need are made; an existing non-directory in their way is an error.
void writeWholeFiles(const std::vector<std::pair<std::string, std::string>>& files,
                     const std::string& what, const std::string& argument);

}  // namespace device
}  // namespace rglvtk

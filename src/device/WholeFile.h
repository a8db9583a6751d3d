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

// A file and the directory of files it names (a .vtm and its blocks), as
// one set: the blocks are written into a new directory beside `directory`
// and the file staged; only when all are complete does the new directory
// take the place of the old one (which goes, with every stale block in it)
// and the file take its place. A failure at any point leaves the old file
// and directory byte for byte and nothing else behind. `blocks` are
// (basename, bytes); with none, no directory is made and an old one goes.
// An existing non-directory at `directory` is an error.
void writeFileSet(const std::string& path, const std::string& bytes,
                  const std::string& directory,
                  const std::vector<std::pair<std::string, std::string>>& blocks,
                  const std::string& what, const std::string& argument);

}  // namespace device
}  // namespace rglvtk

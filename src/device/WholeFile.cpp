#include "device/WholeFile.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <vector>

#include "device/AtomicFile.h"

#ifndef RENAME_EXCHANGE
#define RENAME_EXCHANGE (1 << 1)
#endif

namespace rglvtk {
namespace device {

void writeWholeFile(const std::string& path, const std::string& bytes, const std::string& what,
                    const std::string& argument) {
  AtomicFile out(path, what, argument);
  if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), out.stream()) != bytes.size()) {
    out.fail(std::strerror(errno));
  }
  out.commit();
}

void copyWholeFile(const std::string& source, const std::string& path, const std::string& what,
                   const std::string& argument) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(std::fopen(source.c_str(), "rb"),
                                                     &std::fclose);
  if (!in) {
    throw std::runtime_error("cannot read " + what + " from '" + source +
                             "': " + std::strerror(errno));
  }
  AtomicFile out(path, what, argument);
  std::vector<char> buffer(1 << 16);
  for (;;) {
    const std::size_t n = std::fread(buffer.data(), 1, buffer.size(), in.get());
    if (n > 0 && std::fwrite(buffer.data(), 1, n, out.stream()) != n) {
      out.fail(std::strerror(errno));
    }
    if (n < buffer.size()) {
      if (std::ferror(in.get())) out.fail(std::string("reading it failed: ") + std::strerror(errno));
      break;
    }
  }
  out.commit();
}

namespace {

std::string parentOf(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

// Removes a tree this process staged or took out of the way; symbolic links
// in it are removed, never followed.
void removeTree(const std::string& path) {
  struct stat st {};
  if (lstat(path.c_str(), &st) != 0) return;
  if (!S_ISDIR(st.st_mode)) {
    unlink(path.c_str());
    return;
  }
  if (DIR* d = opendir(path.c_str())) {
    std::vector<std::string> names;
    while (const dirent* e = readdir(d)) {
      if (std::strcmp(e->d_name, ".") != 0 && std::strcmp(e->d_name, "..") != 0) {
        names.emplace_back(e->d_name);
      }
    }
    closedir(d);
    for (const std::string& n : names) removeTree(path + "/" + n);
  }
  rmdir(path.c_str());
}

// A new empty directory beside `near`, named like AtomicFile's temporaries
// (".rglvtk-<pid>-XXXXXX") so that one a killed process left is recognised.
std::string makeStagingDirectory(const std::string& near, const std::string& what,
                                 const std::string& argument) {
  std::string name = parentOf(near) + "/.rglvtk-" + std::to_string(getpid()) + "-XXXXXX";
  if (mkdtemp(&name[0]) == nullptr) {
    throw std::runtime_error("cannot make the directory '" + near + "' for " + what +
                             " (argument '" + argument + "'): " + std::strerror(errno));
  }
  return name;
}

// Swaps two directory entries in one step, so that no reader sees neither.
bool exchangeEntries(const std::string& a, const std::string& b) {
  return syscall(SYS_renameat2, AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0;
}

void writeBlock(const std::string& staged, const std::string& shown, const std::string& bytes,
                const std::string& what, const std::string& argument) {
  std::FILE* f = std::fopen(staged.c_str(), "wb");
  bool ok = f != nullptr;
  if (ok && !bytes.empty()) ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  if (f != nullptr && std::fclose(f) != 0) ok = false;
  if (!ok) {
    throw std::runtime_error("cannot write " + what + " to '" + shown + "' (argument '" +
                             argument + "'): " + std::strerror(errno));
  }
}

}  // namespace

void writeFileSet(const std::string& path, const std::string& bytes,
                  const std::string& directory,
                  const std::vector<std::pair<std::string, std::string>>& blocks,
                  const std::string& what, const std::string& argument) {
  AtomicFile out(path, what, argument);
  struct stat st {};
  bool hadDirectory = false;
  if (stat(directory.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) {
      throw std::runtime_error("cannot write " + what + " into '" + directory + "' (argument '" +
                               argument + "'): it exists and is not a directory");
    }
    hadDirectory = true;
  } else if (errno != ENOENT) {
    throw std::runtime_error("cannot write " + what + " into '" + directory + "' (argument '" +
                             argument + "'): " + std::strerror(errno));
  }
  // Whatever is still named here when we leave is removed: the staged set
  // after a failure, the old set after a success.
  std::string leftover;
  struct Remover {
    std::string& path;
    ~Remover() {
      if (!path.empty()) removeTree(path);
    }
  } remover{leftover};

  if (!blocks.empty()) {
    leftover = makeStagingDirectory(directory, what, argument);
    // mkdtemp() makes it private; the blocks' directory is as the old one
    // was, or as mkdir() would make it.
    mode_t mode = 0;
    if (hadDirectory) {
      mode = st.st_mode & 07777;
    } else {
      mode = umask(0);
      umask(mode);
      mode = 0777 & ~mode;
    }
    chmod(leftover.c_str(), mode);
    for (const auto& b : blocks) {
      writeBlock(leftover + "/" + b.first, directory + "/" + b.first, b.second, what, argument);
    }
  }
  if ((!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), out.stream()) != bytes.size()) ||
      std::fflush(out.stream()) != 0) {
    out.fail(std::strerror(errno));
  }

  // The switch. Renames in one directory need no space, so nothing here
  // fails on a full disk; if the file cannot be put in place, the old
  // directory is put back.
  const auto failSwitch = [&](const std::string& step) {
    throw std::runtime_error("cannot write " + what + " into '" + directory + "' (argument '" +
                             argument + "'): " + step + ": " + std::strerror(errno));
  };
  enum class Switch { None, Exchanged, Moved, Created } done = Switch::None;
  if (hadDirectory && !leftover.empty()) {
    if (exchangeEntries(leftover, directory)) {
      done = Switch::Exchanged;
    } else {
      // No RENAME_EXCHANGE on this file system: the old directory goes aside
      // first, a moment in which the file names no blocks.
      const std::string aside = makeStagingDirectory(directory, what, argument);
      if (rename(directory.c_str(), aside.c_str()) != 0) {
        rmdir(aside.c_str());
        failSwitch("moving the old directory aside");
      }
      if (rename(leftover.c_str(), directory.c_str()) != 0) {
        rename(aside.c_str(), directory.c_str());
        failSwitch("moving the new directory in");
      }
      leftover = aside;
      done = Switch::Exchanged;
    }
  } else if (hadDirectory) {
    leftover = makeStagingDirectory(directory, what, argument);
    if (rename(directory.c_str(), leftover.c_str()) != 0) failSwitch("moving the old directory");
    done = Switch::Moved;
  } else if (!leftover.empty()) {
    if (rename(leftover.c_str(), directory.c_str()) != 0) failSwitch("moving the new directory in");
    leftover.clear();
    done = Switch::Created;
  }
  try {
    out.commit();
  } catch (...) {
    switch (done) {
      case Switch::Exchanged:
        if (!exchangeEntries(leftover, directory)) {
          // Back the way it came without RENAME_EXCHANGE.
          try {
            const std::string fresh = makeStagingDirectory(directory, what, argument);
            rename(directory.c_str(), fresh.c_str());
            rename(leftover.c_str(), directory.c_str());
            leftover = fresh;
          } catch (const std::exception&) {
            leftover.clear();  // keep both rather than lose the old set
          }
        }
        break;
      case Switch::Moved:
        rename(leftover.c_str(), directory.c_str());
        leftover.clear();
        break;
      case Switch::Created:
        leftover = directory;
        break;
      case Switch::None:
        break;
    }
    throw;
  }
}

}  // namespace device
}  // namespace rglvtk

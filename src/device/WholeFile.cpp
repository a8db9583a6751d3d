#include "device/WholeFile.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <vector>

#include "device/AtomicFile.h"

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

void makeDirectory(const std::string& path, const std::string& what, const std::string& argument) {
  struct stat st {};
  if (stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) return;
    throw std::runtime_error("cannot write " + what + " into '" + path + "' (argument '" +
                             argument + "'): it exists and is not a directory");
  }
  if (mkdir(path.c_str(), 0777) != 0 && errno != EEXIST) {
    throw std::runtime_error("cannot make the directory '" + path + "' for " + what +
                             " (argument '" + argument + "'): " + std::strerror(errno));
  }
}

}  // namespace

void writeWholeFiles(const std::vector<std::pair<std::string, std::string>>& files,
                     const std::string& what, const std::string& argument) {
  if (files.empty()) return;
  const auto& main = files.back();
  AtomicFile out(main.first, what, argument);
  for (std::size_t i = 0; i + 1 < files.size(); ++i) {
    const std::string& path = files[i].first;
    const std::size_t slash = path.rfind('/');
    if (slash != std::string::npos && slash > 0) {
      makeDirectory(path.substr(0, slash), what, argument);
    }
    writeWholeFile(path, files[i].second, what, argument);
  }
  const std::string& bytes = main.second;
  if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), out.stream()) != bytes.size()) {
    out.fail(std::strerror(errno));
  }
  out.commit();
}

}  // namespace device
}  // namespace rglvtk

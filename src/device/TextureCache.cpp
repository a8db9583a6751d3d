#include "device/TextureCache.h"

#include <map>
#include <mutex>
#include <tuple>

#include <sys/stat.h>

#include "device/Png.h"
#include "device/PngWriter.h"

namespace rglvtk {
namespace device {
namespace {

struct FileStamp {
  dev_t device = 0;
  ino_t inode = 0;
  off_t size = 0;
  long long mtimeNs = 0;
  bool operator==(const FileStamp& o) const {
    return std::tie(device, inode, size, mtimeNs) ==
           std::tie(o.device, o.inode, o.size, o.mtimeNs);
  }
};

struct Entry {
  FileStamp stamp;
  std::weak_ptr<const model::Image> image;
};

std::mutex cacheMutex;
std::map<std::string, Entry> cache;

}  // namespace

std::shared_ptr<const model::Image> loadTexture(const std::string& path) {
  // A texture may be the snapshot just taken: it is in place first.
  PngWriter::flushWarning();
  struct stat info {};
  if (stat(path.c_str(), &info) != 0 || !S_ISREG(info.st_mode)) {
    return readPng(path);  // which says what is wrong with the file
  }
  const FileStamp stamp{info.st_dev, info.st_ino, info.st_size,
                        static_cast<long long>(info.st_mtim.tv_sec) * 1000000000LL +
                            info.st_mtim.tv_nsec};
  {
    std::lock_guard<std::mutex> lock(cacheMutex);
    auto it = cache.find(path);
    if (it != cache.end() && it->second.stamp == stamp) {
      if (auto image = it->second.image.lock()) return image;
    }
  }
  std::shared_ptr<const model::Image> image = readPng(path);
  std::lock_guard<std::mutex> lock(cacheMutex);
  for (auto it = cache.begin(); it != cache.end();) {
    it = it->second.image.expired() ? cache.erase(it) : std::next(it);
  }
  cache[path] = Entry{stamp, image};
  return image;
}

}  // namespace device
}  // namespace rglvtk

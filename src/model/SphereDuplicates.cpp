#include "model/SphereDuplicates.h"

#include <algorithm>
#include <cstring>
#include <functional>
#include <unordered_set>

namespace rglvtk {
namespace model {
namespace {

// One sphere's bits: centre, radius and colour. Equal bits are an exact
// copy; -0 and 0 differ here, which only keeps a sphere that could go.
struct Key {
  double values[4];
  std::uint8_t colour[4];
  bool operator==(const Key& other) const {
    return std::memcmp(values, other.values, sizeof values) == 0 &&
           std::memcmp(colour, other.colour, sizeof colour) == 0;
  }
};

struct KeyHash {
  std::size_t operator()(const Key& k) const {
    std::size_t h = 1469598103934665603ull;
    const auto* bytes = reinterpret_cast<const unsigned char*>(&k);
    for (std::size_t i = 0; i < sizeof k.values + sizeof k.colour; ++i) {
      h = (h ^ bytes[i]) * 1099511628211ull;
    }
    return h;
  }
};

}  // namespace

std::vector<std::size_t> lastOfEachCopy(const std::vector<double>& centres,
                                         const std::vector<double>& radii,
                                         const std::vector<std::uint8_t>& rgba) {
  const std::size_t n = radii.size();
  std::vector<std::size_t> keep;
  keep.reserve(n);
  std::unordered_set<Key, KeyHash> seen;
  seen.reserve(n);
  for (std::size_t i = n; i-- > 0;) {
    Key k{};
    std::memcpy(k.values, &centres[3 * i], 3 * sizeof(double));
    k.values[3] = radii[i];
    if (!rgba.empty()) std::memcpy(k.colour, &rgba[4 * i], 4);
    if (seen.insert(k).second) keep.push_back(i);
  }
  std::reverse(keep.begin(), keep.end());
  return keep;
}

}  // namespace model
}  // namespace rglvtk

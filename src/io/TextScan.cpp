#include "io/TextScan.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "base/Interrupt.h"

namespace rglvtk {
namespace io {

std::string_view Words::next() {
  std::size_t i = 0;
  while (i < rest_.size() && isBlank(rest_[i])) ++i;
  std::size_t j = i;
  while (j < rest_.size() && !isBlank(rest_[j])) ++j;
  const std::string_view word = rest_.substr(i, j - i);
  rest_.remove_prefix(j);
  return word;
}

bool Words::empty() {
  std::size_t i = 0;
  while (i < rest_.size() && isBlank(rest_[i])) ++i;
  rest_.remove_prefix(i);
  return rest_.empty();
}

bool parseDouble(std::string_view word, double& out) {
  // from_chars takes no '+', but "+1.5" is a number in every writer's eyes.
  if (word.size() > 1 && word[0] == '+' && word[1] != '-') word.remove_prefix(1);
  if (word.empty()) return false;
  const char* end = word.data() + word.size();
  const auto r = std::from_chars(word.data(), end, out);
  if (r.ec == std::errc::result_out_of_range && r.ptr == end) {
    // Too large or too small for a double: infinite or zero, as strtod()
    // gives them (the rare case, so the copy it needs does not matter).
    out = std::strtod(std::string(word).c_str(), nullptr);
    return true;
  }
  return r.ec == std::errc() && r.ptr == end && !std::isnan(out);
}

bool parseInteger(std::string_view word, std::int64_t& out) {
  if (word.size() > 1 && word[0] == '+' && word[1] != '-') word.remove_prefix(1);
  if (word.empty()) return false;
  const char* end = word.data() + word.size();
  const auto r = std::from_chars(word.data(), end, out);
  return r.ec == std::errc() && r.ptr == end;
}

bool Lines::next(std::string_view& line) {
  if (pos_ >= bytes_.size()) return false;
  std::size_t end = bytes_.find('\n', pos_);
  if (end == std::string_view::npos) end = bytes_.size();
  line = bytes_.substr(pos_, end - pos_);
  pos_ = end + 1;
  ++number_;
  return true;
}

void InterruptPoll::check() {
  if (interruptRequested()) throw Interrupted();
}

std::string excerpt(std::string_view s, std::size_t n) {
  std::string out;
  for (std::size_t i = 0; i < s.size() && i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    // Bytes that are no printable ASCII would make the R message invalid text.
    out += c >= 0x20 && c < 0x7f ? static_cast<char>(c) : '?';
  }
  if (s.size() > n) out += "...";
  return out;
}

}  // namespace io
}  // namespace rglvtk

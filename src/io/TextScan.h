#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

// Scanning text of mesh files that anybody may have written: every read is
// against an explicit end (no NUL terminator, no fixed buffer), every
// number is parsed by std::from_chars (no locale, no allocation), so the
// cost is linear in the bytes and nothing is read past them.
namespace rglvtk {
namespace io {

inline bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// The words of a line, one after another.
class Words {
 public:
  explicit Words(std::string_view line) : rest_(line) {}
  // The next word, or an empty view when the line has no more.
  std::string_view next();
  bool empty();

 private:
  std::string_view rest_;
};

// A whole word as a double (decimal, exponent, "inf"; a leading '+' too).
// False for anything else, NaN included: a NaN is never a coordinate.
bool parseDouble(std::string_view word, double& out);

// A whole word as an integer of optional sign and decimal digits only.
bool parseInteger(std::string_view word, std::int64_t& out);

// The lines of a byte string, '\n' ending each ('\r' before it is a blank).
class Lines {
 public:
  explicit Lines(std::string_view bytes, std::size_t from = 0) : bytes_(bytes), pos_(from) {}
  bool next(std::string_view& line);
  std::size_t number() const { return number_; }  // of the last line given, from 1
  std::size_t position() const { return pos_; }    // of the byte after it

 private:
  std::string_view bytes_;
  std::size_t pos_;
  std::size_t number_ = 0;
};

// Asks whether Ctrl-C is pending every 2^16 calls (asking costs a call
// into R); throws rglvtk::Interrupted when it is.
class InterruptPoll {
 public:
  void step() {
    if ((++count_ & 0xffff) == 0) check();
  }

 private:
  void check();
  std::uint64_t count_ = 0;
};

// "abc..." for a message: at most `n` characters of what a file holds.
std::string excerpt(std::string_view s, std::size_t n = 40);

}  // namespace io
}  // namespace rglvtk

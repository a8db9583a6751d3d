#include "model/Names.h"

#include <stdexcept>

namespace rglvtk {
namespace model {
namespace detail {

void unknownName(const std::string& name, const char* argument,
                 const std::vector<const char*>& choices) {
  std::string list;
  for (const char* c : choices) list += std::string(list.empty() ? "" : ", ") + c;
  throw std::invalid_argument("unknown " + std::string(argument) + " '" + name + "'; one of " +
                              list);
}

void unnamedValue() { throw std::logic_error("an enum value has no name in model/Names.h"); }

}  // namespace detail
}  // namespace model
}  // namespace rglvtk

#include "util/argument_error.hpp"

#include <sstream>
#include <stdexcept>

namespace smctune {

void throw_invalid_argument(const std::string& key, const std::string& expected, double got) {
  std::ostringstream message;
  message.precision(17);
  message << key << ": expected " << expected << ", got " << got;
  throw std::invalid_argument(message.str());
}

}  // namespace smctune

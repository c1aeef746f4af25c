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

void throw_invalid_argument(const RuleViolation& broken) {
  throw std::invalid_argument(broken.key + ": expected " + broken.rule + ", got " + broken.value);
}

}  // namespace smctune

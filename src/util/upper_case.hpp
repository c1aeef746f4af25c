#pragma once
// ASCII upper case of a name ("pdprl" -> "PDPRL"): how tables, figures and sentences
// write a law's name. One definition for every output.
#include <cctype>
#include <string>
#include <string_view>

namespace smctune {

inline std::string upper_case(std::string_view s) {
  std::string u(s);
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

}  // namespace smctune

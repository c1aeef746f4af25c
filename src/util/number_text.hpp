#pragma once
// A double as text that reads back to the same double: printf's %.17g (17 significant
// digits; the same bytes as an ostream at precision 17). Used wherever a number is written
// for a machine or quoted in a refusal: CSV and JSON text fields, "got <value>" of a
// rule, tables that must regenerate bit for bit. One definition, so every output agrees.
#include <cstdio>
#include <string>

namespace smctune {

inline std::string number_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

/// `value` as printf's `format` prints one double ("%.4g", "%.6g", ...): a number for a
/// reader, not for reading back. `format` must convert exactly one double.
inline std::string number_text(double value, const char* format) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

}  // namespace smctune

// The few JSON writers the program's automation needs (app/Automation.cpp for window.grass and
// --stats, src/element/MeadowCore.cpp for <grass-meadow>): numbers, world coordinates, strings.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace app::json {

// A number, 6 significant digits; 0 for what is not finite.
inline std::string number(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6g", std::isfinite(v) ? v : 0.0);
  return buf;
}
// A position: centimetres anywhere in the +-1,000,000 m world.
inline std::string coord(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.10g", std::isfinite(v) ? v : 0.0);
  return buf;
}
// A string literal of `s`.
inline std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') out += std::string("\\") + ch;
    else if (ch == '\n') out += "\\n";
    else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else out += ch;
  }
  return out + "\"";
}

}  // namespace app::json

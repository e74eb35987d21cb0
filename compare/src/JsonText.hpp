#pragma once
// The two pieces of JSON text the reports need: a number (null when not finite, which JSON
// cannot hold) and a quoted, escaped string.
#include <cmath>
#include <cstdio>
#include <string>

namespace rheodrum {

inline std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

inline std::string json_string(const std::string& t) {
  std::string out = "\"";
  for (const char c : t) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

}  // namespace rheodrum

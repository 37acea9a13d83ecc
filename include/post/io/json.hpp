#pragma once
/// \file
/// \brief The pieces of JSON output: numbers that read back exactly and escaped strings.

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

namespace post {

/// \brief The shortest decimal that reads back as the same double; `null` for NaN and
/// infinities, which JSON cannot write.
inline std::string json_number(double value) {
  if (!std::isfinite(value)) return "null";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

/// \brief `text` as a JSON string, quoted, with quotes, backslashes and control characters
/// escaped (RFC 8259 section 7).
inline std::string json_string(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escaped[8];
          std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += escaped;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

}  // namespace post

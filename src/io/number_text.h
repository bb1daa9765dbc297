#pragma once
// How the output formats (TRACK.csv, JSON lines) print a number: the shortest
// form of 9 significant digits, enough that a float read back is the same float.

#include <charconv>
#include <string>

namespace face {

inline void append_number(std::string& out, double value) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 9);
  if (ec == std::errc()) out.append(buffer, end);
}

}  // namespace face

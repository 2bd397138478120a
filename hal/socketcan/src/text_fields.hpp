// Line splitting shared by the text formats of this backend (the bus map, the calibration).
#pragma once

#include <string_view>

namespace pact::socketcan::detail {

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

// Splits on blanks into at most 6 words; 7 means there were more.
inline int split(std::string_view line, std::string_view (&w)[6]) {
  int n = 0;
  while (!line.empty() && n < 6) {
    const std::size_t end = line.find_first_of(" \t");
    w[n++] = line.substr(0, end);
    line = end == std::string_view::npos ? std::string_view{} : trim(line.substr(end));
  }
  return line.empty() ? n : 7;
}

}  // namespace pact::socketcan::detail

// Line splitting shared by the text formats of this backend (the bus map, the calibration).
#pragma once

#include <fstream>
#include <sstream>
#include <string>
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

// The next line of `text` with content, its `#` comment and surrounding blanks cut; `line_no`
// counts every line taken, blank ones too. False once `text` is used up.
inline bool next_content_line(std::string_view& text, int& line_no, std::string_view& line) {
  while (!text.empty()) {
    const std::size_t eol = text.find('\n');
    line = text.substr(0, eol);
    text = eol == std::string_view::npos ? std::string_view{} : text.substr(eol + 1);
    ++line_no;
    if (const std::size_t h = line.find('#'); h != std::string_view::npos) line = line.substr(0, h);
    line = trim(line);
    if (!line.empty()) return true;
  }
  return false;
}

// The whole file at `path`; false if it cannot be opened.
inline bool read_text_file(const std::string& path, std::string& text) {
  std::ifstream in(path);
  if (!in) return false;
  std::stringstream s;
  s << in.rdbuf();
  text = s.str();
  return true;
}

}  // namespace pact::socketcan::detail

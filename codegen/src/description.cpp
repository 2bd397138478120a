#include "description.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace pact::codegen {
namespace {

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

}  // namespace

std::string Description::where(int line) const {
  return line > 0 ? path + ":" + std::to_string(line) + ": " : path + ": ";
}

Description read_description(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the model description");
  Description d;
  d.path = path;
  std::set<std::string> seen_joints, seen_frames;
  std::string line;
  int number = 0;
  auto fail = [&](const std::string& what) { throw std::runtime_error(d.where(number) + what); };
  while (std::getline(in, line)) {
    ++number;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::string key;
    if (!(words >> key)) continue;
    std::vector<std::string> args;
    for (std::string w; words >> w;) args.push_back(w);
    auto want = [&](std::size_t n) {
      if (args.size() != n) {
        fail("'" + key + "' takes " + std::to_string(n) + " value(s), got " +
             std::to_string(args.size()));
      }
    };
    if (key == "model") {
      want(1);
      if (!is_identifier(args[0])) fail("model name '" + args[0] + "' is not a C++ identifier");
      d.name = args[0];
    } else if (key == "urdf") {
      want(1);
      d.urdf_path = (args[0].front() == '/') ? args[0] : folder_of(path) + args[0];
      d.urdf_line = number;
    } else if (key == "base") {
      want(1);
      if (d.base.line > 0)
        fail("a second 'base' line (the first is line " + std::to_string(d.base.line) + ")");
      d.base = {args[0], number};
    } else if (key == "joint") {
      want(1);
      if (!seen_joints.insert(args[0]).second) fail("joint '" + args[0] + "' listed twice");
      d.joints.push_back({args[0], number});
    } else if (key == "lock") {
      want(2);
      char* end = nullptr;
      const double value = std::strtod(args[1].c_str(), &end);
      if (end == args[1].c_str() || *end != '\0' || !std::isfinite(value)) {
        fail("lock value '" + args[1] + "' of joint '" + args[0] + "' is not a finite number");
      }
      if (!d.locks.emplace(args[0], Lock{value, number}).second) {
        fail("joint '" + args[0] + "' locked twice");
      }
    } else if (key == "frame") {
      want(1);
      if (!is_identifier(args[0])) fail("frame '" + args[0] + "' is not a C++ identifier");
      if (!seen_frames.insert(args[0]).second) fail("frame '" + args[0] + "' listed twice");
      d.frames.push_back({args[0], number});
    } else if (key == "collide") {
      want(1);
      d.collide.push_back({args[0], number});
    } else if (key == "allow_inconsistent_inertia") {
      want(1);
      d.allow_inconsistent_inertia.push_back({args[0], number});
    } else {
      fail("unknown key '" + key +
           "' (expected model, urdf, base, joint, lock, frame, collide, "
           "allow_inconsistent_inertia)");
    }
  }
  // A missing line has no line number: the message names the file alone.
  number = 0;
  if (d.name.empty()) fail("no 'model NAME' line");
  if (d.base.name.empty()) fail("no 'base LINK' line");
  if (d.joints.empty()) fail("no 'joint NAME' line");
  return d;
}

}  // namespace pact::codegen

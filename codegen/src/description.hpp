// The model description that tells the generator which URDF joints are actuated, in which
// order, which link floats, which frames the controller needs and which links collide.
// Format: docs/codegen.md.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace pact::codegen {

// A name from the description and the line it is on, so that every error about it (even one
// found only once the URDF is read) can point at that line.
struct Named {
  std::string name;
  int line = 0;
};

struct Lock {
  double value = 0;  // rad or m
  int line = 0;
};

struct Description {
  std::string path;                   // the description file itself, for messages
  std::string name;                   // C++ identifier of the model (namespace pact::model::<name>)
  std::string urdf_path;              // resolved against the description's folder
  int urdf_line = 0;                  // of the 'urdf' line, 0 without one
  Named base;                         // the floating base link
  std::vector<Named> joints;          // actuated, in the generated order
  std::map<std::string, Lock> locks;  // explicitly locked movable joints
  std::vector<Named> frames;          // links whose poses the firmware needs
  std::vector<Named> collide;         // links whose collision shapes are exported
  std::vector<Named> allow_inconsistent_inertia;  // links whose bodies skip the triangle check

  // "<path>:<line>: " for a line of the description, "<path>: " for the file as a whole.
  std::string where(int line) const;
};

// Throws std::runtime_error("<file>:<line>: <problem>") on any malformed line, and
// "<file>: <problem>" when a required line is missing.
Description read_description(const std::string& path);

}  // namespace pact::codegen

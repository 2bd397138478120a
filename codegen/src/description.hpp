// The model description that tells the generator which URDF joints are actuated, in which
// order, which link floats, which frames the controller needs and which links collide.
// Format: docs/codegen.md.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace pact::codegen {

struct Description {
  std::string path;       // the description file itself, for messages
  std::string name;       // C++ identifier of the model (namespace pact::model::<name>)
  std::string urdf_path;  // resolved against the description's folder
  std::string base_link;
  std::vector<std::string> joints;                // actuated, in the generated order
  std::map<std::string, double> locked_position;  // other movable joints: rad or m
  std::vector<std::string> frames;                // links whose poses the firmware needs
  std::vector<std::string> collide;               // links whose collision shapes are exported
};

// Throws std::runtime_error("<file>:<line>: <problem>") on any malformed line.
Description read_description(const std::string& path);

}  // namespace pact::codegen

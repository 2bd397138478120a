// Writes the C++ sources of one model: constant tables, the per-tick workspace, and the
// specialized kinematics and dynamics functions (docs/codegen.md lists them).
#pragma once

#include <string>
#include <vector>

#include "description.hpp"
#include "reduced_tree.hpp"

namespace pact::codegen {

struct GeneratedFile {
  std::string name;  // file name inside the output folder
  std::string text;
};

struct EmitContext {
  const ReducedTree& tree;
  const Description& description;
  std::string urdf_file;  // base names, for the banner
  std::string description_file;
  std::string input_hash;
  std::string ns() const { return "pact::model::" + description.name; }
  std::string file(const std::string& suffix) const { return description.name + "_" + suffix; }
  std::string banner_for(const std::string& what) const;
  int num_joints() const { return static_cast<int>(tree.bodies.size()) - 1; }
  int num_dofs() const { return num_joints() + 6; }
  // Generalized-velocity index of a body's joint (bodies 1..n map to 6..n+5).
  static int dof_of(int body) { return body + 5; }
  // Actuated-joint bodies on the path from a body up to the base, nearest first.
  std::vector<int> joint_chain(int body) const;
};

std::string emit_model_header(const EmitContext& c);
std::string emit_data_header(const EmitContext& c);
std::string emit_algorithms_header(const EmitContext& c);
std::string emit_kinematics_source(const EmitContext& c);
std::string emit_dynamics_source(const EmitContext& c);
std::string emit_factorization_source(const EmitContext& c);
std::string emit_centroidal_source(const EmitContext& c);

std::vector<GeneratedFile> emit_model(const EmitContext& c);

}  // namespace pact::codegen

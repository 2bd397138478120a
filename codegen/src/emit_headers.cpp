// The three headers of a generated model: tables (constexpr), the Data workspace, and the
// function declarations with a static facade for templates.
#include <cctype>
#include <map>
#include <stdexcept>

#include "code_writer.hpp"
#include "emit.hpp"

namespace pact::codegen {
namespace {

std::string identifier(const std::string& name) {
  std::string s;
  for (char ch : name) s += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) s = "_" + s;
  return s;
}

std::string matrix_literal(const Eigen::Matrix3d& R) {
  std::string s = "{";
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) s += (r || k ? ", " : "") + literal(R(r, k));
  }
  return s + "}";
}

std::string vector_literal(const Eigen::Vector3d& v) {
  return "{" + literal(v(0)) + ", " + literal(v(1)) + ", " + literal(v(2)) + "}";
}

std::string inertia_literal(const Eigen::Matrix3d& I) {
  return "{" + literal(I(0, 0)) + ", " + literal(I(0, 1)) + ", " + literal(I(0, 2)) + ", " +
         literal(I(1, 1)) + ", " + literal(I(1, 2)) + ", " + literal(I(2, 2)) + "}";
}

// `entries` are the description's lines that named the enumerators, in the same order, so that
// two names that become one identifier are blamed on the second one's line.
void emit_enum(CodeWriter& w, const std::string& type, const std::vector<std::string>& names,
               const Description& d, const std::vector<Named>& entries) {
  std::map<std::string, std::string> seen;  // identifier -> the name it came from
  w.open("enum class " + type + " : int");
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string id = identifier(names[i]);
    const auto [it, fresh] = seen.emplace(id, names[i]);
    if (!fresh) {
      throw std::runtime_error(d.where(i < entries.size() ? entries[i].line : 0) + "'" + names[i] +
                               "' and '" + it->second + "' map to the same C++ identifier '" + id +
                               "' of enum " + type);
    }
    w.line(id, " = ", i, ",");
  }
  w.close("};");
}

}  // namespace

std::string EmitContext::banner_for(const std::string& what) const {
  return banner(what, urdf_file, description_file, input_hash);
}

std::vector<int> EmitContext::joint_chain(int body) const {
  std::vector<int> chain;
  for (int b = body; b > 0; b = tree.bodies[b].parent) chain.push_back(b);
  return chain;
}

std::string emit_model_header(const EmitContext& c) {
  const auto& t = c.tree;
  CodeWriter w(c.banner_for("Constant model tables of '" + c.description.name +
                            "': counts, names, limits, masses, frames, collision shapes."));
  w.line("#pragma once");
  w.blank();
  w.line("#include <Eigen/Core>");
  w.line("#include <array>");
  w.line("#include <limits>");
  w.blank();
  w.open_namespace(c.ns());
  w.blank();
  w.line("inline constexpr const char* kModelName = \"", c.description.name, "\";");
  w.line("inline constexpr int kNumJoints = ", c.num_joints(), ";  // actuated, one DoF each");
  w.line("inline constexpr int kNumBodies = ", t.bodies.size(), ";  // base + one per joint");
  w.line("inline constexpr int kNumDofs = ", c.num_dofs(),
         ";    // size of nu = [base linear; base angular; joints]");
  w.line("inline constexpr int kNumFrames = ", t.frames.size(), ";");
  w.line("inline constexpr int kNumCollisions = ", t.collisions.size(), ";");
  w.line("inline constexpr double kGravity_m_s2 = 9.81;  // along -z of the world");
  w.line("inline constexpr double kTotalMass_kg = ", literal(t.total_mass_kg), ";");
  w.line("inline constexpr const char* kBaseLink = \"", t.bodies[0].link, "\";");
  w.blank();
  std::vector<std::string> joints, frames;
  for (std::size_t b = 1; b < t.bodies.size(); ++b) joints.push_back(t.bodies[b].joint);
  for (const auto& f : t.frames) frames.push_back(f.name);
  emit_enum(w, "Joint", joints, c.description, c.description.joints);
  w.blank();
  emit_enum(w, "FrameId", frames, c.description, c.description.frames);
  w.blank();
  w.line("inline constexpr std::array<const char*, kNumJoints> kJointNames = {");
  for (const auto& j : joints) w.line("    \"", j, "\",");
  w.line("};");
  w.line("inline constexpr std::array<const char*, kNumFrames> kFrameNames = {");
  for (const auto& f : frames) w.line("    \"", f, "\",");
  w.line("};");
  w.blank();
  w.line("// Every movable URDF joint that is not actuated, and where it is held (rad or m): at");
  w.line("// its 'lock' value from the description, or at 0.");
  w.open("struct LockedJoint");
  w.line("const char* name;");
  w.line("double position;");
  w.close("};");
  w.line("inline constexpr std::array<LockedJoint, ", t.locked.size(), "> kLockedJoints = {{");
  for (const LockedJoint& l : t.locked) {
    w.line("    {\"", l.name, "\", ", literal(l.position), "},",
           l.explicit_lock ? "" : "  // not in the description");
  }
  w.line("}};");
  w.blank();
  w.open("struct JointLimits");
  w.line("double lower_rad, upper_rad, effort_Nm, velocity_rad_s;");
  w.close("};");
  w.line("inline constexpr std::array<JointLimits, kNumJoints> kJointLimits = {{");
  for (std::size_t b = 1; b < t.bodies.size(); ++b) {
    const Body& body = t.bodies[b];
    w.line("    {", literal(body.lower_rad), ", ", literal(body.upper_rad), ", ",
           literal(body.effort_Nm), ", ", literal(body.velocity_rad_s), "},  // ", body.joint);
  }
  w.line("}};");
  w.blank();
  w.line("// Body k > 0 turns about the z axis of its joint-aligned frame by joint k - 1.");
  w.line("// Rotations are row-major 3 x 3; inertias {xx, xy, xz, yy, yz, zz} about the CoM.");
  w.open("struct BodyTable");
  w.line("const char* link;  // the URDF link that carries the body frame");
  w.line("int parent;        // body index, -1 for the floating base");
  w.line("double parent_R_body[9];    // at zero joint position");
  w.line("double parent_p_body_m[3];");
  w.line("double mass_kg;");
  w.line("double com_m[3];            // in the body frame");
  w.line("double inertia_kgm2[6];     // about the CoM, body axes");
  w.close("};");
  w.line("inline constexpr std::array<BodyTable, kNumBodies> kBodies = {{");
  for (const Body& b : t.bodies) {
    w.line("    {\"", b.link, "\", ", b.parent, ", ", matrix_literal(b.parent_X_body.R), ", ",
           vector_literal(b.parent_X_body.p), ", ", literal(b.mass_kg), ", ",
           vector_literal(b.com_m), ", ", inertia_literal(b.inertia_kgm2), "},");
  }
  w.line("}};");
  w.blank();
  w.line("// Body indices with every parent before its children.");
  std::string order;
  for (int k : t.topological) order += (order.empty() ? "" : ", ") + std::to_string(k);
  w.line("inline constexpr std::array<int, kNumBodies> kTopologicalOrder = {", order, "};");
  w.blank();
  w.open("struct FrameTable");
  w.line("const char* name;");
  w.line("int body;");
  w.line("double body_R_frame[9];");
  w.line("double body_p_frame_m[3];");
  w.close("};");
  w.line("inline constexpr std::array<FrameTable, kNumFrames> kFrames = {{");
  for (const Frame& f : t.frames) {
    w.line("    {\"", f.name, "\", ", f.body, ", ", matrix_literal(f.body_X_frame.R), ", ",
           vector_literal(f.body_X_frame.p), "},");
  }
  w.line("}};");
  w.blank();
  w.line("enum class Shape : int { kBox = 0, kCylinder = 1, kSphere = 2 };");
  w.open("struct CollisionTable");
  w.line("const char* link;  // the URDF link the shape came from");
  w.line("int body;");
  w.line("Shape shape;");
  w.line("double size_m[3];  // box: x, y, z; cylinder: radius, length (along z); sphere: radius");
  w.line("double body_R_shape[9];");
  w.line("double body_p_shape_m[3];");
  w.close("};");
  w.line("inline constexpr std::array<CollisionTable, kNumCollisions> kCollisions = {{");
  for (const Collision& col : t.collisions) {
    const char* shape = col.shape == Shape::kBox        ? "Shape::kBox"
                        : col.shape == Shape::kCylinder ? "Shape::kCylinder"
                                                        : "Shape::kSphere";
    w.line("    {\"", col.link, "\", ", col.body, ", ", shape, ", ", vector_literal(col.size_m),
           ", ", matrix_literal(col.body_X_shape.R), ", ", vector_literal(col.body_X_shape.p),
           "},");
  }
  w.line("}};");
  w.blank();
  w.line("using Vector3 = Eigen::Matrix<double, 3, 1>;");
  w.line("using Matrix3 = Eigen::Matrix<double, 3, 3>;");
  w.line("using Vector6 = Eigen::Matrix<double, 6, 1>;");
  w.line("using JointVector = Eigen::Matrix<double, kNumJoints, 1>;");
  w.line("using DofVector = Eigen::Matrix<double, kNumDofs, 1>;");
  w.line("using MassMatrix = Eigen::Matrix<double, kNumDofs, kNumDofs>;");
  w.line("using FrameJacobian = Eigen::Matrix<double, 6, kNumDofs>;");
  w.line("using ComJacobian = Eigen::Matrix<double, 3, kNumDofs>;");
  w.line("using CentroidalMatrix = Eigen::Matrix<double, 6, kNumDofs>;");
  w.blank();
  w.line("// Generalized position. Velocities use the mixed representation: nu = [dp_B (world);");
  w.line("// omega_B (world); ds], and every Jacobian maps nu to [linear velocity of the frame");
  w.line("// origin; angular velocity], both in world coordinates.");
  w.open("struct Configuration");
  w.line("Vector3 base_position_m = Vector3::Zero();");
  w.line("Matrix3 base_rotation = Matrix3::Identity();  // world_R_base");
  w.line("JointVector joint_positions_rad = JointVector::Zero();");
  w.close("};");
  w.blank();
  w.close_namespace(c.ns());
  return w.text();
}

std::string emit_data_header(const EmitContext& c) {
  CodeWriter w(c.banner_for("Per-tick workspace of '" + c.description.name +
                            "': everything the algorithms write, sized at compile time."));
  w.line("#pragma once");
  w.blank();
  w.line("#include <array>");
  w.blank();
  w.line("#include \"", c.file("model.hpp"), "\"");
  w.blank();
  w.open_namespace(c.ns());
  w.blank();
  w.line("// Spatial inertia about the base origin with world axes.");
  w.open("struct SpatialInertia");
  w.line("double mass_kg = 0.0;");
  w.line("Vector3 first_moment_kgm = Vector3::Zero();    // mass * (CoM - base origin)");
  w.line("Matrix3 rotational_kgm2 = Matrix3::Zero();     // about the base origin");
  w.close("};");
  w.blank();
  w.line("// Each group of members is written by the function named above it and read by the");
  w.line("// functions that list it as a prerequisite (see the algorithms header).");
  w.open("struct Data");
  w.line("Data();  // zeroes everything and sets the constant entries of the Jacobians");
  w.blank();
  w.line("// forward_kinematics");
  w.line("std::array<Matrix3, kNumBodies> body_rotation;    // world_R_body (joint-aligned)");
  w.line("std::array<Vector3, kNumBodies> body_position_m;  // body origin, world");
  w.line("std::array<Matrix3, kNumFrames> frame_rotation;   // world_R_frame");
  w.line("std::array<Vector3, kNumFrames> frame_position_m;");
  w.line("// forward_velocities");
  w.line("DofVector nu;");
  w.line("std::array<Vector3, kNumBodies> body_angular_velocity_rad_s;");
  w.line("std::array<Vector3, kNumBodies> body_origin_velocity_m_s;");
  w.line("std::array<Vector3, kNumBodies> body_angular_bias_rad_s2;  // d(omega)/dt at dnu = 0");
  w.line(
      "std::array<Vector3, kNumBodies> body_origin_bias_m_s2;     // origin acceleration at dnu = "
      "0");
  w.line("// frame_jacobians, frame_biases");
  w.line("std::array<FrameJacobian, kNumFrames> frame_jacobian;");
  w.line("std::array<Vector6, kNumFrames> frame_bias;  // dJ * nu");
  w.line("// spatial_inertias, mass_matrix");
  w.line("std::array<SpatialInertia, kNumBodies> body_inertia;");
  w.line(
      "// (p_body - p_base) x z_body: the linear part of each joint's unit motion about the base");
  w.line("// origin (the angular part is the z column of body_rotation); by spatial_inertias");
  w.line("std::array<Vector3, kNumBodies> joint_axis_moment_m;");
  w.line("std::array<SpatialInertia, kNumBodies> composite_inertia;  // of each subtree");
  w.line("MassMatrix mass_matrix;");
  w.line("// factorize_mass_matrix: M = L^T D L with the sparsity of the kinematic tree");
  w.line("MassMatrix mass_factor;           // L below the diagonal (unit diagonal implied)");
  w.line("DofVector mass_factor_inv_diagonal;  // 1 / D");
  w.line("// bias_forces, gravity_forces: h(q, nu) = C(q, nu) nu + g(q), and g(q)");
  w.line("DofVector bias_forces;");
  w.line("DofVector gravity_forces;");
  w.line("// center_of_mass, com_jacobian");
  w.line("Vector3 com_position_m;");
  w.line("ComJacobian com_jacobian;");
  w.line("// centroidal_*: [linear momentum; angular momentum about the CoM], world axes");
  w.line("CentroidalMatrix centroidal_matrix;");
  w.line("Vector6 centroidal_bias;      // dJ_cmm * nu");
  w.line("Vector6 centroidal_momentum;  // J_cmm * nu");
  w.close("};");
  w.blank();
  w.close_namespace(c.ns());
  return w.text();
}

std::string emit_algorithms_header(const EmitContext& c) {
  CodeWriter w(c.banner_for("Kinematics and dynamics of '" + c.description.name +
                            "', specialized to the model. Allocation-free."));
  w.line("#pragma once");
  w.blank();
  w.line("#include <Eigen/Geometry>  // cross products");
  w.blank();
  w.line("#include \"", c.file("data.hpp"), "\"");
  w.blank();
  w.open_namespace(c.ns());
  w.blank();
  w.line("// Prerequisites are in brackets: call them first in the same tick.");
  w.line("void forward_kinematics(const Configuration& q, Data& d);");
  w.line("void forward_velocities(const DofVector& nu, Data& d);  // [forward_kinematics]");
  w.line("void frame_jacobians(Data& d);                          // [forward_kinematics]");
  w.line("void frame_biases(Data& d);                             // [forward_velocities]");
  w.line("void spatial_inertias(Data& d);                         // [forward_kinematics]");
  w.line("void mass_matrix(Data& d);                              // [spatial_inertias]");
  w.line("void factorize_mass_matrix(Data& d);                    // [mass_matrix]");
  w.line("// x <- M^-1 x for kNumDofs contiguous doubles (a vector or a matrix column).");
  w.line("void solve_mass_matrix(const Data& d, double* x);       // [factorize_mass_matrix]");
  w.line("// x <- L^-T x: half of the solve (M^-1 = L^-1 D^-1 L^-T); skips zero entries.");
  w.line("void solve_lower_transpose(const Data& d, double* x);   // [factorize_mass_matrix]");
  w.line("// M^-1 x for kNumDofs x 6 doubles, row-major: six right-hand sides at once.");
  w.line("void solve_mass_matrix6(const Data& d, double* x);      // [factorize_mass_matrix]");
  w.line("// The same for kNumDofs x 6 doubles, row-major (the six columns of one 6-D contact).");
  w.line("void solve_lower_transpose6(const Data& d, double* x);  // [factorize_mass_matrix]");
  w.line("void bias_forces(Data& d);               // [forward_velocities, spatial_inertias]");
  w.line("void gravity_forces(Data& d);            // [spatial_inertias]");
  w.line("// tau <- M(q) dnu + h(q, nu): recursive Newton-Euler.");
  w.line("void inverse_dynamics(const DofVector& dnu, Data& d,");
  w.line("                      DofVector& tau);   // [forward_velocities, spatial_inertias]");
  w.line("void center_of_mass(Data& d);            // [spatial_inertias]");
  w.line("void com_jacobian(Data& d);              // [center_of_mass]");
  w.line("void centroidal_matrix(Data& d);         // [mass_matrix, center_of_mass]");
  w.line("void centroidal_bias(Data& d);           // [bias_forces, center_of_mass]");
  w.line("void centroidal_momentum(Data& d);       // [centroidal_matrix, forward_velocities]");
  w.blank();
  w.line("// Everything above, in order: what a controller tick needs of one agent.");
  w.line("void update_all(const Configuration& q, const DofVector& nu, Data& d);");
  w.blank();
  w.line("// The same functions as static members, so that templates can take a model as a type.");
  w.open("struct Model");
  w.line("static constexpr int kNumJoints = " + c.ns() + "::kNumJoints;");
  w.line("static constexpr int kNumDofs = " + c.ns() + "::kNumDofs;");
  w.line("static constexpr int kNumFrames = " + c.ns() + "::kNumFrames;");
  w.line("using Data = " + c.ns() + "::Data;");
  w.line("using Configuration = " + c.ns() + "::Configuration;");
  w.line("using FrameId = " + c.ns() + "::FrameId;");
  w.line("using Joint = " + c.ns() + "::Joint;");
  w.line("static constexpr double kTotalMass_kg = " + c.ns() + "::kTotalMass_kg;");
  w.line("static constexpr double kGravity_m_s2 = " + c.ns() + "::kGravity_m_s2;");
  w.line("static constexpr const auto& kJointLimits = " + c.ns() + "::kJointLimits;");
  w.line("static constexpr const auto& kJointNames = " + c.ns() + "::kJointNames;");
  w.line("static constexpr const auto& kFrameNames = " + c.ns() + "::kFrameNames;");
  w.line("// The constant tables, for tools that build other representations (a simulated plant).");
  w.line("static constexpr const char* kModelName = " + c.ns() + "::kModelName;");
  w.line("static constexpr int kNumBodies = " + c.ns() + "::kNumBodies;");
  w.line("static constexpr const auto& kBodies = " + c.ns() + "::kBodies;");
  w.line("static constexpr const auto& kTopologicalOrder = " + c.ns() + "::kTopologicalOrder;");
  w.line("static constexpr const auto& kFrames = " + c.ns() + "::kFrames;");
  w.line("static constexpr const auto& kCollisions = " + c.ns() + "::kCollisions;");
  w.line("using Shape = " + c.ns() + "::Shape;");
  const char* forwards[] = {"frame_jacobians",   "frame_biases",          "spatial_inertias",
                            "mass_matrix",       "factorize_mass_matrix", "bias_forces",
                            "gravity_forces",    "center_of_mass",        "com_jacobian",
                            "centroidal_matrix", "centroidal_bias",       "centroidal_momentum"};
  w.line("static void forward_kinematics(const Configuration& q, Data& d) { ", c.ns(),
         "::forward_kinematics(q, d); }");
  w.line("static void forward_velocities(const DofVector& nu, Data& d) { ", c.ns(),
         "::forward_velocities(nu, d); }");
  for (const char* f : forwards)
    w.line("static void ", f, "(Data& d) { ", c.ns(), "::", f, "(d); }");
  w.line("static void solve_mass_matrix(const Data& d, double* x) { ", c.ns(),
         "::solve_mass_matrix(d, x); }");
  w.line("static void solve_lower_transpose(const Data& d, double* x) { ", c.ns(),
         "::solve_lower_transpose(d, x); }");
  w.line("static void solve_mass_matrix6(const Data& d, double* x) { ", c.ns(),
         "::solve_mass_matrix6(d, x); }");
  w.line("static void solve_lower_transpose6(const Data& d, double* x) { ", c.ns(),
         "::solve_lower_transpose6(d, x); }");
  w.line("static void inverse_dynamics(const DofVector& dnu, Data& d, DofVector& tau) { ", c.ns(),
         "::inverse_dynamics(dnu, d, tau); }");
  w.line("static void update_all(const Configuration& q, const DofVector& nu, Data& d) { ", c.ns(),
         "::update_all(q, nu, d); }");
  w.close("};");
  w.blank();
  w.close_namespace(c.ns());
  return w.text();
}

std::vector<GeneratedFile> emit_model(const EmitContext& c) {
  return {
      {c.file("model.hpp"), emit_model_header(c)},
      {c.file("data.hpp"), emit_data_header(c)},
      {c.file("algorithms.hpp"), emit_algorithms_header(c)},
      {c.file("kinematics.cpp"), emit_kinematics_source(c)},
      {c.file("dynamics.cpp"), emit_dynamics_source(c)},
      {c.file("factorization.cpp"), emit_factorization_source(c)},
      {c.file("centroidal.cpp"), emit_centroidal_source(c)},
  };
}

}  // namespace pact::codegen

// Forward kinematics, velocities, frame Jacobians and dJ*nu, specialized to the model:
// constant transforms are folded in, zero entries skipped, and every joint turns about z.
#include "code_writer.hpp"
#include "emit.hpp"

namespace pact::codegen {
namespace {

std::string at(const std::string& m, int r, int k) {
  return m + "(" + std::to_string(r) + ", " + std::to_string(k) + ")";
}

// out(r, k) = sum_i in(r, i) * C(i, k): a rotation times a constant rotation.
void emit_rotation_times_constant(CodeWriter& w, const std::string& in, const Eigen::Matrix3d& C,
                                  const std::string& out_prefix) {
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) {
      std::vector<std::pair<double, std::string>> terms;
      for (int i = 0; i < 3; ++i) terms.emplace_back(C(i, k), at(in, r, i));
      w.line("const double ", out_prefix, r, k, " = ", linear_combination(terms), ";");
    }
  }
}

// out = base + R * t for a constant t (no code for zero entries).
void emit_point(CodeWriter& w, const std::string& out, const std::string& base,
                const std::string& R, const Eigen::Vector3d& t) {
  for (int r = 0; r < 3; ++r) {
    std::vector<std::pair<double, std::string>> terms{{1.0, base + "(" + std::to_string(r) + ")"}};
    for (int i = 0; i < 3; ++i) terms.emplace_back(t(i), at(R, r, i));
    w.line(out, "(", r, ") = ", linear_combination(terms), ";");
  }
}

void emit_forward_kinematics(CodeWriter& w, const EmitContext& c) {
  const auto& t = c.tree;
  w.open("void forward_kinematics(const Configuration& q, Data& d)");
  w.line("d.body_rotation[0] = q.base_rotation;");
  w.line("d.body_position_m[0] = q.base_position_m;");
  for (std::size_t i = 1; i < t.topological.size(); ++i) {
    const int k = t.topological[i];
    const Body& b = t.bodies[k];
    w.open("");
    w.line("// body ", k, ": joint ", b.joint, " moves ", b.link);
    w.line("const Matrix3& Rp = d.body_rotation[", b.parent, "];");
    w.line("const double c = std::cos(q.joint_positions_rad(", k - 1, "));");
    w.line("const double s = std::sin(q.joint_positions_rad(", k - 1, "));");
    emit_rotation_times_constant(w, "Rp", b.parent_X_body.R, "a");
    w.line("Matrix3& R = d.body_rotation[", k, "];");
    for (int r = 0; r < 3; ++r) {
      w.line("R(", r, ", 0) = c * a", r, "0 + s * a", r, "1;");
      w.line("R(", r, ", 1) = c * a", r, "1 - s * a", r, "0;");
      w.line("R(", r, ", 2) = a", r, "2;");
    }
    emit_point(w, "d.body_position_m[" + std::to_string(k) + "]",
               "d.body_position_m[" + std::to_string(b.parent) + "]", "Rp", b.parent_X_body.p);
    w.close();
  }
  for (std::size_t f = 0; f < t.frames.size(); ++f) {
    const Frame& fr = t.frames[f];
    w.open("");
    w.line("// frame ", fr.name, " on body ", fr.body);
    w.line("const Matrix3& Rb = d.body_rotation[", fr.body, "];");
    emit_rotation_times_constant(w, "Rb", fr.body_X_frame.R, "a");
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < 3; ++k)
        w.line("d.frame_rotation[", f, "](", r, ", ", k, ") = a", r, k, ";");
    }
    emit_point(w, "d.frame_position_m[" + std::to_string(f) + "]",
               "d.body_position_m[" + std::to_string(fr.body) + "]", "Rb", fr.body_X_frame.p);
    w.close();
  }
  w.close();
}

void emit_forward_velocities(CodeWriter& w) {
  w.open("void forward_velocities(const DofVector& nu, Data& d)");
  w.line("d.nu = nu;");
  w.line("d.body_origin_velocity_m_s[0] = nu.head<3>();");
  w.line("d.body_angular_velocity_rad_s[0] = nu.segment<3>(3);");
  w.line("d.body_angular_bias_rad_s2[0].setZero();");
  w.line("d.body_origin_bias_m_s2[0].setZero();");
  w.open("for (int i = 1; i < kNumBodies; ++i)");
  w.line("const int k = kTopologicalOrder[i];");
  w.line("const int p = kBodies[k].parent;");
  w.line("const Vector3& wp = d.body_angular_velocity_rad_s[p];");
  w.line("const Vector3 z = d.body_rotation[k].col(2);");
  w.line("const double qd = nu(k + 5);");
  w.line("const Vector3 r = d.body_position_m[k] - d.body_position_m[p];");
  w.line("d.body_origin_velocity_m_s[k] = d.body_origin_velocity_m_s[p] + wp.cross(r);");
  w.line("d.body_origin_bias_m_s2[k] =");
  w.line(
      "    d.body_origin_bias_m_s2[p] + d.body_angular_bias_rad_s2[p].cross(r) + "
      "wp.cross(wp.cross(r));");
  w.line("d.body_angular_bias_rad_s2[k] = d.body_angular_bias_rad_s2[p] + wp.cross(z) * qd;");
  w.line("d.body_angular_velocity_rad_s[k] = wp + z * qd;");
  w.close();
  w.close();
}

void emit_frame_jacobians(CodeWriter& w, const EmitContext& c) {
  const auto& t = c.tree;
  w.open("void frame_jacobians(Data& d)");
  for (std::size_t f = 0; f < t.frames.size(); ++f) {
    const Frame& fr = t.frames[f];
    w.open("");
    w.line("// ", fr.name, "; the base columns' constant entries are set in Data()");
    w.line("FrameJacobian& J = d.frame_jacobian[", f, "];");
    w.line("const Vector3& pf = d.frame_position_m[", f, "];");
    w.line("const Vector3 rb = pf - d.body_position_m[0];");
    w.line("J(0, 4) = rb.z();");
    w.line("J(0, 5) = -rb.y();");
    w.line("J(1, 3) = -rb.z();");
    w.line("J(1, 5) = rb.x();");
    w.line("J(2, 3) = rb.y();");
    w.line("J(2, 4) = -rb.x();");
    for (int k : c.joint_chain(fr.body)) {
      const int col = EmitContext::dof_of(k);
      w.open("");
      w.line("const Vector3 z = d.body_rotation[", k, "].col(2);");
      w.line("J.block<3, 1>(0, ", col, ") = z.cross(pf - d.body_position_m[", k, "]);");
      w.line("J.block<3, 1>(3, ", col, ") = z;");
      w.close();
    }
    w.close();
  }
  w.close();
}

void emit_frame_biases(CodeWriter& w, const EmitContext& c) {
  const auto& t = c.tree;
  w.open("void frame_biases(Data& d)");
  for (std::size_t f = 0; f < t.frames.size(); ++f) {
    const Frame& fr = t.frames[f];
    const std::string B = std::to_string(fr.body);
    w.open("");
    w.line("// ", fr.name);
    w.line("const Vector3& w = d.body_angular_velocity_rad_s[", B, "];");
    w.line("const Vector3 r = d.frame_position_m[", f, "] - d.body_position_m[", B, "];");
    w.line("d.frame_bias[", f, "].head<3>() = d.body_origin_bias_m_s2[", B,
           "] + d.body_angular_bias_rad_s2[", B, "].cross(r) + w.cross(w.cross(r));");
    w.line("d.frame_bias[", f, "].tail<3>() = d.body_angular_bias_rad_s2[", B, "];");
    w.close();
  }
  w.close();
}

void emit_data_constructor(CodeWriter& w) {
  w.open("Data::Data()");
  w.line("for (auto& R : body_rotation) R.setIdentity();");
  w.line("for (auto& p : body_position_m) p.setZero();");
  w.line("for (auto& R : frame_rotation) R.setIdentity();");
  w.line("for (auto& p : frame_position_m) p.setZero();");
  w.line("nu.setZero();");
  w.line("for (auto* group : {&body_angular_velocity_rad_s, &body_origin_velocity_m_s,");
  w.line("                    &body_angular_bias_rad_s2, &body_origin_bias_m_s2}) {");
  w.line("  for (auto& v : *group) v.setZero();");
  w.line("}");
  w.open("for (auto& J : frame_jacobian)");
  w.line("J.setZero();");
  w.line("J.block<3, 3>(0, 0).setIdentity();  // d(frame origin) / d(base origin)");
  w.line("J.block<3, 3>(3, 3).setIdentity();  // omega_frame / omega_base");
  w.close();
  w.line("for (auto& b : frame_bias) b.setZero();");
  w.line("mass_matrix.setZero();");
  w.line("mass_factor.setZero();");
  w.line("mass_factor_inv_diagonal.setZero();");
  w.line("bias_forces.setZero();");
  w.line("gravity_forces.setZero();");
  w.line("com_position_m.setZero();");
  w.line("com_jacobian.setZero();");
  w.line("com_jacobian.block<3, 3>(0, 0).setIdentity();");
  w.line("centroidal_matrix.setZero();");
  w.line("centroidal_bias.setZero();");
  w.line("centroidal_momentum.setZero();");
  w.close();
}

}  // namespace

std::string emit_kinematics_source(const EmitContext& c) {
  CodeWriter w(c.banner_for("Forward kinematics, velocities, frame Jacobians and dJ*nu."));
  w.line("#include <cmath>");
  w.blank();
  w.line("#include \"", c.file("algorithms.hpp"), "\"");
  w.blank();
  w.open_namespace(c.ns());
  w.blank();
  emit_data_constructor(w);
  w.blank();
  emit_forward_kinematics(w, c);
  w.blank();
  emit_forward_velocities(w);
  w.blank();
  emit_frame_jacobians(w, c);
  w.blank();
  emit_frame_biases(w, c);
  w.blank();
  w.open("void update_all(const Configuration& q, const DofVector& nu, Data& d)");
  for (const char* f :
       {"forward_kinematics(q, d)", "forward_velocities(nu, d)", "frame_jacobians(d)",
        "frame_biases(d)", "spatial_inertias(d)", "mass_matrix(d)", "factorize_mass_matrix(d)",
        "bias_forces(d)", "gravity_forces(d)", "center_of_mass(d)", "com_jacobian(d)",
        "centroidal_matrix(d)", "centroidal_bias(d)", "centroidal_momentum(d)"}) {
    w.line(f, ";");
  }
  w.close();
  w.blank();
  w.close_namespace(c.ns());
  return w.text();
}

}  // namespace pact::codegen

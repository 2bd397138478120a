// Forward kinematics, velocities, frame Jacobians and dJ*nu. The first three are loops over the
// constant tables (bodies, frames, each frame's joints), dJ*nu is written out per frame; every
// joint turns about the z axis of its body.
#include "code_writer.hpp"
#include "emit.hpp"

namespace pact::codegen {
namespace {

// Loops over the body and frame tables. Written out, one block per body with every constant
// folded in, forward kinematics was twice as fast alone, and 15 KB of code that the rest of the
// bundle evicts from the instruction cache: in the bundle the loop is faster.
void emit_forward_kinematics(CodeWriter& w) {
  w.open("void forward_kinematics(const Configuration& q, Data& d)");
  w.line("d.body_rotation[0] = q.base_rotation;");
  w.line("d.body_position_m[0] = q.base_position_m;");
  w.line("double sine[kNumJoints], cosine[kNumJoints];");
  w.line("joint_sincos(q.joint_positions_rad, sine, cosine);");
  w.line("// the last body's pose: the next body's parent's, except where the tree branches;");
  w.line("// its rotation as three columns (a Matrix3 local was kept in memory, its columns read");
  w.line("// across the halves it was written in)");
  w.line(
      "Vector3 x = q.base_rotation.col(0), y = q.base_rotation.col(1), z = "
      "q.base_rotation.col(2);");
  w.line("Vector3 p = q.base_position_m;");
  w.line("int previous = 0;");
  w.open("for (int i = 1; i < kNumBodies; ++i)");
  w.line("const int k = kTopologicalOrder[i];");
  w.line("const BodyTable& b = kBodies[k];");
  w.open("if (b.parent != previous)");
  w.line("x = d.body_rotation[b.parent].col(0);");
  w.line("y = d.body_rotation[b.parent].col(1);");
  w.line("z = d.body_rotation[b.parent].col(2);");
  w.line("p = d.body_position_m[b.parent];");
  w.close();
  w.line("const double* C = b.parent_R_body;  // row-major");
  w.line("const double* t = b.parent_p_body_m;");
  w.line("// the joint frame at zero angle, [x y z] C, then the turn about its z axis");
  w.line("const Vector3 a0 = C[0] * x + C[3] * y + C[6] * z;");
  w.line("const Vector3 a1 = C[1] * x + C[4] * y + C[7] * z;");
  w.line("const Vector3 a2 = C[2] * x + C[5] * y + C[8] * z;");
  w.line("const double c = cosine[k - 1], s = sine[k - 1];");
  w.line("p = p + t[0] * x + t[1] * y + t[2] * z;");
  w.line("x = c * a0 + s * a1;");
  w.line("y = c * a1 - s * a0;");
  w.line("z = a2;");
  w.line("d.body_rotation[k].col(0) = x;");
  w.line("d.body_rotation[k].col(1) = y;");
  w.line("d.body_rotation[k].col(2) = z;");
  w.line("d.body_position_m[k] = p;");
  w.line("previous = k;");
  w.close();
  w.open("for (int f = 0; f < kNumFrames; ++f)");
  w.line("const FrameTable& fr = kFrames[f];");
  w.line("const Matrix3& Rb = d.body_rotation[fr.body];");
  w.line("const double* C = fr.body_R_frame;  // row-major");
  w.line("const double* t = fr.body_p_frame_m;");
  w.line("Matrix3& R = d.frame_rotation[f];");
  w.line("R.col(0) = C[0] * Rb.col(0) + C[3] * Rb.col(1) + C[6] * Rb.col(2);");
  w.line("R.col(1) = C[1] * Rb.col(0) + C[4] * Rb.col(1) + C[7] * Rb.col(2);");
  w.line("R.col(2) = C[2] * Rb.col(0) + C[5] * Rb.col(1) + C[8] * Rb.col(2);");
  w.line(
      "d.frame_position_m[f] = d.body_position_m[fr.body] + t[0] * Rb.col(0) + t[1] * Rb.col(1) "
      "+ t[2] * Rb.col(2);");
  w.close();
  w.close();
}

// The parent's vectors are carried in locals from one body to the next along a chain, and
// read back from Data only where the chain branches: read straight after the previous
// iteration stored them, the cross products' unaligned pair loads cannot be forwarded from
// those stores, a stall per body.
void emit_forward_velocities(CodeWriter& w) {
  w.open("void forward_velocities(const DofVector& nu, Data& d)");
  w.line("d.nu = nu;");
  w.line("d.body_origin_velocity_m_s[0] = nu.head<3>();");
  w.line("d.body_angular_velocity_rad_s[0] = nu.segment<3>(3);");
  w.line("d.body_angular_bias_rad_s2[0].setZero();");
  w.line("d.body_origin_bias_m_s2[0].setZero();");
  w.line("// the last body's vectors: the next body's parent's, except where the tree branches");
  w.line("Vector3 wp = nu.segment<3>(3), vp = nu.head<3>(), ap = Vector3::Zero(), bp = ap;");
  w.line("int previous = 0;");
  w.open("for (int i = 1; i < kNumBodies; ++i)");
  w.line("const int k = kTopologicalOrder[i];");
  w.line("const int p = kBodies[k].parent;");
  w.open("if (p != previous)");
  w.line("wp = d.body_angular_velocity_rad_s[p];");
  w.line("vp = d.body_origin_velocity_m_s[p];");
  w.line("ap = d.body_angular_bias_rad_s2[p];");
  w.line("bp = d.body_origin_bias_m_s2[p];");
  w.close();
  w.line("const Vector3 z = d.body_rotation[k].col(2);");
  w.line("const double qd = nu(k + 5);");
  w.line("const Vector3 r = d.body_position_m[k] - d.body_position_m[p];");
  w.line("const Vector3 v = vp + wp.cross(r);");
  w.line("const Vector3 b = bp + ap.cross(r) + wp.cross(wp.cross(r));");
  w.line("const Vector3 a = ap + wp.cross(z) * qd;");
  w.line("const Vector3 wk = wp + z * qd;");
  w.line("d.body_origin_velocity_m_s[k] = v;");
  w.line("d.body_origin_bias_m_s2[k] = b;");
  w.line("d.body_angular_bias_rad_s2[k] = a;");
  w.line("d.body_angular_velocity_rad_s[k] = wk;");
  w.line("wp = wk;");
  w.line("vp = v;");
  w.line("ap = a;");
  w.line("bp = b;");
  w.line("previous = k;");
  w.close();
  w.close();
}

// A loop over a constant table of each frame's joints: written out, the columns were 7.5 KB of
// code for 70 ns of work.
void emit_frame_jacobians(CodeWriter& w, const EmitContext& c) {
  const auto& t = c.tree;
  std::string first = "constexpr int kChainFirst[] = {0", chain;
  int n = 0;
  for (const Frame& fr : t.frames) {
    for (const int k : c.joint_chain(fr.body)) chain += (n++ ? ", " : "") + std::to_string(k);
    first += ", " + std::to_string(n);
  }
  w.open_namespace("");
  w.line("// The bodies whose joints move frame f: kChain[kChainFirst[f] ... kChainFirst[f + 1]).");
  w.line(first, "};");
  w.line("constexpr int kChain[] = {", n ? chain : "0", "};");
  w.line("}  // namespace");
  w.blank();
  w.open("void frame_jacobians(Data& d)");
  w.open("for (int f = 0; f < kNumFrames; ++f)");
  w.line("// the base columns' constant entries are set in Data()");
  w.line("FrameJacobian& J = d.frame_jacobian[f];");
  w.line("const Vector3& pf = d.frame_position_m[f];");
  w.line("const Vector3 rb = pf - d.body_position_m[0];");
  w.line("J(0, 4) = rb.z();");
  w.line("J(0, 5) = -rb.y();");
  w.line("J(1, 3) = -rb.z();");
  w.line("J(1, 5) = rb.x();");
  w.line("J(2, 3) = rb.y();");
  w.line("J(2, 4) = -rb.x();");
  w.open("for (int n = kChainFirst[f]; n < kChainFirst[f + 1]; ++n)");
  w.line("const int k = kChain[n];");
  w.line("const Vector3 z = d.body_rotation[k].col(2);");
  w.line("J.block<3, 1>(0, k + 5) = z.cross(pf - d.body_position_m[k]);");
  w.line("J.block<3, 1>(3, k + 5) = z;");
  w.close();
  w.close();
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
  w.line("                    &body_angular_bias_rad_s2, &body_origin_bias_m_s2,");
  w.line("                    &joint_axis_moment_m}) {");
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

// sin and cos of all joint positions at once. The library's sincos takes about 15 ns a joint,
// as much as the rest of forward kinematics; this one is branch-free, so the compiler runs two
// joints per instruction. x = n pi/2 + r with |r| <= pi/4 (Cody-Waite reduction in two parts),
// the fdlibm polynomial kernels on r (below an ulp there), then the quadrant of n. Beyond 1e5 rad
// (a continuous joint wound many times) and for non-finite input, std::sin and std::cos take over.
void emit_joint_sincos(CodeWriter& w) {
  w.open("void joint_sincos(const JointVector& q, double* sine, double* cosine)");
  w.line("const double* x = q.data();");
  w.line("double quadrant[kNumJoints];");
  w.open("for (int j = 0; j < kNumJoints; ++j)");
  w.line(
      "constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to integer");
  w.line("const double n = (x[j] * 6.36619772367581382433e-01 + kRound) - kRound;");
  w.line(
      "const double r = (x[j] - n * 1.57079632673412561417e+00) - n * 6.07710050650619224932e-11;");
  w.line("const double z = r * r;");
  w.line("const double ps = 8.33333333332248946124e-03 +");
  w.line("                  z * (-1.98412698298579493134e-04 +");
  w.line("                       z * (2.75573137070700676789e-06 +");
  w.line(
      "                            z * (-2.50507602534068634195e-08 + z * "
      "1.58969099521155010221e-10)));");
  w.line("const double pc = z * (4.16666666666666019037e-02 +");
  w.line("                       z * (-1.38888888888741095749e-03 +");
  w.line("                            z * (2.48015872894767294178e-05 +");
  w.line("                                 z * (-2.75573143513906633035e-07 +");
  w.line("                                      z * (2.08757232129817482790e-09 +");
  w.line("                                           z * -1.13596475577881948265e-11)))));");
  w.line("const double hz = 0.5 * z;");
  w.line("const double one_minus_hz = 1.0 - hz;");
  w.line("quadrant[j] = n;");
  w.line("sine[j] = r + (z * r) * (-1.66666666666666324348e-01 + z * ps);");
  w.line("cosine[j] = one_minus_hz + (((1.0 - one_minus_hz) - hz) + z * pc);");
  w.close();
  w.line("// sin(x) = sin r cos(n pi/2) + cos r sin(n pi/2), the factors exactly 0 or +-1");
  w.line("constexpr double kCos[4] = {1.0, 0.0, -1.0, 0.0}, kSin[4] = {0.0, 1.0, 0.0, -1.0};");
  w.open("for (int j = 0; j < kNumJoints; ++j)");
  w.open("if (!(std::abs(x[j]) <= 1e5))");
  w.line("sine[j] = std::sin(x[j]);");
  w.line("cosine[j] = std::cos(x[j]);");
  w.line("continue;");
  w.close();
  w.line("const int n = static_cast<int>(quadrant[j]) & 3;");
  w.line("const double sr = sine[j], cr = cosine[j];");
  w.line("sine[j] = sr * kCos[n] + cr * kSin[n];");
  w.line("cosine[j] = cr * kCos[n] - sr * kSin[n];");
  w.close();
  w.close();
}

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
  w.open_namespace("");
  w.blank();
  emit_joint_sincos(w);
  w.blank();
  w.line("}  // namespace");
  w.blank();
  emit_forward_kinematics(w);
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

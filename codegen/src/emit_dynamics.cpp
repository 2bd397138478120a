// Spatial inertias, the mass matrix (composite rigid bodies), Newton-Euler inverse dynamics,
// bias and gravity forces. All spatial quantities are in world axes about the base origin, so
// composite inertias are plain sums and joint motion axes come straight from the rotations.
#include "code_writer.hpp"
#include "emit.hpp"

namespace pact::codegen {
namespace {

void emit_spatial_inertias(CodeWriter& w, const EmitContext& c) {
  (void)c;
  w.open("void spatial_inertias(Data& d)");
  w.line("const Vector3& pB = d.body_position_m[0];");
  w.open("for (int k = 0; k < kNumBodies; ++k)");
  w.line("const BodyTable& b = kBodies[k];");
  w.line("const Matrix3& R = d.body_rotation[k];");
  w.line("SpatialInertia& s = d.body_inertia[k];");
  w.line("const double* i = b.inertia_kgm2;");
  w.line("Matrix3 I;");
  w.line("I << i[0], i[1], i[2], i[1], i[3], i[4], i[2], i[4], i[5];");
  w.line("// CoM relative to the base origin, world axes");
  w.line(
      "const Vector3 c = (d.body_position_m[k] - pB) + R * Vector3(b.com_m[0], b.com_m[1], "
      "b.com_m[2]);");
  w.line("s.mass_kg = b.mass_kg;");
  w.line("s.first_moment_kgm = b.mass_kg * c;");
  w.line(
      "d.joint_axis_moment_m[k] = (d.body_position_m[k] - pB).cross(R.col(2));  // 0 for the base");
  w.line("const Matrix3 T = R * I;");
  w.line("s.rotational_kgm2.noalias() = T * R.transpose();");
  w.line(
      "s.rotational_kgm2 += b.mass_kg * (c.squaredNorm() * Matrix3::Identity() - c * "
      "c.transpose());");
  w.close();
  w.close();
}

// Motion subspaces S = [z; r x z] of every joint, world axes about the base origin: z is the
// last column of the body's rotation, r x z was stored by spatial_inertias.
void emit_motion_axes(CodeWriter& w) {
  w.line("const auto& Sv = d.joint_axis_moment_m;  // linear parts of the joint axes");
  w.line("auto Sw = [&d](int k) { return d.body_rotation[k].col(2); };  // angular parts");
}

// The recursions below are loops over the constant topology: their bodies are the same for
// every joint, and compact code keeps the whole tick in the instruction cache.
void emit_mass_matrix(CodeWriter& w, const EmitContext& c) {
  const auto& t = c.tree;
  // The joint bodies from each body up to the base, from a table: walked through the parents,
  // each step waited for the load of the last.
  std::string first = "constexpr int kChainFirst[] = {0", chain;
  int count = 0;
  for (int k = 1; k < static_cast<int>(t.bodies.size()); ++k) {
    for (const int a : c.joint_chain(k)) chain += (count++ ? ", " : "") + std::to_string(a);
    first += ", " + std::to_string(count);
  }
  w.open_namespace("");
  w.line("// Body k's joint and the joints above it, nearest first:");
  w.line("// kChain[kChainFirst[k - 1] ... kChainFirst[k]).");
  w.line(first, "};");
  w.line("constexpr int kChain[] = {", chain, "};");
  w.line("}  // namespace");
  w.blank();
  w.open("void mass_matrix(Data& d)");
  w.line("auto& Ic = d.composite_inertia;");
  w.line("Ic = d.body_inertia;");
  w.line("// the last sum, carried in locals: the next body's composite, except where the tree");
  w.line("// branches (each sum stored and read straight back was a chain of store-to-load waits)");
  w.line("double cm = 0.0;");
  w.line("Vector3 ch = Vector3::Zero();");
  w.line("Matrix3 cI = Matrix3::Zero();");
  w.line("int carried = -1;");
  w.open("for (int i = kNumBodies - 1; i > 0; --i)");
  w.line("const int k = kTopologicalOrder[i];");
  w.open("if (k != carried)");
  w.line("cm = Ic[k].mass_kg;");
  w.line("ch = Ic[k].first_moment_kgm;");
  w.line("cI = Ic[k].rotational_kgm2;");
  w.close();
  w.line("carried = kBodies[k].parent;");
  w.line("SpatialInertia& s = Ic[carried];");
  w.line("cm += s.mass_kg;");
  w.line("ch += s.first_moment_kgm;");
  w.line("cI += s.rotational_kgm2;");
  w.line("s.mass_kg = cm;");
  w.line("s.first_moment_kgm = ch;");
  w.line("s.rotational_kgm2 = cI;");
  w.close();
  w.line("MassMatrix& M = d.mass_matrix;");
  emit_motion_axes(w);
  w.open("");
  w.line("// base block: [m 1, -h^; h^, I] in the order [linear; angular]");
  w.line("const SpatialInertia& s = Ic[0];");
  w.line("const Vector3& h = s.first_moment_kgm;");
  w.line("M.block<3, 3>(0, 0) = s.mass_kg * Matrix3::Identity();");
  w.line("M.block<3, 3>(0, 3) << 0.0, h.z(), -h.y(), -h.z(), 0.0, h.x(), h.y(), -h.x(), 0.0;");
  w.line("M.block<3, 3>(3, 0) = M.block<3, 3>(0, 3).transpose();");
  w.line("M.block<3, 3>(3, 3) = s.rotational_kgm2;");
  w.close();
  w.open("for (int k = 1; k < kNumBodies; ++k)");
  w.line("// momentum of the subtree of joint k moved at unit rate, seen by every joint above it");
  w.line("const SpatialInertia& s = Ic[k];");
  w.line("const Vector3 n = s.rotational_kgm2 * Sw(k) + s.first_moment_kgm.cross(Sv[k]);");
  w.line("const Vector3 f = s.mass_kg * Sv[k] - s.first_moment_kgm.cross(Sw(k));");
  w.line("const int col = k + 5;");
  w.open("for (int i = kChainFirst[k - 1]; i < kChainFirst[k]; ++i)");
  w.line("const int a = kChain[i];");
  w.line("M(a + 5, col) = Sw(a).dot(n) + Sv[a].dot(f);");
  w.line("M(col, a + 5) = M(a + 5, col);");
  w.close();
  w.line("M.block<3, 1>(0, col) = f;");
  w.line("M.block<3, 1>(3, col) = n;");
  w.line("M.block<1, 3>(col, 0) = f.transpose();");
  w.line("M.block<1, 3>(col, 3) = n.transpose();");
  w.close();
  w.close();
}

// Recursive Newton-Euler with the gravity trick (the base accelerates up at g). With
// kWithAcceleration false, dnu is taken as zero: h(q, nu).
void emit_rnea(CodeWriter& w) {
  w.line("template <bool kWithAcceleration>");
  w.open("void rnea(const DofVector& dnu, const Data& d, DofVector& tau)");
  emit_motion_axes(w);
  w.line("std::array<Vector3, kNumBodies> Vw, Vv, Aw, Av, Fn, Ff;  // spatial [angular; linear]");
  w.line("// base: spatial velocity about the (fixed) point at the base origin, and acceleration");
  w.line("Vw[0] = d.body_angular_velocity_rad_s[0];");
  w.line("Vv[0] = d.body_origin_velocity_m_s[0];");
  w.line("Aw[0].setZero();");
  w.line("Av[0] = -Vw[0].cross(Vv[0]) + Vector3(0.0, 0.0, kGravity_m_s2);");
  w.open("if constexpr (kWithAcceleration)");
  w.line("Aw[0] += dnu.segment<3>(3);");
  w.line("Av[0] += dnu.head<3>();");
  w.close();
  w.open("for (int i = 1; i < kNumBodies; ++i)");
  w.line("const int k = kTopologicalOrder[i];");
  w.line("const int p = kBodies[k].parent;");
  w.line("const double qd = d.nu(k + 5);");
  w.line("Vw[k] = Vw[p] + Sw(k) * qd;");
  w.line("Vv[k] = Vv[p] + Sv[k] * qd;");
  w.line("Aw[k] = Aw[p] + Vw[p].cross(Sw(k)) * qd;");
  w.line("Av[k] = Av[p] + (Vw[p].cross(Sv[k]) + Vv[p].cross(Sw(k))) * qd;");
  w.open("if constexpr (kWithAcceleration)");
  w.line("Aw[k] += Sw(k) * dnu(k + 5);");
  w.line("Av[k] += Sv[k] * dnu(k + 5);");
  w.close();
  w.close();
  w.open("for (int k = 0; k < kNumBodies; ++k)");
  w.line("const SpatialInertia& s = d.body_inertia[k];");
  w.line("// momentum I V, then force I A + V x* (I V)");
  w.line("const Vector3 pn = s.rotational_kgm2 * Vw[k] + s.first_moment_kgm.cross(Vv[k]);");
  w.line("const Vector3 pf = s.mass_kg * Vv[k] - s.first_moment_kgm.cross(Vw[k]);");
  w.line("Fn[k] = s.rotational_kgm2 * Aw[k] + s.first_moment_kgm.cross(Av[k]) + Vw[k].cross(pn) +");
  w.line("        Vv[k].cross(pf);");
  w.line("Ff[k] = s.mass_kg * Av[k] - s.first_moment_kgm.cross(Aw[k]) + Vw[k].cross(pf);");
  w.close();
  w.line("// the last sum carried in locals, as the composite inertias of mass_matrix");
  w.line("Vector3 fn = Vector3::Zero(), ff = Vector3::Zero();");
  w.line("int carried = -1;");
  w.open("for (int i = kNumBodies - 1; i > 0; --i)");
  w.line("const int k = kTopologicalOrder[i];");
  w.open("if (k != carried)");
  w.line("fn = Fn[k];");
  w.line("ff = Ff[k];");
  w.close();
  w.line("tau(k + 5) = Sw(k).dot(fn) + Sv[k].dot(ff);");
  w.line("carried = kBodies[k].parent;");
  w.line("fn += Fn[carried];");
  w.line("ff += Ff[carried];");
  w.line("Fn[carried] = fn;");
  w.line("Ff[carried] = ff;");
  w.close();
  w.line("tau.head<3>() = Ff[0];");
  w.line("tau.segment<3>(3) = Fn[0];");
  w.close();
}

void emit_gravity(CodeWriter& w) {
  w.open("void gravity_forces(Data& d)");
  w.line("// g(q) = -(generalized force of gravity): subtree mass and first moment suffice");
  emit_motion_axes(w);
  w.line("std::array<double, kNumBodies> m;");
  w.line("std::array<Vector3, kNumBodies> h;");
  w.open("for (int k = 0; k < kNumBodies; ++k)");
  w.line("m[k] = d.body_inertia[k].mass_kg;");
  w.line("h[k] = d.body_inertia[k].first_moment_kgm;");
  w.close();
  w.line("const Vector3 up(0.0, 0.0, kGravity_m_s2);");
  w.open("for (int i = kNumBodies - 1; i > 0; --i)");
  w.line("const int k = kTopologicalOrder[i];");
  w.line("const int p = kBodies[k].parent;");
  w.line("d.gravity_forces(k + 5) = Sw(k).dot(h[k].cross(up)) + Sv[k].dot(m[k] * up);");
  w.line("m[p] += m[k];");
  w.line("h[p] += h[k];");
  w.close();
  w.line("d.gravity_forces.head<3>() = m[0] * up;");
  w.line("d.gravity_forces.segment<3>(3) = h[0].cross(up);");
  w.close();
}

}  // namespace

std::string emit_dynamics_source(const EmitContext& c) {
  CodeWriter w(
      c.banner_for("Spatial inertias, mass matrix (CRBA), inverse dynamics (RNEA), "
                   "bias and gravity forces."));
  w.line("#include \"", c.file("algorithms.hpp"), "\"");
  w.blank();
  w.open_namespace(c.ns());
  w.open_namespace("");
  w.blank();
  emit_rnea(w);
  w.blank();
  w.line("}  // namespace");
  w.blank();
  emit_spatial_inertias(w, c);
  w.blank();
  emit_mass_matrix(w, c);
  w.blank();
  w.open("void bias_forces(Data& d)");
  w.line("rnea<false>(d.nu, d, d.bias_forces);");
  w.close();
  w.blank();
  w.open("void inverse_dynamics(const DofVector& dnu, Data& d, DofVector& tau)");
  w.line("rnea<true>(dnu, d, tau);");
  w.close();
  w.blank();
  emit_gravity(w);
  w.blank();
  w.close_namespace(c.ns());
  return w.text();
}

}  // namespace pact::codegen

// Centre of mass, its Jacobian, and the centroidal momentum matrix and bias. The CMM is the
// base rows of M moved from the base origin to the CoM; its bias is the base rows of the
// Coriolis part of h moved likewise (both are rates of the same momentum).
#include "code_writer.hpp"
#include "emit.hpp"

namespace pact::codegen {

std::string emit_centroidal_source(const EmitContext& c) {
  CodeWriter w(c.banner_for("Centre of mass, CoM Jacobian, centroidal momentum matrix and bias."));
  w.line("#include \"", c.file("algorithms.hpp"), "\"");
  w.blank();
  w.open_namespace(c.ns());
  w.blank();
  w.open("void center_of_mass(Data& d)");
  w.line("Vector3 h = d.body_inertia[0].first_moment_kgm;");
  w.line("for (int k = 1; k < kNumBodies; ++k) h += d.body_inertia[k].first_moment_kgm;");
  w.line("d.com_position_m = d.body_position_m[0] + h / kTotalMass_kg;");
  w.close();
  w.blank();
  w.open("void com_jacobian(Data& d)");
  w.line("ComJacobian& J = d.com_jacobian;  // base linear block is the constant identity");
  w.line("const Vector3 g = d.com_position_m - d.body_position_m[0];");
  w.line("J(0, 4) = g.z();");
  w.line("J(0, 5) = -g.y();");
  w.line("J(1, 3) = -g.z();");
  w.line("J(1, 5) = g.x();");
  w.line("J(2, 3) = g.y();");
  w.line("J(2, 4) = -g.x();");
  w.line("// a joint moves its subtree's CoM: z x (c_sub - p_joint) m_sub / m");
  w.line("std::array<double, kNumBodies> m;");
  w.line("std::array<Vector3, kNumBodies> h;");
  w.open("for (int k = 0; k < kNumBodies; ++k)");
  w.line("m[k] = d.body_inertia[k].mass_kg;");
  w.line("h[k] = d.body_inertia[k].first_moment_kgm;");
  w.close();
  w.line("constexpr double kInvMass = 1.0 / kTotalMass_kg;");
  w.open("for (int i = kNumBodies - 1; i > 0; --i)");
  w.line("const int k = kTopologicalOrder[i];");
  w.line("const int p = kBodies[k].parent;");
  w.line("const Vector3 r = d.body_position_m[k] - d.body_position_m[0];");
  w.line("J.col(k + 5) = d.body_rotation[k].col(2).cross(h[k] - m[k] * r) * kInvMass;");
  w.line("m[p] += m[k];");
  w.line("h[p] += h[k];");
  w.close();
  w.close();
  w.blank();
  w.open("void centroidal_matrix(Data& d)");
  w.line("const Vector3 g = d.com_position_m - d.body_position_m[0];");
  w.open("for (int k = 0; k < kNumDofs; ++k)");
  w.line("const Vector3 l = d.mass_matrix.block<3, 1>(0, k);");
  w.line("d.centroidal_matrix.block<3, 1>(0, k) = l;");
  w.line("d.centroidal_matrix.block<3, 1>(3, k) = d.mass_matrix.block<3, 1>(3, k) - g.cross(l);");
  w.close();
  w.close();
  w.blank();
  w.open("void centroidal_bias(Data& d)");
  w.line("// base rows of C(q, nu) nu: h without gravity's [m up; m g x up]");
  w.line("const Vector3 g = d.com_position_m - d.body_position_m[0];");
  w.line("const Vector3 up(0.0, 0.0, kGravity_m_s2);");
  w.line("const Vector3 f = d.bias_forces.head<3>() - kTotalMass_kg * up;");
  w.line("const Vector3 n = d.bias_forces.segment<3>(3) - kTotalMass_kg * g.cross(up);");
  w.line("d.centroidal_bias.head<3>() = f;");
  w.line("d.centroidal_bias.tail<3>() = n - g.cross(f);");
  w.close();
  w.blank();
  w.open("void centroidal_momentum(Data& d)");
  w.line("d.centroidal_momentum.noalias() = d.centroidal_matrix * d.nu;");
  w.close();
  w.blank();
  w.close_namespace(c.ns());
  return w.text();
}

}  // namespace pact::codegen

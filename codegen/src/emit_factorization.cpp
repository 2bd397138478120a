// M = L^T D L exploiting the branch-induced sparsity of the tree (Featherstone, RBDA 6.3):
// L(k, i) is non-zero only where DoF i is an ancestor of DoF k, so the factorization and the
// solves visit exactly those pairs: the factorization as a loop over packed ancestor rows, the
// solves unrolled.

#include <algorithm>
#include <map>
#include <string>
#include <utility>

#include "code_writer.hpp"
#include "emit.hpp"

namespace pact::codegen {
namespace {

// DoF parents: the six base DoFs form a chain, each joint hangs from its parent body's joint
// (or from the last base DoF).
std::vector<int> dof_parents(const EmitContext& c) {
  std::vector<int> parent(static_cast<std::size_t>(c.num_dofs()), -1);
  for (int i = 1; i < 6; ++i) parent[i] = i - 1;
  for (int k = 1; k < static_cast<int>(c.tree.bodies.size()); ++k) {
    const int p = c.tree.bodies[k].parent;
    parent[EmitContext::dof_of(k)] = p == 0 ? 5 : EmitContext::dof_of(p);
  }
  return parent;
}

std::vector<int> dof_order(const EmitContext& c) {  // parents before children
  std::vector<int> order{0, 1, 2, 3, 4, 5};
  for (std::size_t i = 1; i < c.tree.topological.size(); ++i) {
    order.push_back(EmitContext::dof_of(c.tree.topological[i]));
  }
  return order;
}

std::vector<int> ancestors(const std::vector<int>& parent, int k) {
  std::vector<int> a;
  for (int i = parent[k]; i >= 0; i = parent[i]) a.push_back(i);
  return a;
}

// Calls f(k, ancestors of k) for every DoF, descendants first: the order of the L^-T passes.
template <typename F>
void leaves_first(const std::vector<int>& parent, const std::vector<int>& order, F f) {
  for (auto it = order.rbegin(); it != order.rend(); ++it) f(*it, ancestors(parent, *it));
}

// The six-wide update the six-column solves are written in.
void emit_axpy6(CodeWriter& w) {
  w.line("auto axpy = [x](int to, double l, int from) {");
  w.line("  for (int c = 0; c < 6; ++c) x[6 * to + c] -= l * x[6 * from + c];");
  w.line("};");
}

}  // namespace

std::string emit_factorization_source(const EmitContext& c) {
  CodeWriter w(c.banner_for("Sparse L^T D L factorization of the mass matrix and its solve."));
  w.line("#include \"", c.file("algorithms.hpp"), "\"");
  w.blank();
  w.open_namespace(c.ns());
  w.blank();
  const auto parent = dof_parents(c);
  const auto order = dof_order(c);
  // The factorization, joints first (leaves first), then the base block. A joint row is held
  // as its entries on its joint ancestors (packed, nearest first), its diagonal, and its six
  // base entries as one Vector6, so most of the work (every joint has the six base DoFs among
  // its ancestors) is two-wide vector arithmetic. Because the ancestors of a joint's ancestor i
  // are the joint's own ancestors beyond i, the update of row i is one contiguous axpy of the
  // packed rows. A loop over constant tables: unrolled over every pair it was 26 KB of code,
  // slower in the per-agent bundle than these few hundred bytes. The 6 x 6 base block takes
  // every joint's rank-1 update on its lower triangle, and is factorized last, unrolled.
  std::vector<int> joint_order;  // leaves first
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    if (*it >= 6) joint_order.push_back(*it);
  }
  std::vector<int> start(static_cast<std::size_t>(c.num_dofs()), 0),
      count(static_cast<std::size_t>(c.num_dofs()), 0), packed;
  for (int k = 6; k < c.num_dofs(); ++k) {
    start[k] = static_cast<int>(packed.size());
    for (const int i : ancestors(parent, k)) {
      if (i >= 6) packed.push_back(i);
    }
    count[k] = static_cast<int>(packed.size()) - start[k];
  }
  auto table = [&](const char* name, const std::vector<int>& v, std::size_t from) {
    std::string line = "constexpr int " + std::string(name) + "[] = {";
    for (std::size_t i = from; i < v.size(); ++i)
      line += (i > from ? ", " : "") + std::to_string(v[i]);
    if (v.size() == from) line += "0";  // no empty arrays
    w.line(line, "};");
  };
  w.open_namespace("");
  w.line(
      "// Joint DoFs in elimination order, and each joint DoF's joint ancestors (nearest first):");
  w.line("// kAncestors[kFirst[k - 6] ...] holds kCount[k - 6] of them.");
  table("kEliminationOrder", joint_order, 0);
  table("kFirst", start, 6);
  table("kCount", count, 6);
  table("kAncestors", packed, 0);
  {
    // M(k, kAncestors[n]) as an index into M's column-major storage: one flat loop fills u
    std::vector<int> entry;
    for (int k = 6; k < c.num_dofs(); ++k) {
      for (int n = 0; n < count[k]; ++n) entry.push_back(k + c.num_dofs() * packed[start[k] + n]);
    }
    w.line("// where packed entry n, M(k, kAncestors[n]), is in M's column-major storage");
    table("kPackedEntry", entry, 0);
  }
  w.line("constexpr int kNumPacked = ", std::max<std::size_t>(packed.size(), 1), ";");
  w.line("}  // namespace");
  w.blank();
  w.open("void factorize_mass_matrix(Data& d)");
  w.line("const MassMatrix& M = d.mass_matrix;");
  w.line("MassMatrix& L = d.mass_factor;  // only the entries of L are ever written");
  w.line("double u[kNumPacked];  // joint rows on their joint ancestors, packed");
  w.line("double diagonal[kNumDofs];");
  w.line("std::array<Vector6, kNumDofs> base;  // joint rows on the base DoFs");
  w.open("for (int k = 6; k < kNumDofs; ++k)");
  w.line("diagonal[k] = M(k, k);");
  w.line("base[k] = M.col(k).head<6>();");
  w.close();
  w.line("for (int n = 0; n < kNumPacked; ++n) u[n] = M.data()[kPackedEntry[n]];");
  w.line("Eigen::Matrix<double, 6, 6> S = M.topLeftCorner<6, 6>();  // base block, lower half");
  w.open("for (const int k : kEliminationOrder)");
  w.line("const double r = 1.0 / diagonal[k];");
  w.line("d.mass_factor_inv_diagonal(k) = r;");
  w.line("const int first = kFirst[k - 6], count = kCount[k - 6];");
  w.line("const Vector6& bk = base[k];");
  w.open("for (int n = 0; n < count; ++n)");
  w.line("const int i = kAncestors[first + n];");
  w.line("const double a = u[first + n] * r;");
  w.line("diagonal[i] -= a * u[first + n];");
  w.line("double* ui = u + kFirst[i - 6];");
  w.line("const double* uk = u + first + n + 1;");
  w.line("for (int m = 0; m < count - n - 1; ++m) ui[m] -= a * uk[m];");
  w.line("base[i] -= a * bk;");
  w.line("L(k, i) = a;");
  w.close();
  w.line("// L's base entries, and the rank-1 update of the base block's lower triangle");
  w.line("const Vector6 c = r * bk;");
  w.line("for (int j = 0; j < 6; ++j) L(k, j) = c(j);");
  w.line("S.col(0) -= c * bk(0);");
  w.line("S.col(1) -= c * bk(1);");
  w.line("S.col(2).tail<4>() -= c.tail<4>() * bk(2);");
  w.line("S.col(3).tail<4>() -= c.tail<4>() * bk(3);");
  w.line("S.col(4).tail<2>() -= c.tail<2>() * bk(4);");
  w.line("S.col(5).tail<2>() -= c.tail<2>() * bk(5);");
  w.close();
  {
    // the base block, as single-assignment locals
    std::map<std::pair<int, int>, std::string> current;
    int next = 0;
    auto value = [&](int i, int j) {
      const auto it = current.find({i, j});
      if (it != current.end()) return it->second;
      return "S(" + std::to_string(i) + ", " + std::to_string(j) + ")";
    };
    for (int k = 5; k >= 0; --k) {
      const std::vector<int> anc = ancestors(parent, k);
      const std::string r = "r" + std::to_string(k);
      w.line("const double ", r, " = 1.0 / ", value(k, k), ";");
      w.line("d.mass_factor_inv_diagonal(", k, ") = ", r, ";");
      for (std::size_t n = 0; n < anc.size(); ++n) {
        const int i = anc[n];
        const std::string a = "l" + std::to_string(next++);
        w.line("const double ", a, " = ", value(k, i), " * ", r, ";");
        for (std::size_t m = n; m < anc.size(); ++m) {
          const int j = anc[m];
          const std::string t = "t" + std::to_string(next++);
          w.line("const double ", t, " = ", value(i, j), " - ", a, " * ", value(k, j), ";");
          current[{i, j}] = t;
        }
        w.line("L(", k, ", ", i, ") = ", a, ";");
      }
    }
  }
  w.close();
  w.blank();
  // x <- L^-T x alone: with D it gives Q M^-1 Q^T = (L^-T Q^T)^T D^-1 (L^-T Q^T). A frame
  // Jacobian's column is non-zero only on the frame's chain, so DoFs whose entry is still zero
  // are skipped.
  w.open("void solve_lower_transpose(const Data& d, double* x)");
  w.line("const MassMatrix& L = d.mass_factor;");
  leaves_first(parent, order, [&](int k, const std::vector<int>& anc) {
    if (anc.empty()) return;
    w.open("if (x[" + std::to_string(k) + "] != 0.0)");
    for (int i : anc) w.line("x[", i, "] -= L(", k, ", ", i, ") * x[", k, "];");
    w.close();
  });
  w.close();
  w.blank();
  // The same for six right-hand sides at once (one 6-D contact), stored row-major: each step
  // is a six-wide update, which the compiler vectorizes.
  w.open("void solve_lower_transpose6(const Data& d, double* x)");
  w.line("const MassMatrix& L = d.mass_factor;");
  emit_axpy6(w);
  w.line("auto nonzero = [x](int k) {");
  w.line("  const double* r = x + 6 * k;");
  w.line("  return r[0] != 0.0 || r[1] != 0.0 || r[2] != 0.0 || r[3] != 0.0 || r[4] != 0.0 ||");
  w.line("         r[5] != 0.0;");
  w.line("};");
  leaves_first(parent, order, [&](int k, const std::vector<int>& anc) {
    if (anc.empty()) return;
    w.open("if (nonzero(" + std::to_string(k) + "))");
    for (int i : anc) w.line("axpy(", i, ", L(", k, ", ", i, "), ", k, ");");
    w.close();
  });
  w.close();
  w.blank();
  // M^-1 on six right-hand sides at once, row-major kNumDofs x 6.
  w.open("void solve_mass_matrix6(const Data& d, double* x)");
  w.line("const MassMatrix& L = d.mass_factor;");
  emit_axpy6(w);
  leaves_first(parent, order, [&](int k, const std::vector<int>& anc) {
    for (int i : anc) w.line("axpy(", i, ", L(", k, ", ", i, "), ", k, ");");
  });
  w.open("for (int k = 0; k < kNumDofs; ++k)");
  w.line("for (int c = 0; c < 6; ++c) x[6 * k + c] *= d.mass_factor_inv_diagonal(k);");
  w.close();
  for (int k : order) {
    for (int i : ancestors(parent, k)) w.line("axpy(", k, ", L(", k, ", ", i, "), ", i, ");");
  }
  w.close();
  w.blank();
  // The solve is unrolled over the ancestor pairs: it runs once per constraint column in a
  // tick, where the loop form costs five times as much.
  w.open("void solve_mass_matrix(const Data& d, double* x)");
  w.line("const MassMatrix& L = d.mass_factor;");
  w.line("// x <- L^-T x, leaves first");
  leaves_first(parent, order, [&](int k, const std::vector<int>& anc) {
    for (int i : anc) w.line("x[", i, "] -= L(", k, ", ", i, ") * x[", k, "];");
  });
  w.line("// x <- D^-1 x");
  w.line("for (int k = 0; k < kNumDofs; ++k) x[k] *= d.mass_factor_inv_diagonal(k);");
  w.line("// x <- L^-1 x, root first");
  for (int k : order) {
    for (int i : ancestors(parent, k)) w.line("x[", k, "] -= L(", k, ", ", i, ") * x[", i, "];");
  }
  w.close();
  w.blank();
  w.close_namespace(c.ns());
  return w.text();
}

}  // namespace pact::codegen

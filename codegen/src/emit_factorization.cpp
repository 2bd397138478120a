// M = L^T D L exploiting the branch-induced sparsity of the tree (Featherstone, RBDA 6.3):
// L(k, i) is non-zero only where DoF i is an ancestor of DoF k, so the factorization and the
// solves are unrolled over exactly those pairs.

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
  // Everything here is unrolled over the non-zero pairs of L. Measured both ways (see
  // docs/benchmarks.md): as loops over constant ancestor tables the factorization alone is 2.4x
  // slower, which costs the controller tick more than the instruction-cache misses of its code.
  //
  // Written as single-assignment locals: each entry of M is read once, each entry of L and D
  // stored once, and the Schur complements stay in registers instead of a copy of M updated in
  // place. Every joint has the six base DoFs among its ancestors, so most of the work is on the
  // base columns: a joint row's six base entries are one Vector6 (two-wide vector arithmetic),
  // and each joint's rank-1 update of the 6 x 6 base block is applied column by column to the
  // lower triangle. The base block is factorized last, as scalars.
  w.open("void factorize_mass_matrix(Data& d)");
  w.line("const MassMatrix& M = d.mass_matrix;");
  w.line("MassMatrix& L = d.mass_factor;  // only the entries below are ever written");
  w.line("Eigen::Matrix<double, 6, 6> S = M.topLeftCorner<6, 6>();  // base block, lower half");
  {
    std::map<std::pair<int, int>, std::string> current;  // (row, ancestor column) -> name
    std::map<int, std::string> base_row;                 // joint row -> its base part
    int next = 0;
    auto value = [&](int i, int j) {
      const auto it = current.find({i, j});
      if (it != current.end()) return it->second;
      const std::string at = "(" + std::to_string(i) + ", " + std::to_string(j) + ")";
      return (i < 6 && j < 6 ? "S" : "M") + at;  // the base block once every joint is done
    };
    auto base_of = [&](int i) {
      const auto it = base_row.find(i);
      if (it != base_row.end()) return it->second;
      return "M.col(" + std::to_string(i) + ").head<6>()";
    };
    leaves_first(parent, order, [&](int k, const std::vector<int>& anc) {
      const std::string r = "r" + std::to_string(k);
      w.line("const double ", r, " = 1.0 / ", value(k, k), ";");
      w.line("d.mass_factor_inv_diagonal(", k, ") = ", r, ";");
      if (k < 6) {  // a base DoF: its ancestors are the base DoFs before it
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
        return;
      }
      std::vector<int> joints;  // the joint ancestors, nearest first; the base DoFs follow
      for (const int i : anc) {
        if (i >= 6) joints.push_back(i);
      }
      const std::string bk = base_of(k);
      for (std::size_t n = 0; n < joints.size(); ++n) {
        const int i = joints[n];
        const std::string a = "l" + std::to_string(next++);
        w.line("const double ", a, " = ", value(k, i), " * ", r, ";");
        for (std::size_t m = n; m < joints.size(); ++m) {
          const int j = joints[m];
          const std::string t = "t" + std::to_string(next++);
          w.line("const double ", t, " = ", value(i, j), " - ", a, " * ", value(k, j), ";");
          current[{i, j}] = t;
        }
        const std::string b = "b" + std::to_string(next++);
        w.line("const Vector6 ", b, " = ", base_of(i), " - ", a, " * ", bk, ";");
        base_row[i] = b;
        w.line("L(", k, ", ", i, ") = ", a, ";");
      }
      // L's base entries, and the rank-1 update of the base block's lower triangle
      const std::string c = "c" + std::to_string(next++);
      w.line("const Vector6 ", c, " = ", r, " * ", bk, ";");
      for (int j = 0; j < 6; ++j) w.line("L(", k, ", ", j, ") = ", c, "(", j, ");");
      for (int j = 0; j < 6; ++j) {
        const int from = j & ~1;  // whole two-wide packets
        w.line("S.col(", j, ").segment<", 6 - from, ">(", from, ") -= ", c, ".segment<", 6 - from,
               ">(", from, ") * ", bk, "(", j, ");");
      }
    });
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

// M = L^T D L exploiting the branch-induced sparsity of the tree (Featherstone, RBDA 6.3):
// L(k, i) is non-zero only where DoF i is an ancestor of DoF k, so the factorization and the
// solves are unrolled over exactly those pairs.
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

}  // namespace

std::string emit_factorization_source(const EmitContext& c) {
  CodeWriter w(c.banner_for("Sparse L^T D L factorization of the mass matrix and its solve."));
  w.line("#include \"", c.file("algorithms.hpp"), "\"");
  w.blank();
  w.open_namespace(c.ns());
  w.blank();
  const auto parent = dof_parents(c);
  const auto order = dof_order(c);
  w.open("void factorize_mass_matrix(Data& d)");
  w.line("MassMatrix& H = d.mass_factor;");
  w.line("H = d.mass_matrix;");
  w.line("double a;");
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const int k = *it;
    const auto anc = ancestors(parent, k);
    w.line("d.mass_factor_inv_diagonal(", k, ") = 1.0 / H(", k, ", ", k, ");");
    for (std::size_t n = 0; n < anc.size(); ++n) {
      const int i = anc[n];
      w.line("a = H(", k, ", ", i, ") * d.mass_factor_inv_diagonal(", k, ");");
      for (std::size_t m = n; m < anc.size(); ++m) {
        const int j = anc[m];
        w.line("H(", i, ", ", j, ") -= a * H(", k, ", ", j, ");");
      }
      w.line("H(", k, ", ", i, ") = a;");
    }
  }
  w.close();
  w.blank();
  w.open("void solve_mass_matrix(const Data& d, double* x)");
  w.line("const MassMatrix& L = d.mass_factor;");
  w.line("// x <- L^-T x, leaves first");
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const int k = *it;
    for (int i : ancestors(parent, k)) w.line("x[", i, "] -= L(", k, ", ", i, ") * x[", k, "];");
  }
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

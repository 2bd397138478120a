// Text building blocks for the generated sources: number literals that round-trip exactly,
// linear combinations that drop zero terms and unit factors, and the do-not-edit banner.
#pragma once

#include <Eigen/Dense>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace pact::codegen {

// A double literal that reads back to the same bits ("-0" folds to "0.0").
std::string literal(double x);

// "c0*e0 + c1*e1 + ..." without zero terms; coefficients of +-1 print no multiplication;
// an empty sum prints "0.0".
std::string linear_combination(const std::vector<std::pair<double, std::string>>& terms);

class CodeWriter {
 public:
  explicit CodeWriter(std::string banner) { out_ << banner; }
  template <typename... Parts>
  void line(const Parts&... parts) {
    out_ << std::string(static_cast<std::size_t>(indent_) * 2, ' ');
    (out_ << ... << parts);
    out_ << '\n';
  }
  void blank() { out_ << '\n'; }
  void open(const std::string& head) {
    if (head.empty()) {
      line("{");
    } else {
      line(head, " {");
    }
    ++indent_;
  }
  void close(const std::string& tail = "}") {
    --indent_;
    line(tail);
  }
  // Namespaces open without indenting their contents (Google style).
  void open_namespace(const std::string& name) {
    line("namespace ", name, name.empty() ? "{" : " {");
  }
  void close_namespace(const std::string& name) { line("}  // namespace ", name); }
  std::string text() const { return out_.str(); }

 private:
  std::ostringstream out_;
  int indent_ = 0;
};

// The banner every generated file starts with; names inputs by file name only, so output does
// not depend on where the tree is checked out.
std::string banner(const std::string& what, const std::string& urdf_file,
                   const std::string& description_file, const std::string& input_hash);

}  // namespace pact::codegen

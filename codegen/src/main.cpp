// pact_codegen: URDF + model description -> specialized C++ kinematics and dynamics.
//   pact_codegen --description FILE [--urdf FILE] --output DIR
// Host tool: exceptions are fine here; every failure is one line naming the file and the
// element, and a non-zero exit.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "description.hpp"
#include "emit.hpp"
#include "reduced_tree.hpp"

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string fnv1a64(const std::string& a, const std::string& b) {
  std::uint64_t h = 14695981039346656037ull;
  for (const std::string* s : {&a, &b}) {
    for (unsigned char ch : *s) {
      h ^= ch;
      h *= 1099511628211ull;
    }
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// Rewrites a file only when its text changes, so builds stay incremental.
void write_if_changed(const std::filesystem::path& path, const std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (in) {
    std::ostringstream s;
    s << in.rdbuf();
    if (s.str() == text) return;
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
}

int usage() {
  std::cerr << "usage: pact_codegen --description FILE [--urdf FILE] --output DIR\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string description_path, urdf_override, output;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) return usage();
    if (arg == "--description") {
      description_path = argv[++i];
    } else if (arg == "--urdf") {
      urdf_override = argv[++i];
    } else if (arg == "--output") {
      output = argv[++i];
    } else {
      return usage();
    }
  }
  if (description_path.empty() || output.empty()) return usage();
  try {
    pact::codegen::Description d = pact::codegen::read_description(description_path);
    if (!urdf_override.empty()) d.urdf_path = urdf_override;
    if (d.urdf_path.empty()) throw std::runtime_error(description_path + ": no 'urdf FILE' line");
    if (!std::filesystem::is_regular_file(d.urdf_path)) {
      // Blamed on the description's 'urdf' line when that named it, on the file given otherwise.
      throw std::runtime_error(
          urdf_override.empty() ? d.where(d.urdf_line) + "no such URDF file '" + d.urdf_path + "'"
                                : d.urdf_path + ": no such URDF file (given by --urdf)");
    }
    const pact::codegen::ReducedTree tree = pact::codegen::reduce(d);
    for (const auto& warning : tree.warnings)
      std::cerr << "pact_codegen: warning: " << warning << "\n";
    const pact::codegen::EmitContext context{
        tree, d, std::filesystem::path(d.urdf_path).filename().string(),
        std::filesystem::path(description_path).filename().string(),
        fnv1a64(read_file(d.urdf_path), read_file(description_path))};
    // Everything is emitted before the folder is touched: an error while emitting writes nothing.
    const auto files = pact::codegen::emit_model(context);
    std::filesystem::create_directories(output);
    for (const auto& f : files) {
      write_if_changed(std::filesystem::path(output) / f.name, f.text);
    }
  } catch (const std::exception& e) {
    std::cerr << "pact_codegen: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

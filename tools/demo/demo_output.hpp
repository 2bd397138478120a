// What the demo prints and writes: the CSV log, the plots (through plot_demo.py), the summary,
// the comparison table and the robustness table (robustness_table.cpp).
#pragma once

#include <string>

#include "sit_to_stand_run.hpp"

namespace pact::demo {

bool write_csv(const RunSummary& run, const std::string& path);
void print_summary(const RunOptions& o, const RunSummary& run, const std::string& out_dir);
int run_demo(const RunOptions& o, const std::string& out_dir);
int run_comparison(const RunOptions& base);
// The helping, partner-aware run over the model's mass errors, sensor noise and the plant's
// solver accuracy, with and without the standing tasks: one line per case.
int run_robustness(const RunOptions& base);

}  // namespace pact::demo

// What the demo prints and writes: the CSV log, the plots (through plot_demo.py), the summary,
// and the comparison table.
#pragma once

#include <string>

#include "sit_to_stand_run.hpp"

namespace pact::demo {

bool write_csv(const RunSummary& run, const std::string& path);
void print_summary(const RunOptions& o, const RunSummary& run, const std::string& out_dir);
int run_demo(const RunOptions& o, const std::string& out_dir);
int run_comparison(const RunOptions& base);

}  // namespace pact::demo

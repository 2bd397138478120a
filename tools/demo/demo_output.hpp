// What the demo prints and writes: the CSV log, the plots (through plot_demo.py), the summary,
// the comparison table and the robustness table (robustness_table.cpp).
#pragma once

#include <string>

#include "sit_to_stand_run.hpp"

namespace pact::demo {

// The plant's stepping and bench in one line, for summaries and tables.
std::string describe_plant(const sim::PlantConfig& plant);
bool write_csv(const RunSummary& run, const std::string& path);
// Each robot joint's effort limit, for the torque plot's limit lines.
bool write_joint_limits_csv(const std::string& path);
// A table's "stood" column: yes (upright on its feet alone at the lift height), lift (at the
// height, not upright or not on its feet alone) or no.
const char* stood_label(const RunSummary& run);
// What the state machine compares its thresholds with, for its filter's time constant:
// "single samples" or "a 50 ms average" (written into buf).
const char* threshold_basis(double force_filter_time_constant_s, char (&buf)[32]);
void print_summary(const RunOptions& o, const RunSummary& run, const std::string& out_dir);
int run_demo(const RunOptions& o, const std::string& out_dir);
int run_comparison(const RunOptions& base);
// One run with the model check: its table, and DIR/model_check.csv.
int run_validation(const RunOptions& o, const std::string& out_dir);
// The helping, partner-aware run over the model's mass errors, sensor noise and the plant's
// solver accuracy, with and without the standing tasks: one line per case.
int run_robustness(const RunOptions& base);

}  // namespace pact::demo

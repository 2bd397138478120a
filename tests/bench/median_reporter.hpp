// A console reporter that also keeps each benchmark's median (and its p99.9 counter, when the
// benchmark sets one), so a program can print ratios against its baseline after the table.
#pragma once

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

namespace pact::bench {

class MedianReporter : public benchmark::ConsoleReporter {
 public:
  MedianReporter() : ConsoleReporter(OO_Tabular) {}  // plain text: the output is also saved
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Aggregate || r.aggregate_name != "median") continue;
      median_ns[r.run_name.function_name] = r.GetAdjustedRealTime();
      const auto p = r.counters.find("p99.9_us");
      if (p != r.counters.end()) p999_us[r.run_name.function_name] = p->second;
    }
  }
  std::map<std::string, double> median_ns;
  std::map<std::string, double> p999_us;
};

}  // namespace pact::bench

// pact_log2csv: pactd's binary log as the demo's CSV.
//   pact_log2csv LOG [CSV]      (CSV defaults to LOG with .csv)
// Then: python3 tools/demo/plot_demo.py CSV OUTDIR
#include <cstdio>
#include <string>

#include "log_reader.hpp"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3 || std::string(argv[1]) == "--help") {
    std::fprintf(argc == 2 ? stdout : stderr, "usage: pact_log2csv LOG [CSV]\n");
    return argc == 2 ? 0 : 2;
  }
  const std::string in = argv[1];
  std::string out = argc == 3 ? argv[2] : in;
  if (argc == 2) {
    const std::size_t dot = out.rfind('.');
    out =
        (dot == std::string::npos || out.find('/', dot) != std::string::npos ? out
                                                                             : out.substr(0, dot)) +
        ".csv";
  }
  pact::logs::Log log;
  std::string error;
  if (!pact::logs::read_log(in, log, error) || !pact::logs::write_log_csv(log, out, error)) {
    std::fprintf(stderr, "pact_log2csv: %s\n", error.c_str());
    return 1;
  }
  std::printf("pact_log2csv: %zu records from %s to %s%s\n", log.records.size(), in.c_str(),
              out.c_str(), log.truncated ? " (the log ends inside a record: cut there)" : "");
  return 0;
}

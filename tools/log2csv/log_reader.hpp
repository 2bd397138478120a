// Reading pactd's binary log (firmware/runtime/log_record.hpp) back, and writing it as the
// demo's CSV (same columns, so tools/demo/plot_demo.py plots a log as it plots a demo run).
#pragma once

#include <string>
#include <vector>

#include "runtime/log_record.hpp"

namespace pact::logs {

struct Log {
  firmware::LogHeader header;
  std::vector<firmware::LogRecord> records;
  bool truncated = false;  // the file ended inside a record (the writer was killed)
};

// False with `error` naming the file and what is wrong (magic, version, record size, joints).
bool read_log(const std::string& path, Log& log, std::string& error);

// The demo's CSV columns plus the loop's timing; false with `error` if `path` cannot be written.
bool write_log_csv(const Log& log, const std::string& path, std::string& error);

}  // namespace pact::logs

// The logger thread: drains the loop's log ring every few milliseconds and appends the records
// to a binary file (runtime/log_record.hpp). The real-time side only pushes into the ring; it
// never waits for the disk, and a full ring drops records (counted by the ring).
#pragma once

#include <atomic>
#include <cstdio>
#include <string>
#include <thread>

#include "runtime/fixed_rate_loop.hpp"

namespace pact::daemon {

class LogWriter {
 public:
  explicit LogWriter(firmware::LogRing& ring) : ring_(ring) {}
  ~LogWriter() { stop(); }
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  // Creates `path`, writes the header and starts the thread. False with `error` set.
  bool start(const std::string& path, const firmware::LogHeader& header, std::string& error);
  // Drains what is left, closes the file. Returns false if a write failed at any point.
  bool stop();

  std::uint64_t written() const noexcept { return written_.load(); }

 private:
  void drain();

  firmware::LogRing& ring_;
  std::FILE* file_ = nullptr;
  std::atomic<bool> running_{false};
  std::atomic<std::uint64_t> written_{0};
  bool write_failed_ = false;
  std::thread thread_;
};

}  // namespace pact::daemon

#include "log_writer.hpp"

#include <cerrno>
#include <chrono>
#include <cstring>

namespace pact::daemon {

bool LogWriter::start(const std::string& path, const firmware::LogHeader& header,
                      std::string& error) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) {
    error = "cannot create log " + path + ": " + std::strerror(errno);
    return false;
  }
  if (std::fwrite(&header, sizeof(header), 1, file_) != 1) {
    error = "cannot write log " + path + ": " + std::strerror(errno);
    std::fclose(file_);
    file_ = nullptr;
    return false;
  }
  running_ = true;
  thread_ = std::thread([this] {
    while (running_.load()) {
      drain();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  });
  return true;
}

void LogWriter::drain() {
  firmware::LogRecord r;
  while (ring_.pop(r)) {
    if (std::fwrite(&r, sizeof(r), 1, file_) != 1) write_failed_ = true;
    written_.fetch_add(1);
  }
}

bool LogWriter::stop() {
  if (!file_) return !write_failed_;
  running_ = false;
  if (thread_.joinable()) thread_.join();
  drain();
  if (std::fclose(file_) != 0) write_failed_ = true;
  file_ = nullptr;
  return !write_failed_;
}

}  // namespace pact::daemon

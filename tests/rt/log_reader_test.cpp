// pact_log2csv's reader: a log it did not write is refused with the file named and why.
#include "log_reader.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>

namespace pact::logs {
namespace {

std::string write_file(const std::string& name, const void* data, std::size_t n) {
  const std::string path = "/tmp/pact-" + name + "-" + std::to_string(::getpid());
  std::FILE* f = std::fopen(path.c_str(), "wb");
  std::fwrite(data, 1, n, f);
  std::fclose(f);
  return path;
}

TEST(LogReader, RecordsRoundTripAndACutRecordIsReported) {
  firmware::LogHeader h;
  h.record_bytes = sizeof(firmware::LogRecord);
  h.robot_joints = h.partner_joints = 23;
  std::string bytes(reinterpret_cast<const char*>(&h), sizeof(h));
  for (std::uint64_t t = 0; t < 3; ++t) {
    firmware::LogRecord r;
    r.tick = t;
    r.time_s = 0.001 * static_cast<double>(t);
    bytes.append(reinterpret_cast<const char*>(&r), sizeof(r));
  }
  bytes.append(10, '\0');  // the writer died inside a record
  const std::string path = write_file("log", bytes.data(), bytes.size());
  Log log;
  std::string error;
  ASSERT_TRUE(read_log(path, log, error)) << error;
  ASSERT_EQ(log.records.size(), 3u);
  EXPECT_EQ(log.records[2].tick, 2u);
  EXPECT_TRUE(log.truncated);
  std::remove(path.c_str());
}

TEST(LogReader, NotALogIsRefusedByName) {
  const char text[] =
      "time_s,state\n0.0,1\n........................................................";
  const std::string path = write_file("csv", text, sizeof(text));
  Log log;
  std::string error;
  EXPECT_FALSE(read_log(path, log, error));
  EXPECT_EQ(error, path + ": no PACTLOG magic: not a pact log");
  std::remove(path.c_str());
}

TEST(LogReader, AnotherRecordLayoutIsRefusedWithBothVersions) {
  firmware::LogHeader h;
  h.record_bytes = 64;
  const std::string path = write_file("old", &h, sizeof(h));
  Log log;
  std::string error;
  EXPECT_FALSE(read_log(path, log, error));
  EXPECT_NE(error.find("with 64-byte records; this tool reads version 2"), std::string::npos)
      << error;
  std::remove(path.c_str());
}

}  // namespace
}  // namespace pact::logs

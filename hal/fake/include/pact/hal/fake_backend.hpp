// A scripted backend for unit tests: the test sets the sensor frame it wants the firmware to
// read, and inspects the commands the firmware wrote. Its clock advances only when the loop
// sleeps, exactly as far as asked.
#pragma once

#include <cstdint>

#include "pact/hal/backend.hpp"

namespace pact::hal {

class FakeClock final : public Clock {
 public:
  std::int64_t now_ns() const noexcept override { return now_ns_; }
  Status sleep_until_ns(std::int64_t t_ns) noexcept override {
    if (t_ns > now_ns_) now_ns_ = t_ns;
    ++sleeps_;
    return Status::kOk;
  }
  std::int64_t sleeps() const noexcept { return sleeps_; }

 private:
  std::int64_t now_ns_ = 0;
  std::int64_t sleeps_ = 0;
};

template <int kPartnerJoints, int kRobotJoints>
class FakeBackend final : public Backend<kPartnerJoints, kRobotJoints> {
 public:
  using Base = Backend<kPartnerJoints, kRobotJoints>;

  Status start() noexcept override {
    started_ = true;
    return start_status_;
  }
  void stop() noexcept override { started_ = false; }
  Status read(typename Base::Sensors& s) noexcept override {
    s = sensors_;
    s.time_s = static_cast<double>(clock_.now_ns()) * 1e-9;
    ++reads_;
    return read_status_;
  }
  Status write_robot(const typename Base::RobotCommands& c) noexcept override {
    robot_ = c;
    ++robot_writes_;
    return Status::kOk;
  }
  Status write_partner(const typename Base::PartnerCommands& c) noexcept override {
    partner_ = c;
    ++partner_writes_;
    return Status::kOk;
  }
  Clock& clock() noexcept override { return clock_; }

  // What the test scripts and reads back.
  typename Base::Sensors& sensors() noexcept { return sensors_; }
  const typename Base::RobotCommands& robot_commands() const noexcept { return robot_; }
  const typename Base::PartnerCommands& partner_commands() const noexcept { return partner_; }
  void set_read_status(Status s) noexcept { read_status_ = s; }
  void set_start_status(Status s) noexcept { start_status_ = s; }
  bool started() const noexcept { return started_; }
  std::int64_t reads() const noexcept { return reads_; }
  std::int64_t robot_writes() const noexcept { return robot_writes_; }
  std::int64_t partner_writes() const noexcept { return partner_writes_; }
  FakeClock& fake_clock() noexcept { return clock_; }

 private:
  typename Base::Sensors sensors_{};
  typename Base::RobotCommands robot_{};
  typename Base::PartnerCommands partner_{};
  FakeClock clock_;
  Status read_status_ = Status::kOk;
  Status start_status_ = Status::kOk;
  bool started_ = false;
  std::int64_t reads_ = 0, robot_writes_ = 0, partner_writes_ = 0;
};

}  // namespace pact::hal

// A backend for loop tests: the fake backend's scripted sensors, a clock that moves only when
// the loop sleeps or when the test says a tick's work took time, and a record of what every
// tick commanded (fixed capacity: recording allocates nothing).
#pragma once

#include <array>
#include <atomic>
#include <cstdint>

#include "pact/hal/fake_backend.hpp"

namespace pact::test {

class ScriptedClock final : public hal::Clock {
 public:
  std::int64_t now_ns() const noexcept override { return now_ns_.load(); }
  hal::Status sleep_until_ns(std::int64_t t_ns) noexcept override {
    if (t_ns > now_ns_.load()) now_ns_.store(t_ns);
    return hal::Status::kOk;
  }
  void work(std::int64_t ns) noexcept { now_ns_.fetch_add(ns); }

 private:
  std::atomic<std::int64_t> now_ns_{0};
};

struct CommandRecord {
  hal::JointMode mode;
  double setpoint;  // of joint kRecordedJoint
};

template <int kN, std::size_t kMaxTicks = 20000>
class LoopTestBackend final : public hal::Backend<kN, kN> {
 public:
  using Base = hal::Backend<kN, kN>;
  static constexpr int kRecordedJoint = 3;

  hal::Status start() noexcept override { return hal::Status::kOk; }
  void stop() noexcept override {}
  hal::Status read(typename Base::Sensors& s) noexcept override {
    s = sensors_;
    s.time_s = static_cast<double>(clock_.now_ns()) * 1e-9;
    return read_status_;
  }
  hal::Status write_robot(const typename Base::RobotCommands& c) noexcept override {
    const std::size_t k = writes_.load();
    if (k < kMaxTicks) {
      modes_[k] = {c.joints[kRecordedJoint].mode, c.joints[kRecordedJoint].setpoint};
      all_safe_[k] = true;
      for (const auto& j : c.joints)
        all_safe_[k] = all_safe_[k] && j.mode == hal::JointMode::kDamping;
    }
    last_ = c;
    writes_.store(k + 1);
    clock_.work(work_ns_per_tick_);
    return hal::Status::kOk;
  }
  hal::Status write_partner(const typename Base::PartnerCommands&) noexcept override {
    return hal::Status::kOk;
  }
  hal::Clock& clock() noexcept override { return *clock_override_; }

  typename Base::Sensors& sensors() noexcept { return sensors_; }
  void set_work_ns_per_tick(std::int64_t ns) noexcept { work_ns_per_tick_ = ns; }
  // A real clock for tests that run at wall-clock pace (the scripted one is the default).
  void use_clock(hal::Clock& c) noexcept { clock_override_ = &c; }
  std::size_t writes() const noexcept { return writes_.load(); }
  const CommandRecord& command_at(std::size_t tick) const noexcept { return modes_[tick]; }
  bool safe_at(std::size_t tick) const noexcept { return all_safe_[tick]; }
  const typename Base::RobotCommands& last_commands() const noexcept { return last_; }

 private:
  typename Base::Sensors sensors_{};
  typename Base::RobotCommands last_{};
  ScriptedClock clock_;
  hal::Clock* clock_override_ = &clock_;
  std::int64_t work_ns_per_tick_ = 0;
  hal::Status read_status_ = hal::Status::kOk;
  std::array<CommandRecord, kMaxTicks> modes_{};
  std::array<bool, kMaxTicks> all_safe_{};
  std::atomic<std::size_t> writes_{0};
};

}  // namespace pact::test

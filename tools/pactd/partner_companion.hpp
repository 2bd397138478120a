// The partner robot's own driver as the loop's companion: it commands the partner's joints
// through the same backend each tick, before the robot's controller runs (the simulated plant,
// or the partner's boards played by the CAN emulator).
#pragma once

#include "partner/partner_driver.hpp"
#include "target.hpp"

namespace pact::daemon {

class PartnerCompanion final : public Companion {
 public:
  explicit PartnerCompanion(const partner::PartnerDriverConfig& c) : driver_(c) {}
  void start(const Backend::Sensors& s) { driver_.start(s.partner); }
  void before_control(const Backend::Sensors& s, Backend& backend) noexcept override {
    driver_.command(s.partner, s.time_s, commands_);
    backend.write_partner(commands_);
  }

 private:
  partner::PartnerDriver<Model> driver_;
  Backend::PartnerCommands commands_{};
};

}  // namespace pact::daemon

#include "log_reader.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "pact_icub_algorithms.hpp"

namespace pact::logs {

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

}  // namespace

bool read_log(const std::string& path, Log& log, std::string& error) {
  File f(std::fopen(path.c_str(), "rb"));
  if (!f) {
    error = path + ": cannot open: " + std::strerror(errno);
    return false;
  }
  if (std::fread(&log.header, sizeof(log.header), 1, f.get()) != 1) {
    error = path + ": shorter than a log header: not a pact log";
    return false;
  }
  const firmware::LogHeader& h = log.header;
  if (h.magic != firmware::kLogMagic) {
    error = path + ": no PACTLOG magic: not a pact log";
    return false;
  }
  if (h.version != firmware::kLogVersion || h.record_bytes != sizeof(firmware::LogRecord)) {
    error = path + ": log version " + std::to_string(h.version) + " with " +
            std::to_string(h.record_bytes) + "-byte records; this tool reads version " +
            std::to_string(firmware::kLogVersion) + " with " +
            std::to_string(sizeof(firmware::LogRecord)) + "-byte records";
    return false;
  }
  if (h.robot_joints > static_cast<std::uint32_t>(firmware::kLogMaxJoints) ||
      h.partner_joints > static_cast<std::uint32_t>(firmware::kLogMaxJoints)) {
    error = path + ": joint counts beyond " + std::to_string(firmware::kLogMaxJoints);
    return false;
  }
  firmware::LogRecord r;
  std::size_t n = 0;
  while ((n = std::fread(&r, 1, sizeof(r), f.get())) == sizeof(r)) log.records.push_back(r);
  log.truncated = n != 0;
  return true;
}

bool write_log_csv(const Log& log, const std::string& path, std::string& error) {
  File f(std::fopen(path.c_str(), "w"));
  if (!f) {
    error = path + ": cannot create: " + std::strerror(errno);
    return false;
  }
  const std::string model(log.header.model_name.data());
  const bool named = model == model::pact_icub::Model::kModelName;
  const int nr = static_cast<int>(log.header.robot_joints);
  const int nh = static_cast<int>(log.header.partner_joints);
  auto joint = [&](int j) {
    return named && j < model::pact_icub::kNumJoints ? std::string(model::pact_icub::kJointNames[j])
                                                     : "joint" + std::to_string(j);
  };
  std::FILE* o = f.get();
  std::fprintf(o,
               "time_s,state,faults,com_x_m,com_y_m,com_z_m,com_des_x_m,com_des_y_m,com_des_z_m,"
               "lin_mom_x_kgm_s,lin_mom_y_kgm_s,lin_mom_z_kgm_s,ang_mom_x_kgm2_s,ang_mom_y_kgm2_s,"
               "ang_mom_z_kgm2_s,lin_mom_des_x_kgm_s,lin_mom_des_y_kgm_s,lin_mom_des_z_kgm_s,"
               "alpha,V,l_hand_fx_N,r_hand_fx_N,l_foot_fz_N,r_foot_fz_N,chair_fz_N,base_tilt_rad");
  for (int j = 0; j < nr; ++j) std::fprintf(o, ",tau_robot_%s_Nm", joint(j).c_str());
  for (int j = 0; j < nh; ++j) std::fprintf(o, ",tau_partner_%s_Nm", joint(j).c_str());
  std::fprintf(o,
               ",tick,wake_latency_us,compute_us,control_us,overrun,dV_sent,b_H_lin_x_N,"
               "b_H_lin_y_N,b_H_lin_z_N,b_H_ang_x_Nm,b_H_ang_y_Nm,b_H_ang_z_Nm,qp_solve_us,"
               "qp_iterations,qp_active\n");
  for (const firmware::LogRecord& r : log.records) {
    std::fprintf(o, "%.3f,%u,%u", r.time_s, r.state, r.faults);
    for (double v : r.com_m) std::fprintf(o, ",%.6f", v);
    for (double v : r.com_desired_m) std::fprintf(o, ",%.6f", v);
    for (double v : r.momentum) std::fprintf(o, ",%.6f", v);
    for (int i = 0; i < 3; ++i) std::fprintf(o, ",%.6f", r.momentum_desired[i]);
    std::fprintf(o, ",%.6g,%.6g,%.4f,%.4f,%.4f,%.4f,%.4f,%.6f", r.alpha, r.V,
                 r.left_hand_force_world_N[0], r.right_hand_force_world_N[0],
                 r.foot_force_z_world_N[0], r.foot_force_z_world_N[1], r.seat_force_z_world_N,
                 r.base_tilt_rad);
    for (int j = 0; j < nr; ++j) std::fprintf(o, ",%.4f", r.robot_torque_command_Nm[j]);
    for (int j = 0; j < nh; ++j) std::fprintf(o, ",%.4f", r.partner_torque_measured_Nm[j]);
    std::fprintf(o, ",%llu,%.3f,%.3f,%.3f,%u,%.6g", static_cast<unsigned long long>(r.tick),
                 r.wake_latency_ns * 1e-3, r.compute_ns * 1e-3, r.control_ns * 1e-3, r.overrun,
                 r.dV_sent);
    for (double v : r.partner_momentum_rate) std::fprintf(o, ",%.4f", v);
    std::fprintf(o, ",%.3f,%u,%u\n", r.qp_solve_ns * 1e-3, r.qp_iterations,
                 r.qp_active_constraints);
  }
  if (std::ferror(o)) {
    error = path + ": write failed";
    return false;
  }
  return true;
}

}  // namespace pact::logs

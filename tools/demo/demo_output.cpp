#include "demo_output.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "control/fault_names.hpp"
#include "pact_icub_algorithms.hpp"

namespace pact::demo {

namespace {
constexpr int kN = model::pact_icub::kNumJoints;
constexpr double kRadToDeg = 180.0 / M_PI;
}  // namespace

bool write_csv(const RunSummary& run, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  std::fprintf(f,
               "time_s,state,faults,com_x_m,com_y_m,com_z_m,com_des_x_m,com_des_y_m,com_des_z_m,"
               "lin_mom_x_kgm_s,lin_mom_y_kgm_s,lin_mom_z_kgm_s,ang_mom_x_kgm2_s,ang_mom_y_kgm2_s,"
               "ang_mom_z_kgm2_s,lin_mom_des_x_kgm_s,lin_mom_des_y_kgm_s,lin_mom_des_z_kgm_s,"
               "com_est_x_m,com_est_y_m,com_est_z_m,alpha,V,l_hand_fx_N,r_hand_fx_N,l_foot_fz_N,"
               "r_foot_fz_N,chair_fz_N,base_tilt_rad,sole_x_m,dlin_model_x_N,dlin_model_y_N,"
               "dlin_model_z_N,dang_model_x_Nm,dang_model_y_Nm,dang_model_z_Nm,l_hand_fx_model_N,"
               "r_hand_fx_model_N,hand_x_m,hand_y_m,hand_z_m");
  for (int j = 0; j < kN; ++j)
    std::fprintf(f, ",tau_robot_%s_Nm", model::pact_icub::kJointNames[j]);
  for (int j = 0; j < kN; ++j)
    std::fprintf(f, ",tau_partner_%s_Nm", model::pact_icub::kJointNames[j]);
  for (const char* agent : {"robot", "partner"}) {
    for (int j = 0; j < kN; ++j)
      std::fprintf(f, ",q_%s_%s_rad", agent, model::pact_icub::kJointNames[j]);
  }
  std::fprintf(f,
               ",l_hand_fz_N,r_hand_fz_N,chair_force_N,base_pitch_rad,ang_mom_des_x_kgm2_s,"
               "ang_mom_des_y_kgm2_s,ang_mom_des_z_kgm2_s\n");
  for (const TickRecord& t : run.records) {
    std::fprintf(f, "%.3f,%d,%u", t.time_s, t.state, t.faults);
    for (double v : t.com_m) std::fprintf(f, ",%.6f", v);
    for (double v : t.com_desired_m) std::fprintf(f, ",%.6f", v);
    for (double v : t.momentum) std::fprintf(f, ",%.6f", v);
    for (int i = 0; i < 3; ++i) std::fprintf(f, ",%.6f", t.momentum_desired[i]);
    for (double v : t.com_estimated_m) std::fprintf(f, ",%.6f", v);
    std::fprintf(f, ",%.6g,%.6g,%.4f,%.4f,%.4f,%.4f,%.4f,%.6f,%.6f", t.alpha, t.V,
                 t.hand_force_x_N[0], t.hand_force_x_N[1], t.foot_force_z_N[0], t.foot_force_z_N[1],
                 t.chair_force_N, t.base_tilt_rad, t.sole_x_m);
    for (double v : t.momentum_rate_model) std::fprintf(f, ",%.4f", v);
    for (double v : t.hand_force_x_model_N) std::fprintf(f, ",%.4f", v);
    for (double v : t.hand_m) std::fprintf(f, ",%.5f", v);
    for (int j = 0; j < kN; ++j) std::fprintf(f, ",%.4f", t.robot_torque_Nm[j]);
    for (int j = 0; j < kN; ++j) std::fprintf(f, ",%.4f", t.partner_torque_Nm[j]);
    for (int j = 0; j < kN; ++j) std::fprintf(f, ",%.4f", t.robot_position_rad[j]);
    for (int j = 0; j < kN; ++j) std::fprintf(f, ",%.4f", t.partner_position_rad[j]);
    std::fprintf(f, ",%.4f,%.4f,%.4f,%.6f,%.6f,%.6f,%.6f\n", t.hand_force_z_N[0],
                 t.hand_force_z_N[1], t.chair_force_magnitude_N, t.base_pitch_rad,
                 t.momentum_desired[3], t.momentum_desired[4], t.momentum_desired[5]);
  }
  return std::fclose(f) == 0;
}

bool write_joint_limits_csv(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  std::fprintf(f, "joint,effort_Nm\n");
  for (int j = 0; j < kN; ++j) {
    std::fprintf(f, "%s,%.6g\n", model::pact_icub::kJointNames[j],
                 model::pact_icub::kJointLimits[j].effort_Nm);
  }
  return std::fclose(f) == 0;
}

std::string describe_plant(const sim::PlantConfig& p) {
  char buf[160];
  const bool quick = p.solver.stepper == sim::Stepper::kQuick;
  int n = std::snprintf(buf, sizeof buf, "%s", quick ? "QuickStep" : "exact stepper");
  if (quick) n += std::snprintf(buf + n, sizeof buf - n, " %d iterations", p.solver.iterations);
  std::snprintf(buf + n, sizeof buf - n, ", %d substep%s, contact %.2g N/m %.2g N s/m, %s",
                p.solver.substeps, p.solver.substeps == 1 ? "" : "s", p.contact.stiffness_N_m,
                p.contact.damping_N_s_m,
                p.one_tick_delay ? "samples one tick old" : "fresh samples");
  return buf;
}

const char* stood_label(const RunSummary& r) {
  return r.stood_up ? "yes" : r.at_lift_height ? "lift" : "no";
}

const char* threshold_basis(double tau_s, char (&buf)[32]) {
  if (!(tau_s > 0.0)) return "single samples";
  std::snprintf(buf, sizeof buf, "a %.0f ms average", 1e3 * tau_s);
  return buf;
}

void print_summary(const RunOptions& o, const RunSummary& r, const std::string& out_dir) {
  std::printf("sit-to-stand, %s controller, %s partner, %.1f s simulated%s",
              to_string(o.experiment.mode), partner::to_string(o.experiment.partner), o.duration_s,
              o.experiment.plant.noise.enabled ? ", sensor noise" : "");
  std::printf(", plant: %s", describe_plant(o.experiment.plant).c_str());
  if (o.experiment.robot_mass_error > 0.0) {
    std::printf(", model mass error %.0f %% (seed %u)", o.experiment.robot_mass_error * 100.0,
                o.experiment.robot_mass_error_seed);
  }
  std::printf("\n");
  std::printf("  states reached:");
  for (const StateEntry& e : r.states) std::printf("  %d at %.3f s", e.state, e.time_s);
  if (r.states.size() > 1) {
    char buf[32];
    std::printf(
        "\n  the hands' pull in the 50 ms before state 2: left %.1f N, right %.1f N (the "
        "threshold, %.1f N, is on %s)",
        r.pull_before_lean_N[0], r.pull_before_lean_N[1], r.hand_pull_threshold_N,
        threshold_basis(r.force_filter_time_constant_s, buf));
  }
  std::printf("\n  %s", r.stood_up ? "stood up"
                        : r.at_lift_height
                            ? "did NOT stand up: at the lift height, but off an upright or "
                              "contact bound on some tick of the final window (below)"
                            : "did NOT stand up");
  if (r.stood_from_s >= 0.0)
    std::printf(" (every standing bound held from %.2f s to the end)", r.stood_from_s);
  if (r.time_to_stand_s >= 0.0)
    std::printf(" (CoM height within 2 cm at %.2f s)", r.time_to_stand_s);
  std::printf(
      "\n  final %.0f s, ticks off each standing bound: state 4 without fault %d, CoM height %d, "
      "tilt %d, soles only %d, heels on the chair %d (of %d)",
      kStandingWindow_s, r.window_misses[0], r.window_misses[1], r.window_misses[2],
      r.window_misses[3], r.window_misses[4], r.window_ticks);
  std::printf("\n  final CoM height %.4f m, reference %.4f m (error %+.1f mm)\n",
              r.final_com_height_m, r.final_com_height_ref_m,
              1e3 * (r.final_com_height_m - r.final_com_height_ref_m));
  std::printf("  base tilt: max %.1f deg, final %.1f deg (pitch %+.1f deg, < 0: leaning back)\n",
              r.max_base_tilt_rad * kRadToDeg, r.final_base_tilt_rad * kRadToDeg,
              r.final_base_pitch_rad * kRadToDeg);
  std::printf(
      "  posture at the end: torso pitch %+.1f deg (< 0: bent back), twist %.1f deg "
      "(largest torso or hip yaw); on a stop:",
      r.final_torso_pitch_rad * kRadToDeg, r.final_twist_rad * kRadToDeg);
  if (r.final_joints_at_stop == 0) std::printf(" none");
  for (int j = 0; j < model::pact_icub::kNumJoints; ++j) {
    if (r.final_joints_at_stop >> j & 1u) std::printf(" %s", model::pact_icub::kJointNames[j]);
  }
  std::printf("\n");
  std::printf("  RMS CoM error per state (mm):");
  for (int s = 0; s < 4; ++s) std::printf("  %d: %.1f", s + 1, 1e3 * r.rms_com_error_m[s]);
  std::printf(
      "\n  torque: peak %.1f N m, integral of |tau|^2 %.0f N^2 m^2 s, over limit %.2g N m\n",
      r.peak_torque_Nm, r.torque_effort_Nm2s, std::max(0.0, r.max_torque_over_limit_Nm));
  std::printf("  alpha < 0 in %.0f %% of states 2-3; mean V decay rate there %.2f 1/s\n",
              100.0 * r.alpha_negative_fraction_23, r.V_decay_rate_23_1_s);
  std::printf(
      "  peak hand x-force %.1f N; at the end %d ground contacts (%d on the soles), %d on the "
      "chair (%.1f N; of them %d a heel against its front, %.1f N): %s\n",
      r.peak_hand_force_N, r.final_ground_contacts, r.final_ground_contacts_feet,
      r.final_chair_contacts, r.final_chair_force_magnitude_N, r.final_chair_contacts_feet,
      r.final_chair_force_feet_N, r.final_feet_only ? "feet only" : "NOT feet only");
  std::printf(
      "  slip: thighs on the chair (states 1-2) up to %.3f m/s, feet (3-4) up to %.3f m/s\n",
      r.max_seat_slip_m_s, r.max_foot_slip_m_s);
  if (r.qp_failures != 0) {
    std::printf("  QP on the feet: %llu ticks infeasible or unfinished (the last torque held)\n",
                static_cast<unsigned long long>(r.qp_failures));
  }
  if (r.faults != 0) {
    std::printf("  safe state from %.3f s, fault bits 0x%x:", r.first_fault_s, r.faults);
    for (int b = 0; b < firmware::kNumFaultBits; ++b) {
      if (r.faults & (1u << b)) std::printf(" %s", firmware::fault_name(b));
    }
    std::printf("\n");
  }
  std::printf("  controller tick per state, mean / max (us):");
  for (int s = 0; s < 4; ++s) {
    if (r.tick_count[s] > 0)
      std::printf("  %d: %.1f / %.0f", s + 1, r.tick_mean_us[s], r.tick_max_us[s]);
  }
  std::printf("\n");
  if (r.qp_ticks > 0) {
    std::printf(
        "  QP on the feet per tick: solve %.1f / %.0f us (mean / max), iterations %.1f / %d, "
        "%.1f constraints active on average, %llu failed (the last torque held)\n",
        r.qp_solve_mean_us, r.qp_solve_max_us, r.qp_iterations_mean, r.qp_iterations_max,
        r.qp_active_mean, static_cast<unsigned long long>(r.qp_failures));
  }
  std::printf("  real-time factor %.1f (%.1f s wall for %.1f s simulated)\n", r.real_time_factor,
              r.wall_time_s, o.duration_s);
  const sim::PlantCost& pc = r.plant_cost;
  if (pc.steps > 0) {
    std::printf(
        "  plant per physics step: %.0f us solving, %.0f us finding contacts; %.0f contact "
        "points, %.0f constraint rows\n",
        1e6 * pc.solve_s / pc.steps, 1e6 * pc.collide_s / pc.steps,
        static_cast<double>(pc.contact_points) / pc.steps,
        static_cast<double>(pc.constraint_rows) / pc.steps);
  }
  if (!out_dir.empty()) {
    std::printf(
        "  files in %s/: sit_to_stand.csv, joint_limits.csv (plots: tools/pact demo draws them, or "
        "python3 tools/demo/plot_demo.py %s/sit_to_stand.csv %s)\n",
        out_dir.c_str(), out_dir.c_str(), out_dir.c_str());
  }
}

int run_demo(const RunOptions& given, const std::string& out_dir) {
  RunOptions o = given;
  o.progress = true;
  o.keep_records = true;
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "pact demo: cannot create %s: %s\n", out_dir.c_str(),
                 ec.message().c_str());
    return 1;
  }
  const RunSummary r = run_sit_to_stand(o);
  const std::string csv = out_dir + "/sit_to_stand.csv";
  const std::string limits = out_dir + "/joint_limits.csv";
  if (!write_csv(r, csv) || !write_joint_limits_csv(limits)) {
    std::fprintf(stderr, "pact demo: cannot write %s or %s\n", csv.c_str(), limits.c_str());
    return 1;
  }
  print_summary(o, r, out_dir);
  return 0;  // the run completed and its files are written, whatever the robot did
}

int run_validation(const RunOptions& given, const std::string& out_dir) {
  RunOptions o = given;
  ModelCheck check;
  o.model_check = &check;
  o.keep_records = false;
  o.progress = false;
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  const RunSummary r = run_sit_to_stand(o);
  std::printf("the coupled model against the plant: %s controller, %s partner, plant: %s\n",
              to_string(o.experiment.mode), partner::to_string(o.experiment.partner),
              describe_plant(o.experiment.plant).c_str());
  std::printf("states reached:");
  for (const StateEntry& e : r.states) std::printf("  %d at %.3f s", e.state, e.time_s);
  if (r.first_fault_s >= 0.0) std::printf("  (safe state from %.3f s)", r.first_fault_s);
  std::printf("\n\n");
  for (int m = 0; m < kModelCheckModels; ++m)
    print_model_check(model_check_table(check, m), kModelCheckModelNames[m]);
  print_model_check_legend();
  const std::string csv = out_dir + "/model_check.csv";
  if (!write_model_check_csv(check, csv)) {
    std::fprintf(stderr, "pact demo: cannot write %s\n", csv.c_str());
    return 1;
  }
  std::printf("per tick: %s\n", csv.c_str());
  return 0;
}

int run_comparison(const RunOptions& base) {
  using firmware::ControlMode;
  using partner::PartnerMode;
  std::printf("%-14s %-9s %-6s %8s %12s %9s %9s %9s\n", "controller", "partner", "stood", "t_stand",
              "effort", "V_decay", "alpha<0", "hand_pk");
  std::printf("%-14s %-9s %-6s %8s %12s %9s %9s %9s\n", "", "", "", "s", "N^2m^2s", "1/s", "st.2-3",
              "N");
  for (ControlMode m :
       {ControlMode::kPartnerAware, ControlMode::kCancel, ControlMode::kRobotOnly}) {
    for (PartnerMode p : {PartnerMode::kHelping, PartnerMode::kPassive, PartnerMode::kOpposing}) {
      RunOptions o = base;
      o.experiment.mode = m;
      o.experiment.partner = p;
      o.keep_records = false;
      o.progress = false;
      const RunSummary r = run_sit_to_stand(o);
      char t_stand[16] = "-";
      if (r.at_lift_height && r.time_to_stand_s >= 0.0)
        std::snprintf(t_stand, sizeof t_stand, "%.2f", r.time_to_stand_s);
      const char* stood = stood_label(r);
      std::printf("%-14s %-9s %-6s %8s %12.0f %9.2f %8.0f%% %9.1f\n", to_string(m),
                  partner::to_string(p), stood, t_stand, r.torque_effort_Nm2s,
                  r.V_decay_rate_23_1_s, 100.0 * r.alpha_negative_fraction_23, r.peak_hand_force_N);
      std::fflush(stdout);
    }
  }
  std::printf(
      "stood: yes = on every tick of the final 2 s upright on its soles alone at the lift "
      "height; lift = at the lift height there but not upright or not on its soles alone; "
      "t_stand: CoM height within 2 cm\n");
  return 0;
}

}  // namespace pact::demo

#include "plant_study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "demo_output.hpp"
#include "pact/sim/plant.hpp"

namespace pact::demo {

namespace {

// What one replay of one window gives, tick by tick.
struct Trace {
  std::vector<std::array<Eigen::Vector3d, kStudySites>> force_N;
  std::vector<std::vector<double>> joint_velocity_rad_s;  // the robot's
  std::vector<Eigen::Matrix<double, 6, 1>> base_velocity;
};

Trace replay(const StudyRecording& rec, const SimExperiment& scene_of_run, const StudyWindow& w,
             const sim::PlantConfig& given, double& wall_s) {
  sim::PlantConfig cfg = given;
  cfg.noise.enabled = false;
  cfg.one_tick_delay = false;
  sim::Plant plant(scene_of_run.scene, cfg);
  const ReplayLog& log = rec.log;
  const double period_s = scene_of_run.plant.period_s;
  const long k0 = std::lround(w.start_s / period_s);
  const long n = std::lround(w.length_s / period_s);
  plant.restore_state(log.snapshots[static_cast<std::size_t>(k0 / log.snapshot_every_ticks)]);
  const int nj = log.joints;
  Trace t;
  std::vector<hal::JointSample> joints(static_cast<std::size_t>(nj));
  std::array<hal::WrenchSample, hal::kNumWrenchSites> wrenches{};
  hal::ImuSample imu{};
  const auto start = std::chrono::steady_clock::now();
  for (long k = k0; k < k0 + n; ++k) {
    const std::size_t at = static_cast<std::size_t>(k) * static_cast<std::size_t>(nj);
    plant.set_commands(sim::Agent::kRobot, &log.robot[at], nj);
    plant.set_commands(sim::Agent::kPartner, &log.partner[at], nj);
    plant.step();
    plant.read(sim::Agent::kRobot, joints.data(), nj, wrenches.data(), imu);
    std::array<Eigen::Vector3d, kStudySites> f;
    for (int s = 0; s < kStudySites; ++s) {
      f[s] = {wrenches[s].wrench[0], wrenches[s].wrench[1], wrenches[s].wrench[2]};
    }
    t.force_N.push_back(f);
    std::vector<double> qd(static_cast<std::size_t>(nj));
    for (int j = 0; j < nj; ++j) qd[j] = joints[j].velocity_rad_s;
    t.joint_velocity_rad_s.push_back(qd);
    t.base_velocity.push_back(plant.base_velocity(sim::Agent::kRobot));
  }
  wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return t;
}

double rms(double sum_sq, std::size_t n) {
  return n > 0 ? std::sqrt(sum_sq / static_cast<double>(n)) : 0.0;
}

WindowError compare(const Trace& x, const Trace& ref, double period_s) {
  WindowError e;
  const std::size_t n = std::min(x.force_N.size(), ref.force_N.size());
  for (int s = 0; s < kStudySites; ++s) {
    double err2 = 0.0, ref2 = 0.0, dx = 0.0, dref = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      err2 += (x.force_N[k][s] - ref.force_N[k][s]).squaredNorm();
      ref2 += ref.force_N[k][s].squaredNorm();
      if (k > 0) {
        dx += (x.force_N[k][s] - x.force_N[k - 1][s]).norm();
        dref += (ref.force_N[k][s] - ref.force_N[k - 1][s]).norm();
      }
    }
    const double ref_rms = rms(ref2, n);
    e.reference_force_rms_N[s] = ref_rms;
    e.force_rms_rel[s] = rms(err2, n) / std::max(ref_rms, kStudyForceFloor_N);
    // The floor for the change: the reference's mean change, or 0.1 % of the floor per tick.
    const double floor = 1e-3 * kStudyForceFloor_N * static_cast<double>(n > 1 ? n - 1 : 1);
    e.force_change_ratio[s] = dx / std::max(dref, floor);
  }
  double qdd_err2 = 0.0, qdd_ref2 = 0.0, v2 = 0.0, w2 = 0.0;
  std::size_t m = 0;
  for (std::size_t k = 1; k < n; ++k) {
    for (std::size_t j = 0; j < x.joint_velocity_rad_s[k].size(); ++j) {
      const double a = (x.joint_velocity_rad_s[k][j] - x.joint_velocity_rad_s[k - 1][j]) / period_s;
      const double r =
          (ref.joint_velocity_rad_s[k][j] - ref.joint_velocity_rad_s[k - 1][j]) / period_s;
      qdd_err2 += (a - r) * (a - r);
      qdd_ref2 += r * r;
    }
    v2 += (x.base_velocity[k].head<3>() - ref.base_velocity[k].head<3>()).squaredNorm();
    w2 += (x.base_velocity[k].tail<3>() - ref.base_velocity[k].tail<3>()).squaredNorm();
    ++m;
  }
  e.joint_acceleration_rms_rel = qdd_ref2 > 0.0 ? std::sqrt(qdd_err2 / qdd_ref2) : 0.0;
  e.base_velocity_rms_m_s = rms(v2, m);
  e.base_angular_velocity_rms_rad_s = rms(w2, m);
  return e;
}

sim::PlantConfig exact(int substeps) {
  sim::PlantConfig p;
  p.solver.stepper = sim::Stepper::kExact;
  p.solver.substeps = substeps;
  return p;
}

sim::PlantConfig quick(int iterations, int substeps) {
  sim::PlantConfig p;
  p.solver.stepper = sim::Stepper::kQuick;
  p.solver.iterations = iterations;
  p.solver.substeps = substeps;
  return p;
}

}  // namespace

StudyRecording record_for_study(const RunOptions& closed_loop, double window_s, double settle_s) {
  StudyRecording rec;
  RunOptions o = closed_loop;
  o.keep_records = false;
  o.progress = false;
  o.replay_log = &rec.log;
  rec.options = o;
  rec.options.replay_log = nullptr;
  rec.run = run_sit_to_stand(o);
  const double period_s = o.experiment.plant.period_s;
  const double snap_s = rec.log.snapshot_every_ticks * period_s;
  const double end_s = static_cast<double>(rec.log.snapshots.size()) * snap_s;
  const double run_end_s =
      static_cast<double>(rec.log.robot.size()) / std::max(1, rec.log.joints) * period_s;
  for (std::size_t i = 0; i < rec.run.states.size(); ++i) {
    const double entry = rec.run.states[i].time_s;
    const double leave = i + 1 < rec.run.states.size() ? rec.run.states[i + 1].time_s : run_end_s;
    double start = std::ceil((entry + settle_s) / snap_s - 1e-9) * snap_s;
    const double latest =
        std::floor((std::min(leave, run_end_s) - window_s) / snap_s + 1e-9) * snap_s;
    start = std::min(start, latest);
    if (start < entry - 1e-9 || start + window_s > run_end_s + 1e-9 || start >= end_s) continue;
    rec.windows.push_back({rec.run.states[i].state, start, window_s});
  }
  return rec;
}

std::vector<SettingResult> run_study(const StudyRecording& rec, const StudySetting& reference,
                                     const std::vector<StudySetting>& settings) {
  const SimExperiment scene_of_run = make_sim_experiment(rec.options.experiment);
  const double period_s = scene_of_run.plant.period_s;
  std::vector<Trace> ref;
  double ref_wall_s = 0.0;
  for (const StudyWindow& w : rec.windows) {
    ref.push_back(replay(rec, scene_of_run, w, reference.plant, ref_wall_s));
  }
  std::vector<SettingResult> out;
  for (const StudySetting& s : settings) {
    SettingResult r;
    r.name = s.name;
    double wall_s = 0.0, simulated_s = 0.0;
    for (std::size_t i = 0; i < rec.windows.size(); ++i) {
      const Trace t = replay(rec, scene_of_run, rec.windows[i], s.plant, wall_s);
      simulated_s += rec.windows[i].length_s;
      const WindowError e = compare(t, ref[i], period_s);
      for (int k = 0; k < kStudySites; ++k) {
        r.worst_force_rms_rel = std::max(r.worst_force_rms_rel, e.force_rms_rel[k]);
        r.worst_force_change_ratio = std::max(r.worst_force_change_ratio, e.force_change_ratio[k]);
      }
      r.windows.push_back(e);
    }
    r.wall_s_per_simulated_s = simulated_s > 0.0 ? wall_s / simulated_s : 0.0;
    r.accepted = !rec.windows.empty() && r.worst_force_rms_rel <= kStudyRmsTarget &&
                 r.worst_force_change_ratio <= kStudyChangeTarget;
    out.push_back(r);
  }
  return out;
}

StudySetting default_study_reference() {
  return {"exact, 8 substeps (0.125 ms)", exact(8)};
}

std::vector<StudySetting> default_study_settings() {
  return {
      {"exact, 4 substeps", exact(4)},
      {"exact, 2 substeps", exact(2)},
      {"exact, 1 substep (default)", exact(1)},
      {"quick 40, 1 substep", quick(40, 1)},
      {"quick 100, 1 substep", quick(100, 1)},
      {"quick 400, 1 substep", quick(400, 1)},
      {"quick 40, 2 substeps", quick(40, 2)},
      {"quick 200, 2 substeps", quick(200, 2)},
      {"unconverged (quick 40, 2, hard)", sim::PlantConfig::unconverged_quickstep40()},
  };
}

int run_plant_study(const RunOptions& base) {
  std::printf("recording the closed-loop run (plant: %s)...\n",
              describe_plant(base.experiment.plant).c_str());
  std::fflush(stdout);
  const StudyRecording rec = record_for_study(base, 0.25, 0.3);
  std::printf("windows:");
  for (const StudyWindow& w : rec.windows)
    std::printf("  state %d at %.2f-%.2f s", w.state, w.start_s, w.start_s + w.length_s);
  std::printf("\nreference: %s\n\n", default_study_reference().name.c_str());
  const std::vector<SettingResult> results =
      run_study(rec, default_study_reference(), default_study_settings());
  std::printf("%-32s %5s", "setting", "state");
  for (const char* n : kStudySiteNames) std::printf(" %15s", n);
  std::printf(" %8s %8s %8s\n", "qdd", "v_base", "cost");
  std::printf("%-32s %5s", "", "");
  for (int s = 0; s < kStudySites; ++s) std::printf(" %15s", "rms% / change");
  std::printf(" %8s %8s %8s\n", "rms%", "mm/s", "s/s");
  if (!results.empty()) {
    for (std::size_t i = 0; i < results.front().windows.size(); ++i) {
      std::printf("%-32s %5d", i == 0 ? "reference's RMS force (N)" : "", rec.windows[i].state);
      for (int s = 0; s < kStudySites; ++s)
        std::printf(" %15.1f", results.front().windows[i].reference_force_rms_N[s]);
      std::printf("\n");
    }
  }
  for (const SettingResult& r : results) {
    for (std::size_t i = 0; i < r.windows.size(); ++i) {
      const WindowError& e = r.windows[i];
      std::printf("%-32s %5d", i == 0 ? r.name.c_str() : "", rec.windows[i].state);
      for (int s = 0; s < kStudySites; ++s) {
        char cell[32];
        std::snprintf(cell, sizeof cell, "%.1f / %.2f", 100.0 * e.force_rms_rel[s],
                      e.force_change_ratio[s]);
        std::printf(" %15s", cell);
      }
      std::printf(" %8.1f %8.2f", 100.0 * e.joint_acceleration_rms_rel,
                  1e3 * e.base_velocity_rms_m_s);
      if (i == 0) std::printf(" %8.2f", r.wall_s_per_simulated_s);
      std::printf("\n");
    }
    std::printf("%-32s worst force %.1f %%, change %.2fx: %s\n", "", 100.0 * r.worst_force_rms_rel,
                r.worst_force_change_ratio, r.accepted ? "ACCEPTED" : "not accepted");
    std::fflush(stdout);
  }
  std::printf(
      "\nrms%%: the force's RMS error against the reference's replay, in %% of the reference's "
      "RMS (at least %.0f N); change: its mean tick-to-tick change over the reference's; "
      "accepted: every force within %.0f %% and %.0fx. qdd: the robot's joint accelerations' "
      "RMS error, %% of the reference's; v_base: its base velocity's RMS error; cost: wall "
      "seconds per simulated second.\n",
      kStudyForceFloor_N, 100.0 * kStudyRmsTarget, kStudyChangeTarget);
  return 0;
}

}  // namespace pact::demo

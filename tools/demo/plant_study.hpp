// The plant's convergence study: a closed-loop run's commands, replayed open loop from the
// run's own states into plants with other settings, and what the controller would read
// compared with a reference setting's replay, window by window in each state of the run.
// docs/simulation.md ("The plant's convergence") has the table it makes and the default it
// chose.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "sit_to_stand_run.hpp"

namespace pact::demo {

struct StudySetting {
  std::string name;
  sim::PlantConfig plant;
};

// One window of the recorded run, replayed in every setting.
struct StudyWindow {
  int state = 0;  // of the recorded run
  double start_s = 0.0;
  double length_s = 0.0;
};

// The wrench sites the controller reads, in hal::WrenchSite order.
inline constexpr int kStudySites = hal::kNumWrenchSites;
inline constexpr std::array<const char*, kStudySites> kStudySiteNames = {
    "l_hand", "r_hand", "l_sole", "r_sole", "l_thigh", "r_thigh"};

// A replay's error against the reference replay over one window.
struct WindowError {
  // Per site, the force's RMS error relative to the reference's RMS (floored at
  // kStudyForceFloor_N, so that a site carrying nothing is not judged by its round-off), and
  // the mean tick-to-tick change of the force relative to the reference's (floored the same).
  std::array<double, kStudySites> force_rms_rel{};
  std::array<double, kStudySites> force_change_ratio{};
  double joint_acceleration_rms_rel = 0.0;  // the robot's, both relative to the reference RMS
  double base_velocity_rms_m_s = 0.0;       // the robot's base linear velocity error
  double base_angular_velocity_rms_rad_s = 0.0;
  double reference_force_rms_N[kStudySites] = {};
};

struct SettingResult {
  std::string name;
  std::vector<WindowError> windows;  // in the order of the study's windows
  double wall_s_per_simulated_s = 0.0;
  double worst_force_rms_rel = 0.0;  // over the windows and sites
  double worst_force_change_ratio = 0.0;
  bool accepted = false;  // within kStudyRmsTarget and kStudyChangeTarget everywhere
};

inline constexpr double kStudyForceFloor_N = 2.0;
inline constexpr double kStudyRmsTarget = 0.05;    // 5 % of the reference's RMS
inline constexpr double kStudyChangeTarget = 2.0;  // tick-to-tick change within 2x the reference's

struct StudyRecording {
  RunOptions options;  // of the closed-loop run: its scene is the replays' too
  RunSummary run;      // the closed-loop run (without records)
  ReplayLog log;
  std::vector<StudyWindow> windows;
};

// Runs `closed_loop` and chooses, in each state it reached, one window of window_s starting
// at a snapshot settle_s after the state's entry (or the state's last snapshot that leaves a
// whole window).
StudyRecording record_for_study(const RunOptions& closed_loop, double window_s, double settle_s);

// Replays every window into a plant of each setting (sensor noise off and fresh samples, so
// that only the physics differs) and compares with the reference setting's replay.
std::vector<SettingResult> run_study(const StudyRecording& rec, const StudySetting& reference,
                                     const std::vector<StudySetting>& settings);

// The settings the study compares by default: the steppers, substeps and iterations.
std::vector<StudySetting> default_study_settings();
StudySetting default_study_reference();

// pact_demo --plant-study: the recording, then the table.
int run_plant_study(const RunOptions& base);

}  // namespace pact::demo

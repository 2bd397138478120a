// The plant's convergence, in short: a seated window of the closed-loop run on the default
// bench, replayed into the default plant, the old unconverged one and a reference four times
// finer (docs/simulation.md, "The plant's convergence", has the whole study). It fails when the
// default no longer reads what the finer plant reads.
#include <gtest/gtest.h>

#include "plant_study.hpp"

namespace {

using pact::demo::kStudyChangeTarget;
using pact::demo::kStudyRmsTarget;
using pact::demo::StudySetting;

// What the seated robot's controller reads: its hands on the bar and its thighs on the chair
// (the soles carry 10-20 N seated, where the default's error is larger; see the study's table).
constexpr int kSeatedLoadPaths[] = {0, 1, 4, 5};

pact::demo::StudyRecording seated_recording() {
  pact::demo::RunOptions o;
  o.duration_s = 0.6;
  return pact::demo::record_for_study(o, 0.25, 0.3);
}

pact::sim::PlantConfig exact(int substeps) {
  pact::sim::PlantConfig p;
  p.solver.substeps = substeps;
  return p;
}

TEST(PlantConvergence, TheDefaultPlantReadsWhatAFinerStepReadsSeated) {
  const pact::demo::StudyRecording rec = seated_recording();
  ASSERT_EQ(rec.windows.size(), 1u);
  EXPECT_EQ(rec.windows[0].state, 1);
  const std::vector<pact::demo::SettingResult> r =
      pact::demo::run_study(rec, {"exact, 4 substeps", exact(4)},
                            {{"default", pact::sim::PlantConfig{}},
                             {"unconverged", pact::sim::PlantConfig::unconverged_quickstep40()}});
  ASSERT_EQ(r.size(), 2u);
  const pact::demo::WindowError& d = r[0].windows[0];
  for (int s : kSeatedLoadPaths) {
    EXPECT_LE(d.force_rms_rel[s], kStudyRmsTarget) << pact::demo::kStudySiteNames[s];
  }
  for (int s = 0; s < pact::demo::kStudySites; ++s) {
    EXPECT_LE(d.force_change_ratio[s], kStudyChangeTarget) << pact::demo::kStudySiteNames[s];
  }
  // The study can tell: the old bench's hand forces jump from tick to tick tens of times more
  // than the reference's.
  const pact::demo::WindowError& u = r[1].windows[0];
  EXPECT_GT(u.force_change_ratio[0], 10.0 * kStudyChangeTarget);
  EXPECT_GT(u.force_rms_rel[0], 10.0 * kStudyRmsTarget);
  EXPECT_FALSE(r[1].accepted);
}

}  // namespace

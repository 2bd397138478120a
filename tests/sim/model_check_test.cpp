// The model check's two sides each obey Newton: the plant's momentum rate is its contact forces
// plus gravity (so the check's truth is read right), and so is the model's (so f* and the rate
// are read with one sign convention). Then their difference is the model's error alone.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "pact_icub_model.hpp"
#include "sit_to_stand_run.hpp"

namespace {

// The model check of the default experiment's first duration_s.
pact::demo::ModelCheck seated_check(double duration_s) {
  pact::demo::RunOptions o;
  o.duration_s = duration_s;
  o.keep_records = false;
  pact::demo::ModelCheck check;
  o.model_check = &check;
  pact::demo::run_sit_to_stand(o);
  return check;
}

TEST(ModelCheck, BothSidesOfTheCheckObeyNewtonSeated) {
  const pact::demo::ModelCheck check = seated_check(1.0);
  ASSERT_EQ(check.ticks.size(), 1000u);
  const double weight_N = pact::model::pact_icub::kTotalMass_kg * 9.81;
  double plant_e2 = 0.0, model_e2 = 0.0;
  int n = 0;
  for (const pact::demo::ModelCheckTick& t : check.ticks) {
    if (t.time_s < 0.3) continue;  // settling onto the seat
    ASSERT_EQ(t.state, 1);
    Eigen::Vector3d plant = Eigen::Vector3d(0.0, 0.0, -weight_N);
    Eigen::Vector3d model = plant;
    for (int s = 0; s < pact::hal::kNumWrenchSites; ++s) {
      plant += t.plant.force_N[s];
      model += t.model[0].force_N[s];
    }
    plant_e2 += (plant - t.plant.momentum_rate.head<3>()).squaredNorm();
    model_e2 += (model - t.model[0].momentum_rate.head<3>()).squaredNorm();
    ++n;
  }
  // The plant: its sensors sample the step's last forces, and a heel touches the chair's front
  // on a foot without a sensor site's share of it: a newton or two.
  EXPECT_LT(std::sqrt(plant_e2 / n), 0.01 * weight_N);
  EXPECT_LT(std::sqrt(model_e2 / n), 1e-6 * weight_N);
}

// Seated, the controller's model of the scene predicts every contact force the robot's sensors
// read within issue 23's targets: the hands within 5 N RMS, the soles and thighs within 3 % of
// the robot's weight, and before the partner's pull the momentum rate within 5 % of it. The
// design note's model, on the same ticks, misses those of the soles and thighs (it has no feet
// seated).
TEST(ModelCheck, SeatedTheModelPredictsEveryContactForce) {
  const pact::demo::ModelCheck check = seated_check(2.0);
  pact::demo::ModelCheck seated;
  for (const pact::demo::ModelCheckTick& t : check.ticks) {
    if (t.time_s >= 0.5) seated.ticks.push_back(t);  // after settling onto the seat
  }
  const double weight_N = pact::model::pact_icub::kTotalMass_kg * 9.81;
  using pact::hal::WrenchSite;
  const pact::demo::ModelCheckTable mine = pact::demo::model_check_table(seated, 0);
  const pact::demo::ModelCheckTable note = pact::demo::model_check_table(seated, 2);
  for (WrenchSite s : {WrenchSite::kLeftHand, WrenchSite::kRightHand}) {
    EXPECT_LT(mine[0][static_cast<int>(s)].rms, 5.0) << "hand " << static_cast<int>(s);
  }
  for (WrenchSite s : {WrenchSite::kLeftFoot, WrenchSite::kRightFoot, WrenchSite::kLeftUpperLeg,
                       WrenchSite::kRightUpperLeg}) {
    EXPECT_LT(mine[0][static_cast<int>(s)].rms, 0.03 * weight_N) << "site " << static_cast<int>(s);
    EXPECT_GT(note[0][static_cast<int>(s)].rms, 0.03 * weight_N) << "site " << static_cast<int>(s);
  }
  EXPECT_LT(mine[0][pact::hal::kNumWrenchSites].rms, 0.05 * weight_N) << "the momentum rate";
  // The partner's hands, which the bar carries: with the bar's share of their forces from the
  // readings the model has them nearly still, as they are (0.24 m/s^2 RMS error, the plant's
  // 0.30); with the hand pairs alone it has them accelerating apart (11.7 m/s^2).
  constexpr int kPartnerHands = pact::hal::kNumWrenchSites + 4;
  const pact::demo::ModelCheckTable pairs = pact::demo::model_check_table(seated, 4);
  EXPECT_LT(mine[0][kPartnerHands].rms, 1.0);
  EXPECT_GT(pairs[0][kPartnerHands].rms, 5.0);
}

// Leaning (state 2), the robot's shoulders and then its hips rest on their stops, and the model
// that holds them there (end_stops.hpp) predicts the momentum rate and the joint accelerations
// better than the controller's, which leaves them free, on the same ticks (measured: 42.6 ->
// 22.4 N RMS; joint accelerations 906 -> 58 rad/s^2 median, 1347 -> 227 at the 95th
// percentile). The accelerations are compared at the table's 95th percentile, not its 99th:
// 45 ms into the state both shoulders' pitch strike their stops and bounce on them for about
// 12 ticks (1.2 % of the state), an impact neither model predicts (errors of 10^3 to 3 10^4
// rad/s^2 in both), so the 99th percentile falls at the edge of that burst and measures its
// length, which any change to the run moves (953 or 1089 against 1683 free, as the
// controller's round-off changed).
TEST(ModelCheck, LeaningTheJointsOnTheirStopsAreHeldByTheirStops) {
  const pact::demo::ModelCheck check = seated_check(4.0);
  const pact::demo::ModelCheckTable free = pact::demo::model_check_table(check, 0);
  const pact::demo::ModelCheckTable held = pact::demo::model_check_table(check, 3);
  constexpr int kLinearRate = pact::hal::kNumWrenchSites, kJointAccel = kLinearRate + 2;
  ASSERT_GT(free[1][kLinearRate].ticks, 500) << "state 2 reached";
  EXPECT_LT(held[1][kLinearRate].rms, 0.7 * free[1][kLinearRate].rms);
  EXPECT_LT(held[1][kJointAccel].p95, 0.3 * free[1][kJointAccel].p95);
}

// The 10 s run's check, made once for the tests on it.
class ModelCheckOfTheWholeRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    check_ = std::make_unique<pact::demo::ModelCheck>(seated_check(10.0));
  }
  static void TearDownTestSuite() { check_.reset(); }
  static pact::demo::ModelCheckTable table(int model) {
    return pact::demo::model_check_table(*check_, model);
  }
  static constexpr int kLinearRate = pact::hal::kNumWrenchSites, kJointAccel = kLinearRate + 2;
  static constexpr int kBaseAccel = kLinearRate + 3, kPartnerHands = kLinearRate + 4;
  static std::unique_ptr<pact::demo::ModelCheck> check_;
};
std::unique_ptr<pact::demo::ModelCheck> ModelCheckOfTheWholeRun::check_;

// On the feet the partner's hands carrying the bar's share of their load too (the check's
// model 8, from both agents' hand readings as seated), against the controller's model there
// (the hand pairs alone) on the same ticks: the robot's hand forces while the feet load
// 11.6 -> 3.5 N RMS and standing 10.5 -> 2.2 N, inside issue 23's 5 N, and the partner's hands
// standing 7.7 -> 1.5 m/s^2. Closed loop it is not the controller's: docs/controller.md, "The
// bar's share on the feet, and the pelvis's tilt".
TEST_F(ModelCheckOfTheWholeRun, OnTheFeetTheBarsSharePredictsTheHands) {
  const pact::demo::ModelCheckTable own = table(0), share = table(8);
  ASSERT_GT(own[3][kLinearRate].ticks, 4000) << "the lift reached and held";
  for (int state : {2, 3}) {
    for (int site : {static_cast<int>(pact::hal::WrenchSite::kLeftHand),
                     static_cast<int>(pact::hal::WrenchSite::kRightHand)}) {
      EXPECT_LT(share[state][site].rms, 5.0) << "state " << state + 1 << ", hand " << site;
      EXPECT_LT(share[state][site].rms, 0.5 * own[state][site].rms)
          << "state " << state + 1 << ", hand " << site;
    }
  }
  EXPECT_LT(share[3][kPartnerHands].rms, 0.5 * own[3][kPartnerHands].rms);
}

// On the feet, the bar's loop between the robot's hands (ContactModel::rigid_bar_loop, the
// check's model 5) against the controller's model on the same ticks. In the lift it predicts
// the partner's hands nearly still, as the bar holds them (measured 7.7 -> 1.1 m/s^2 RMS), and
// the momentum rate and the joint accelerations better (10.3 -> 9.5 N, 58 -> 41 rad/s^2); but
// the robot's hand forces worse while the feet load (state 3: 11.6 -> 15.3 N), the squeeze the
// plant's grips give under being the loop's instantaneous internal force.
TEST_F(ModelCheckOfTheWholeRun, OnTheFeetTheBarsLoopHoldsThePartnersHandsButNotTheGripsSqueeze) {
  const pact::demo::ModelCheckTable own = table(0), loop = table(5);
  constexpr int kLeftHand = static_cast<int>(pact::hal::WrenchSite::kLeftHand);
  ASSERT_GT(own[3][kLinearRate].ticks, 4000) << "the lift reached and held";
  EXPECT_LT(loop[3][kPartnerHands].rms, 0.5 * own[3][kPartnerHands].rms);
  EXPECT_LT(loop[3][kLinearRate].rms, own[3][kLinearRate].rms);
  EXPECT_LT(loop[3][kJointAccel].rms, own[3][kJointAccel].rms);
  EXPECT_GT(loop[2][kLeftHand].rms, 1.2 * own[2][kLeftHand].rms);
}

// Most of what the controller's model misses of the robot's own motion is the boards: driven
// by the torque they applied over the step (their lag and the gearbox friction, the check's
// model 6) instead of the command, it predicts the standing robot's base angular acceleration
// within 3.9 rad/s^2 RMS instead of 12.6 (the plant's RMS is 7.9: from the command it does
// worse than predicting none), the momentum rate within 6.5 N instead of 10.3, and seated the
// rate within 13.8 N, under issue 23's 5 % of the weight (16.2 N), where the command gives 17.9.
TEST_F(ModelCheckOfTheWholeRun, TheBoardsTorqueIsWhatTheModelMissesOfTheRobotsMotion) {
  const pact::demo::ModelCheckTable own = table(0), applied = table(6);
  const double weight_N = pact::model::pact_icub::kTotalMass_kg * 9.81;
  ASSERT_GT(own[3][kLinearRate].ticks, 4000) << "the lift reached and held";
  EXPECT_GT(own[3][kBaseAccel].rms, own[3][kBaseAccel].plant_rms);
  EXPECT_LT(applied[3][kBaseAccel].rms, 0.4 * own[3][kBaseAccel].rms);
  EXPECT_LT(applied[3][kLinearRate].rms, 0.7 * own[3][kLinearRate].rms);
  EXPECT_GT(own[0][kLinearRate].rms, 0.05 * weight_N);
  EXPECT_LT(applied[0][kLinearRate].rms, 0.05 * weight_N);
}

// The partner's joint torques as its boards applied them over the step (the check's model 7)
// instead of the one-tick-old reading the controller has: its position servo's response since
// the reading, the torque loop's lag and the friction. On the feet nothing the model predicts
// moves by more than a tenth (the robot's hands 10.5 -> 10.4 N standing, the partner's hands
// 7.7 both ways): this bench's partner boards, explicit over a step, give the model nothing that a
// model of their impedance could take.
TEST_F(ModelCheckOfTheWholeRun, ThePartnersTorqueReadingIsAsGoodAsWhatItsBoardsApplied) {
  const pact::demo::ModelCheckTable own = table(0), partner = table(7);
  for (int state : {2, 3}) {
    for (int site :
         {static_cast<int>(pact::hal::WrenchSite::kLeftHand),
          static_cast<int>(pact::hal::WrenchSite::kRightHand), kLinearRate, kPartnerHands}) {
      EXPECT_NEAR(partner[state][site].rms, own[state][site].rms, 0.1 * own[state][site].rms)
          << "state " << state + 1 << ", quantity " << site;
    }
  }
}

TEST(ModelCheck, TheTableGivesEachStateReached) {
  pact::demo::ModelCheck check;
  pact::demo::ModelCheckTick a, b;
  a.state = 1;
  a.plant.force_N[0] = {3.0, 0.0, 4.0};  // error 5 N, plant 5 N
  b.state = 1;                           // error 0
  a.joints = b.joints = 2;               // the joints' accelerations are one vector
  a.plant.joint_accel_rad_s2[0] = 3.0;
  a.plant.joint_accel_rad_s2[1] = 4.0;
  a.model[0].joint_accel_rad_s2[2] = 100.0;  // beyond the tick's joints: not counted
  check.ticks = {a, b};
  const pact::demo::ModelCheckTable t = pact::demo::model_check_table(check);
  constexpr int kJointAccel = pact::hal::kNumWrenchSites + 2;
  EXPECT_STREQ(pact::demo::kModelCheckNames[kJointAccel], "dds rad/s^2");
  EXPECT_NEAR(t[0][kJointAccel].rms, std::sqrt(25.0 / 2.0), 1e-12);
  EXPECT_NEAR(t[0][kJointAccel].p99, 5.0, 1e-12);
  EXPECT_EQ(t[0][0].ticks, 2);
  EXPECT_NEAR(t[0][0].rms, std::sqrt(25.0 / 2.0), 1e-12);
  EXPECT_NEAR(t[0][0].p99, 5.0, 1e-12);
  EXPECT_NEAR(t[0][0].plant_rms, std::sqrt(25.0 / 2.0), 1e-12);
  EXPECT_EQ(t[1][0].ticks, 0) << "state 2 not reached";
}

}  // namespace

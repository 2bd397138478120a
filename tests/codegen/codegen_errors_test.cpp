// Input to pact_codegen that it must refuse, warn about or accept: one clear error
// "file:line: problem naming the element", a non-zero exit and no output written; or a warning
// and a generated model. Each case starts from a small valid robot and changes one thing.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

const char* kLink = R"(<link name="%s"><inertial><mass value="1"/>
<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
<collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>)";

std::string link(const std::string& name) {
  char buf[512];
  std::snprintf(buf, sizeof buf, kLink, name.c_str());
  return buf;
}

std::string joint(const std::string& name, const std::string& parent, const std::string& child,
                  const std::string& type = "revolute", const std::string& lower = "-1",
                  const std::string& upper = "1", const std::string& xyz = "0 0 0.1") {
  return "\n<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/><origin xyz=\"" + xyz +
         "\"/><axis xyz=\"0 1 0\"/>"
         "<limit lower=\"" +
         lower + "\" upper=\"" + upper + "\" effort=\"10\" velocity=\"5\"/></joint>\n";
}

// A link of the given mass and principal moments (all zero: a point mass), without collision.
std::string massive_link(const std::string& name, const std::string& mass,
                         const std::string& ixx = "0", const std::string& iyy = "0",
                         const std::string& izz = "0") {
  return "\n<link name=\"" + name + "\"><inertial><mass value=\"" + mass + "\"/><inertia ixx=\"" +
         ixx + "\" ixy=\"0\" ixz=\"0\" iyy=\"" + iyy + "\" iyz=\"0\" izz=\"" + izz +
         "\"/></inertial></link>\n";
}

// The 1-based line of the first occurrence of `needle` in `text`, as "file:<line>: ".
std::string at_line(const std::string& file, const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  if (pos == std::string::npos) return file + ":<" + needle + " not found>: ";
  return file + ":" + std::to_string(1 + std::count(text.begin(), text.begin() + pos, '\n')) + ": ";
}

std::string robot(const std::string& body) {
  return "<robot name=\"tiny\">" + body + "</robot>";
}

const std::string kGoodRobot = robot(link("base") + link("arm") + joint("shoulder", "base", "arm"));
const std::string kGoodDescription =
    "model tiny\nurdf tiny.urdf\nbase base\njoint shoulder\nframe arm\ncollide arm\n";

struct Result {
  int status;
  std::string output;
};

class CodegenErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("pact_codegen_errors_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  Result run(const std::string& urdf, const std::string& description) {
    write("tiny.urdf", urdf);
    write("tiny.model", description);
    const std::string cmd = std::string(PACT_CODEGEN) + " --description " +
                            (dir_ / "tiny.model").string() + " --output " +
                            (dir_ / "out").string() + " 2>&1";
    Result r{0, ""};
    FILE* pipe = popen(cmd.c_str(), "r");
    std::array<char, 256> buf{};
    while (fgets(buf.data(), buf.size(), pipe)) r.output += buf.data();
    r.status = pclose(pipe);
    return r;
  }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  // The run failed, said so once, named the file (and line, when `file` has one) and the
  // element, and wrote nothing.
  void expect_error(const Result& r, const std::string& file, const std::string& element) {
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("pact_codegen: error: "), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_NE(r.output.find(file), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(element), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << "output written despite the error";
  }
  // The run succeeded without a word and wrote the model.
  void expect_generates(const Result& r) {
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(r.output, "");
    EXPECT_TRUE(fs::exists(dir_ / "out" / "tiny_model.hpp"));
  }
  // The generated tables, to check what was accepted.
  std::string model_header() {
    std::ifstream in(dir_ / "out" / "tiny_model.hpp");
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  fs::path dir_;
};

TEST_F(CodegenErrors, TheValidRobotGenerates) {
  const Result r = run(kGoodRobot, kGoodDescription);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "tiny_model.hpp"));
}

TEST_F(CodegenErrors, MissingUrdf) {
  write("tiny.model", "model tiny\nurdf absent.urdf\nbase base\njoint shoulder\n");
  const std::string cmd = std::string(PACT_CODEGEN) + " --description " +
                          (dir_ / "tiny.model").string() + " --output " + (dir_ / "out").string() +
                          " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 256> buf{};
  while (fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int status = pclose(pipe);
  expect_error({status, out}, "tiny.model:2: ", "no such URDF file '");
  EXPECT_NE(out.find("absent.urdf'"), std::string::npos) << out;
}

TEST_F(CodegenErrors, UnparsableUrdf) {
  expect_error(run("<robot name=\"tiny\"><link name=\"base\">", kGoodDescription), "tiny.urdf",
               "cannot parse");
}

TEST_F(CodegenErrors, UnknownJoint) {
  expect_error(run(kGoodRobot, "model tiny\nurdf tiny.urdf\nbase base\njoint elbow\n"),
               "tiny.model:4: ", "joint 'elbow': no such joint");
}

TEST_F(CodegenErrors, UnknownFrame) {
  expect_error(run(kGoodRobot, kGoodDescription + "frame palm\n"),
               "tiny.model:7: ", "frame 'palm': no such link");
}

TEST_F(CodegenErrors, UnknownCollideLink) {
  expect_error(run(kGoodRobot, kGoodDescription + "collide palm\n"),
               "tiny.model:7: ", "collide 'palm': no such link");
}

TEST_F(CodegenErrors, BaseIsNoLink) {
  expect_error(run(kGoodRobot, "model tiny\nurdf tiny.urdf\nbase nosuchlink\njoint shoulder\n"),
               "tiny.model:3: ", "base 'nosuchlink': no such link");
}

// A missing line is blamed on the file as a whole, not on a line 0.
TEST_F(CodegenErrors, MissingBaseLine) {
  const Result r = run(kGoodRobot, "model tiny\nurdf tiny.urdf\njoint shoulder\n");
  expect_error(r, "tiny.model: ", "no 'base LINK' line");
  EXPECT_EQ(r.output.find(":0:"), std::string::npos) << r.output;
}

TEST_F(CodegenErrors, MissingJointLine) {
  const Result r = run(kGoodRobot, "model tiny\nurdf tiny.urdf\nbase base\n");
  expect_error(r, "tiny.model: ", "no 'joint NAME' line");
  EXPECT_EQ(r.output.find(":0:"), std::string::npos) << r.output;
}

TEST_F(CodegenErrors, TwoBaseLines) {
  expect_error(run(kGoodRobot, kGoodDescription + "base arm\n"),
               "tiny.model:7: ", "second 'base' line");
}

TEST_F(CodegenErrors, UnknownKeyInDescription) {
  expect_error(run(kGoodRobot, kGoodDescription + "joints a b\n"), "tiny.model:7", "'joints'");
}

TEST_F(CodegenErrors, KinematicLoop) {
  const std::string urdf =
      robot(link("base") + link("arm") + link("hand") + joint("shoulder", "base", "arm") +
            joint("wrist", "arm", "hand") + joint("closing", "hand", "arm"));
  expect_error(run(urdf, kGoodDescription), "tiny.urdf", "arm");
}

TEST_F(CodegenErrors, TwoRoots) {
  const std::string urdf =
      robot(link("base") + link("arm") + link("stray") + joint("shoulder", "base", "arm"));
  expect_error(run(urdf, kGoodDescription), "tiny.urdf", "stray");
}

TEST_F(CodegenErrors, MovingLinkWithZeroMass) {
  const std::string urdf =
      robot(link("base") + "\n<link name=\"arm\"/>" + joint("shoulder", "base", "arm"));
  expect_error(run(urdf, "model tiny\nurdf tiny.urdf\nbase base\njoint shoulder\n"),
               at_line("tiny.urdf", urdf, "<link name=\"arm\""),
               "the body of joint 'shoulder' (link arm) has zero total mass");
}

// A negative principal moment is no mass distribution, whatever it is merged with.
TEST_F(CodegenErrors, InertiaWithANegativeMoment) {
  const std::string bad = R"(
<link name="arm"><inertial><mass value="1"/>
<inertia ixx="0.01" ixy="0.02" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>)";
  const std::string urdf = robot(link("base") + bad + joint("shoulder", "base", "arm"));
  expect_error(run(urdf, "model tiny\nurdf tiny.urdf\nbase base\njoint shoulder\n"),
               at_line("tiny.urdf", urdf, "<link name=\"arm\""),
               "link 'arm': <inertia> has a negative principal moment (-0.01, 0.01, 0.03");
}

// The issue's repro: a sole of mass 0.05 and a zero inertia, fixed to the foot. The moving body
// (arm + sole) is valid, so is the model, and the point mass counts.
TEST_F(CodegenErrors, PointMassOnAFixedLinkGenerates) {
  const std::string urdf =
      robot(link("base") + link("arm") + massive_link("sole", "0.05") +
            joint("shoulder", "base", "arm") + joint("sole_joint", "arm", "sole", "fixed"));
  expect_generates(run(urdf, kGoodDescription + "frame sole\n"));
  EXPECT_NE(model_header().find("kTotalMass_kg = 2.05;"), std::string::npos);
}

// A body made of point masses only is a rigid body as long as they are not on one line.
TEST_F(CodegenErrors, BodyOfPointMassesOffOneLineGenerates) {
  const std::string urdf =
      robot(link("base") + massive_link("arm", "0.1") + massive_link("pad1", "0.02") +
            massive_link("pad2", "0.02") + joint("shoulder", "base", "arm") +
            joint("pad1_joint", "arm", "pad1", "fixed", "0", "0", "0.03 0 0") +
            joint("pad2_joint", "arm", "pad2", "fixed", "0", "0", "0 0.02 0.01"));
  expect_generates(run(urdf, "model tiny\nurdf tiny.urdf\nbase base\njoint shoulder\n"));
}

// One point mass moved by a joint is no rigid body: its inertia is zero. The message prints
// the moments with %g, so the small ones of two point masses 1 mm apart show (2e-07, not
// 0.000000).
TEST_F(CodegenErrors, BodyOfPointMassesOnOneLine) {
  const std::string urdf = robot(link("base") + massive_link("arm", "0.1") +
                                 massive_link("pad", "0.1") + joint("shoulder", "base", "arm") +
                                 joint("pad_joint", "arm", "pad", "fixed", "0", "0", "0.002 0 0"));
  const Result r = run(urdf, "model tiny\nurdf tiny.urdf\nbase base\njoint shoulder\n");
  expect_error(r, at_line("tiny.urdf", urdf, "<link name=\"arm\""),
               "the body of joint 'shoulder' (links arm, pad): its combined inertia about its CoM "
               "is not positive definite");
  EXPECT_NE(r.output.find(", 2e-07, 2e-07 kg m^2"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("0.000000"), std::string::npos) << r.output;
}

TEST_F(CodegenErrors, LonePointMassMovedByAJoint) {
  const std::string urdf =
      robot(link("base") + massive_link("arm", "0.1") + joint("shoulder", "base", "arm"));
  expect_error(run(urdf, "model tiny\nurdf tiny.urdf\nbase base\njoint shoulder\n"),
               at_line("tiny.urdf", urdf, "<link name=\"arm\""),
               "the body of joint 'shoulder' (link arm): its combined inertia about its CoM is not "
               "positive definite");
}

// Positive definite, but 0.01 + 0.01 < 0.05: no real body has these moments.
const std::string kImpossibleArm = massive_link("arm", "1", "0.01", "0.01", "0.05");

TEST_F(CodegenErrors, TriangleInequalityOfPrincipalMoments) {
  const std::string urdf = robot(link("base") + kImpossibleArm + joint("shoulder", "base", "arm"));
  expect_error(run(urdf, "model tiny\nurdf tiny.urdf\nbase base\njoint shoulder\n"),
               at_line("tiny.urdf", urdf, "<link name=\"arm\""),
               "the body of joint 'shoulder' (link arm): its principal moments of inertia about "
               "its CoM, 0.01, 0.01, 0.05 kg m^2, break the triangle inequality (0.01 + 0.01 < "
               "0.05)");
}

TEST_F(CodegenErrors, AllowInconsistentInertiaLetsTheBodyThrough) {
  const std::string urdf = robot(link("base") + kImpossibleArm + joint("shoulder", "base", "arm"));
  expect_generates(run(
      urdf,
      "model tiny\nurdf tiny.urdf\nbase base\njoint shoulder\nallow_inconsistent_inertia arm\n"));
}

TEST_F(CodegenErrors, AllowInconsistentInertiaOfNoLink) {
  expect_error(run(kGoodRobot, kGoodDescription + "allow_inconsistent_inertia palm\n"),
               "tiny.model:7: ", "allow_inconsistent_inertia 'palm': no such link");
}

// An override that hides nothing is kept out of descriptions: it would hide a later error.
TEST_F(CodegenErrors, AllowInconsistentInertiaNotNeededWarns) {
  const Result r = run(kGoodRobot, kGoodDescription + "allow_inconsistent_inertia arm\n");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("pact_codegen: warning: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("tiny.model:7: the body of link 'arm' satisfies the triangle inequality"),
            std::string::npos)
      << r.output;
}

// The floating base below the URDF's root: the root merges into the base body.
TEST_F(CodegenErrors, BaseBelowTheRootGenerates) {
  const std::string urdf =
      robot(link("base_link") + link("base") + link("arm") +
            joint("base_joint", "base_link", "base", "fixed", "0", "0", "0.1 0 -0.2") +
            joint("shoulder", "base", "arm"));
  expect_generates(run(urdf, kGoodDescription + "frame base_link\n"));
  const std::string header = model_header();
  EXPECT_NE(header.find("kBaseLink = \"base\";"), std::string::npos);
  EXPECT_NE(header.find("kTotalMass_kg = 3.0;"), std::string::npos) << "base_link's mass counts";
}

// A massless world root fixed to the base is dropped: nothing of it reaches the model.
TEST_F(CodegenErrors, WorldRootGenerates) {
  const std::string urdf = robot("<link name=\"world\"/>" + link("base") + link("arm") +
                                 joint("world_joint", "world", "base", "fixed", "0", "0", "0 0 1") +
                                 joint("shoulder", "base", "arm"));
  expect_generates(run(urdf, kGoodDescription));
  EXPECT_NE(model_header().find("kTotalMass_kg = 2.0;"), std::string::npos);
}

TEST_F(CodegenErrors, ActuatedJointAboveTheBase) {
  const std::string urdf = robot(link("base") + link("arm") + link("hand") +
                                 joint("shoulder", "base", "arm") + joint("wrist", "arm", "hand"));
  expect_error(run(urdf, "model tiny\nurdf tiny.urdf\nbase arm\njoint wrist\njoint shoulder\n"),
               "tiny.model:5: ", "joint 'shoulder' is above the base 'arm'");
}

// A robot with a second movable joint, wrist, with limits [lower, upper].
std::string robot_with_wrist(const std::string& lower, const std::string& upper) {
  return robot(link("base") + link("arm") + link("hand") + joint("shoulder", "base", "arm") +
               joint("wrist", "arm", "hand", "revolute", lower, upper));
}

TEST_F(CodegenErrors, LockOutsideTheLimits) {
  expect_error(
      run(robot_with_wrist("-0.87", "0.87"), kGoodDescription + "lock wrist 5\n"),
      "tiny.model:7: ", "lock value 5 of joint 'wrist' is outside its limits [-0.87, 0.87]");
}

TEST_F(CodegenErrors, LockOfAnUnknownJoint) {
  expect_error(run(kGoodRobot, kGoodDescription + "lock elbow 0.1\n"),
               "tiny.model:7: ", "lock 'elbow': no such joint");
}

TEST_F(CodegenErrors, LockOfAFixedJoint) {
  const std::string urdf =
      robot(link("base") + link("arm") + link("hand") + joint("shoulder", "base", "arm") +
            joint("wrist", "arm", "hand", "fixed"));
  expect_error(run(urdf, kGoodDescription + "lock wrist 0.1\n"),
               "tiny.model:7: ", "joint 'wrist' is fixed");
}

TEST_F(CodegenErrors, LockOfAnActuatedJoint) {
  expect_error(run(kGoodRobot, kGoodDescription + "lock shoulder 0.1\n"),
               "tiny.model:7: ", "joint 'shoulder' is both locked and actuated (line 4)");
}

TEST_F(CodegenErrors, LockValueIsNoNumber) {
  expect_error(run(robot_with_wrist("-1", "1"), kGoodDescription + "lock wrist ten\n"),
               "tiny.model:7: ", "lock value 'ten' of joint 'wrist' is not a finite number");
}

// A joint left out is held at 0; where 0 is outside its limits (iCub's elbow: [0.26, 1.85]) the
// model still generates, with a warning naming the joint where the URDF defines it.
TEST_F(CodegenErrors, ImplicitLockOutsideTheLimitsWarns) {
  const std::string urdf = robot_with_wrist("0.26", "1.85");
  const Result r = run(urdf, kGoodDescription);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.rfind("pact_codegen: warning: ", 0), 0u) << r.output;
  EXPECT_NE(r.output.find(at_line("tiny.urdf", urdf, "<joint name=\"wrist\"") +
                          "joint 'wrist' is neither actuated nor locked, so it is held at 0, "
                          "outside its limits [0.26, 1.85]"),
            std::string::npos)
      << r.output;
  EXPECT_NE(model_header().find("{\"wrist\", 0.0},"), std::string::npos);
}

// Explicit and implicit locks alike are in kLockedJoints.
TEST_F(CodegenErrors, EveryLockedJointIsInTheTable) {
  const std::string urdf = robot(link("base") + link("arm") + link("hand") + link("finger") +
                                 joint("shoulder", "base", "arm") + joint("wrist", "arm", "hand") +
                                 joint("knuckle", "hand", "finger", "prismatic", "0", "0.04"));
  expect_generates(run(urdf, kGoodDescription + "lock knuckle 0.02\n"));
  const std::string header = model_header();
  EXPECT_NE(header.find("std::array<LockedJoint, 2> kLockedJoints"), std::string::npos) << header;
  EXPECT_NE(header.find("{\"knuckle\", 0.02},"), std::string::npos);
  EXPECT_NE(header.find("{\"wrist\", 0.0},"), std::string::npos);
}

TEST_F(CodegenErrors, CollidingLinkWithOnlyAMesh) {
  const std::string mesh = R"(
<link name="arm"><inertial><mass value="1"/>
<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
<collision><geometry><mesh filename="package://tiny/arm.stl"/></geometry></collision></link>)";
  const std::string urdf = robot(link("base") + mesh + joint("shoulder", "base", "arm"));
  expect_error(run(urdf, kGoodDescription), at_line("tiny.urdf", urdf, "<link name=\"arm\""),
               "link 'arm' is asked to collide but its only collision geometry is a mesh");
}

TEST_F(CodegenErrors, JointNamesThatBecomeOneIdentifier) {
  const std::string urdf = robot(link("base") + link("arm") + link("hand") +
                                 joint("l-wrist", "base", "arm") + joint("l_wrist", "arm", "hand"));
  expect_error(
      run(urdf, "model tiny\nurdf tiny.urdf\nbase base\njoint l-wrist\njoint l_wrist\n"),
      "tiny.model:5: ", "'l_wrist' and 'l-wrist' map to the same C++ identifier 'l_wrist'");
}

TEST_F(CodegenErrors, LockedJointWithAZeroAxis) {
  std::string wrist = joint("wrist", "arm", "hand");
  wrist.replace(wrist.find("0 1 0"), 5, "0 0 0");
  const std::string urdf =
      robot(link("base") + link("arm") + link("hand") + joint("shoulder", "base", "arm") + wrist);
  expect_error(run(urdf, kGoodDescription), at_line("tiny.urdf", urdf, "<joint name=\"wrist\""),
               "joint 'wrist' has a zero axis");
}

// The same link, not asked to collide, is fine: its mesh is skipped.
TEST_F(CodegenErrors, MeshOnlyLinkNotAskedToCollideGenerates) {
  const std::string mesh = R"(
<link name="arm"><inertial><mass value="1"/>
<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
<collision><geometry><mesh filename="package://tiny/arm.stl"/></geometry></collision></link>)";
  const std::string urdf = robot(link("base") + mesh + joint("shoulder", "base", "arm"));
  expect_generates(run(urdf, "model tiny\nurdf tiny.urdf\nbase base\njoint shoulder\n"));
}

// The description asked for it, so the description's line is at fault.
TEST_F(CodegenErrors, ActuatedFixedJoint) {
  const std::string urdf =
      robot(link("base") + link("arm") + joint("shoulder", "base", "arm", "fixed"));
  expect_error(run(urdf, kGoodDescription), "tiny.model:4: ", "joint 'shoulder' is fixed in ");
}

TEST_F(CodegenErrors, ContinuousJointGenerates) {
  const std::string urdf =
      robot(link("base") + link("arm") + joint("shoulder", "base", "arm", "continuous"));
  expect_generates(run(urdf, kGoodDescription));
  EXPECT_NE(model_header().find("{-std::numeric_limits<double>::infinity()"), std::string::npos)
      << model_header();
}

}  // namespace

// Bad input to pact_codegen: one clear error naming the file and the element, a non-zero exit,
// and no output written. Each case starts from a small valid robot and breaks one thing.
#include <gtest/gtest.h>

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
                  const std::string& type = "revolute") {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
         "\"/><child link=\"" + child +
         "\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"0 1 0\"/>"
         "<limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"5\"/></joint>";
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
  // The run failed, said so once, named the file and the element, and wrote nothing.
  void expect_error(const Result& r, const std::string& file, const std::string& element) {
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("pact_codegen: error: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(file), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(element), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << "output written despite the error";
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
  expect_error({status, out}, "absent.urdf", "no such URDF");
}

TEST_F(CodegenErrors, UnparsableUrdf) {
  expect_error(run("<robot name=\"tiny\"><link name=\"base\">", kGoodDescription), "tiny.urdf",
               "cannot parse");
}

TEST_F(CodegenErrors, UnknownJoint) {
  expect_error(run(kGoodRobot, "model tiny\nurdf tiny.urdf\nbase base\njoint elbow\n"),
               "tiny.model", "joint 'elbow'");
}

TEST_F(CodegenErrors, UnknownFrame) {
  expect_error(run(kGoodRobot, kGoodDescription + "frame palm\n"), "tiny.model", "frame 'palm'");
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
      robot(link("base") + "<link name=\"arm\"/>" + joint("shoulder", "base", "arm"));
  expect_error(run(urdf, "model tiny\nurdf tiny.urdf\nbase base\njoint shoulder\n"), "tiny.urdf",
               "joint 'shoulder'");
}

TEST_F(CodegenErrors, InertiaNotPositiveDefinite) {
  const std::string bad = R"(<link name="arm"><inertial><mass value="1"/>
<inertia ixx="0.01" ixy="0.02" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>)";
  const std::string urdf = robot(link("base") + bad + joint("shoulder", "base", "arm"));
  expect_error(run(urdf, "model tiny\nurdf tiny.urdf\nbase base\njoint shoulder\n"), "tiny.urdf",
               "link 'arm'");
}

TEST_F(CodegenErrors, CollidingLinkWithOnlyAMesh) {
  const std::string mesh = R"(<link name="arm"><inertial><mass value="1"/>
<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
<collision><geometry><mesh filename="package://tiny/arm.stl"/></geometry></collision></link>)";
  const std::string urdf = robot(link("base") + mesh + joint("shoulder", "base", "arm"));
  expect_error(run(urdf, kGoodDescription), "tiny.urdf", "link 'arm'");
}

TEST_F(CodegenErrors, ActuatedFixedJoint) {
  const std::string urdf =
      robot(link("base") + link("arm") + joint("shoulder", "base", "arm", "fixed"));
  expect_error(run(urdf, kGoodDescription), "tiny.urdf", "joint 'shoulder'");
}

}  // namespace

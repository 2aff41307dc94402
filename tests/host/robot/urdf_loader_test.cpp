// URDF loading with urdfdom: the shipped Panda, a generic arm, and clear errors (file + element)
// for broken files.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "robot/panda.hpp"
#include "robot/robot_kinematics.hpp"
#include "robot/urdf_loader.hpp"

namespace hri::robot {
namespace {

const std::string kData = std::string(HRI_SOURCE_DIR) + "/tests/host/robot/data/";

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A one-joint arm whose joint element can be replaced.
std::string oneJointArm(const std::string& joint_body, const std::string& type = "revolute") {
  return R"(<?xml version="1.0"?><robot name="one"><link name="base"/>
<joint name="j1" type=")" +
         type + R"("><parent link="base"/><child link="l1"/>)" + joint_body +
         R"(</joint><link name="l1"><collision><geometry><sphere radius="0.05"/></geometry>
</collision></link></robot>)";
}

const std::string kGoodJoint =
    R"(<axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/>
<hri_limits acceleration="2" jerk="20"/>)";

TEST(UrdfLoader, ShippedPandaFileLoadsWithAllJointsLimitsAndShapes) {
  RobotDescription d;
  std::string error;
  UrdfLoadOptions options;  // defaults: root link, the only leaf
  ASSERT_TRUE(
      loadUrdfFile(std::string(HRI_SOURCE_DIR) + "/host/robot/urdf/panda.urdf", d, &error, options))
      << error;
  EXPECT_EQ(d.name, "panda");
  EXPECT_EQ(d.base_link, "panda_link0");
  EXPECT_EQ(d.tip_link, "panda_hand_tcp");
  ASSERT_EQ(d.jointCount(), 7);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(d.joints[i].name, "panda_joint" + std::to_string(i + 1));
    EXPECT_EQ(d.joints[i].type, JointType::kRevolute);
    EXPECT_EQ(d.joints[i].limits.lower, panda::kPositionLower[i]);
    EXPECT_EQ(d.joints[i].limits.upper, panda::kPositionUpper[i]);
    EXPECT_EQ(d.joints[i].limits.velocity, panda::kVelocity[i]);
    EXPECT_EQ(d.joints[i].limits.acceleration, panda::kAcceleration[i]);
    EXPECT_EQ(d.joints[i].limits.jerk, panda::kJerk[i]);
  }
  EXPECT_EQ(d.link_names.front(), "panda_link0");
  EXPECT_EQ(d.link_names.back(), "panda_link7");
  // Capsules: base 1, links 1-3 one each, link 4 two, links 5-6 one each, link 7 one plus the two
  // hand capsules folded in through the fixed flange and hand joints.
  ASSERT_EQ(d.capsules.size(), 11u);
  int per_link[8] = {};
  for (const LinkCapsule& c : d.capsules) ++per_link[c.link];
  EXPECT_EQ(per_link[0], 1);
  EXPECT_EQ(per_link[4], 2);
  EXPECT_EQ(per_link[7], 3);
  // The tool frame is flange (0.107) + hand TCP (0.1034) along z7, turned -pi/4 about z.
  EXPECT_NEAR(d.tool.translation.z(), 0.107 + 0.1034, 1e-12);
  EXPECT_NEAR(d.tool.rotation(0, 0), std::cos(-panda::kPi / 4), 1e-12);
  EXPECT_NEAR(d.tool.rotation(1, 0), std::sin(-panda::kPi / 4), 1e-12);
  // The hand's wide capsule: its ends are (0, +-0.075, 0.045) in the hand frame, i.e. turned by
  // -pi/4 and lifted by the flange in link 7.
  const LinkCapsule& hand = d.capsules[d.capsules.size() - 2];
  EXPECT_EQ(hand.link, 7);
  EXPECT_DOUBLE_EQ(hand.radius, 0.04);
  const double s = std::sqrt(0.5) * 0.075;
  EXPECT_NEAR((hand.a - Eigen::Vector3d(-s, -s, 0.107 + 0.045)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((hand.b - Eigen::Vector3d(s, s, 0.107 + 0.045)).norm(), 0.0, 1e-12);
}

TEST(UrdfLoader, EmbeddedPandaEqualsTheFileInTheTree) {
  RobotDescription from_text, from_file;
  ASSERT_TRUE(panda::loadDescription(from_text));
  ASSERT_TRUE(loadUrdfFile(HRI_SOURCE_DIR "/host/robot/urdf/panda.urdf", from_file, nullptr));
  RobotKinematics a, b;
  ASSERT_TRUE(a.init(from_text));
  ASSERT_TRUE(b.init(from_file));
  EXPECT_EQ(a.endEffector(panda::readyPose()), b.endEffector(panda::readyPose()));
  EXPECT_EQ(a.vertexCount(), b.vertexCount());
}

TEST(UrdfLoader, CylinderIsACapsuleAlongItsLocalZ) {
  const std::string xml = R"(<?xml version="1.0"?><robot name="c"><link name="base"/>
<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>)" +
                          kGoodJoint + R"(</joint>
<link name="l1"><collision><origin xyz="1 2 3" rpy="1.5707963267948966 0 0"/>
<geometry><cylinder radius="0.1" length="0.4"/></geometry></collision></link></robot>)";
  RobotDescription d;
  std::string error;
  ASSERT_TRUE(loadUrdfString(xml, d, &error)) << error;
  ASSERT_EQ(d.capsules.size(), 1u);
  // RotX(pi/2) takes local +z to -y: ends at (1, 2 -+ 0.2, 3).
  EXPECT_NEAR((d.capsules[0].a - Eigen::Vector3d(1, 2.2, 3)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((d.capsules[0].b - Eigen::Vector3d(1, 1.8, 3)).norm(), 0.0, 1e-12);
  EXPECT_EQ(d.capsules[0].radius, 0.1);
  EXPECT_EQ(d.capsules[0].link, 1);
}

TEST(UrdfLoader, MissingFileNamesThePath) {
  RobotDescription d;
  std::string error;
  EXPECT_FALSE(loadUrdfFile(kData + "does_not_exist.urdf", d, &error));
  EXPECT_TRUE(contains(error, "does_not_exist.urdf")) << error;
  EXPECT_TRUE(contains(error, "cannot open")) << error;
}

TEST(UrdfLoader, MalformedXmlNamesTheFileAndTheLine) {
  RobotDescription d;
  std::string error;
  EXPECT_FALSE(loadUrdfFile(kData + "broken_xml.urdf", d, &error));
  EXPECT_TRUE(contains(error, "broken_xml.urdf: XML error at line ")) << error;
}

TEST(UrdfLoader, MeshCollisionNamesFileLinkAndElement) {
  RobotDescription d;
  std::string error;
  EXPECT_FALSE(loadUrdfFile(kData + "mesh_collision.urdf", d, &error));
  EXPECT_TRUE(contains(error, "mesh_collision.urdf")) << error;
  EXPECT_TRUE(contains(error, "link 'forearm'")) << error;
  EXPECT_TRUE(contains(error, "<mesh>")) << error;
}

TEST(UrdfLoader, JointErrorsNameTheJoint) {
  struct Case {
    std::string body;
    std::string type;
    std::string expected;
  };
  const Case cases[] = {
      {R"(<axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/>)", "revolute",
       "no <hri_limits"},
      {R"(<axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/>
<hri_limits jerk="20"/>)",
       "revolute", "acceleration"},
      {R"(<axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/>
<hri_limits acceleration="fast" jerk="20"/>)",
       "revolute", "not a number"},
      {R"(<axis xyz="0 0 1"/><limit lower="1" upper="-1" velocity="1" effort="1"/>
<hri_limits acceleration="2" jerk="20"/>)",
       "revolute", "lower < upper"},
      {R"(<axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="0" effort="1"/>
<hri_limits acceleration="2" jerk="20"/>)",
       "revolute", "velocity"},
      {R"(<axis xyz="0 0 1"/><hri_limits acceleration="2" jerk="20"/>)", "continuous",
       "no <limit>"},
      {kGoodJoint, "floating", "type must be"},
  };
  for (const Case& c : cases) {
    RobotDescription d;
    std::string error;
    EXPECT_FALSE(loadUrdfString(oneJointArm(c.body, c.type), d, &error, {}, "arm.urdf"))
        << c.expected;
    EXPECT_TRUE(contains(error, "arm.urdf: ")) << error;
    EXPECT_TRUE(contains(error, c.expected)) << "expected '" << c.expected << "' in: " << error;
    if (c.type != "floating" || contains(error, "joint")) {
      EXPECT_TRUE(contains(error, "j1")) << error;
    }
  }
  RobotDescription d;
  std::string error;
  EXPECT_TRUE(loadUrdfString(oneJointArm(kGoodJoint), d, &error)) << error;
}

TEST(UrdfLoader, RevoluteWithoutLimitIsRejectedByUrdfdomWithItsMessage) {
  RobotDescription d;
  std::string error;
  EXPECT_FALSE(loadUrdfString(oneJointArm(R"(<axis xyz="0 0 1"/>)"), d, &error, {}, "x.urdf"));
  EXPECT_TRUE(contains(error, "x.urdf: urdfdom")) << error;
  EXPECT_TRUE(contains(error, "j1")) << error;
}

TEST(UrdfLoader, BadNumbersInShapesAreReported) {
  const std::string bad_radius = R"(<?xml version="1.0"?><robot name="c"><link name="base"/>
<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>)" +
                                 kGoodJoint + R"(</joint>
<link name="l1"><collision><geometry><sphere radius="abc"/></geometry></collision></link></robot>)";
  RobotDescription d;
  std::string error;
  EXPECT_FALSE(loadUrdfString(bad_radius, d, &error, {}, "r.urdf"));
  EXPECT_TRUE(contains(error, "r.urdf")) << error;
  EXPECT_TRUE(contains(error, "radius")) << error;

  const std::string zero_radius = R"(<?xml version="1.0"?><robot name="c"><link name="base"/>
<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>)" +
                                  kGoodJoint + R"(</joint>
<link name="l1"><collision><geometry><cylinder radius="0" length="1"/></geometry></collision>
</link></robot>)";
  EXPECT_FALSE(loadUrdfString(zero_radius, d, &error, {}, "z.urdf"));
  EXPECT_TRUE(contains(error, "link 'l1'")) << error;
  EXPECT_TRUE(contains(error, "radius must be > 0")) << error;
}

// Base with two branches: an arm of two joints, and a moving finger on the first link.
const std::string kBranched = R"(<?xml version="1.0"?><robot name="b"><link name="base"/>
<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>)" +
                              kGoodJoint + R"(</joint><link name="l1"/>
<joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 1"/>)" +
                              kGoodJoint + R"(</joint><link name="l2"/>
<joint name="finger" type="prismatic"><parent link="l1"/><child link="f"/>)" +
                              kGoodJoint + R"(</joint><link name="f"/></robot>)";

TEST(UrdfLoader, BranchedTreeNeedsATipAndMovingSideBranchesAreExplicit) {
  RobotDescription d;
  std::string error;
  EXPECT_FALSE(loadUrdfString(kBranched, d, &error));
  EXPECT_TRUE(contains(error, "2 leaf links")) << error;
  EXPECT_TRUE(contains(error, "'l2'")) << error;
  EXPECT_TRUE(contains(error, "'f'")) << error;

  UrdfLoadOptions options;
  options.tip_link = "l2";
  EXPECT_FALSE(loadUrdfString(kBranched, d, &error, options));
  EXPECT_TRUE(contains(error, "joint 'finger' moves link 'f' off the chain 'base' -> 'l2'"))
      << error;

  options.ignore_moving_side_branches = true;
  ASSERT_TRUE(loadUrdfString(kBranched, d, &error, options)) << error;
  EXPECT_EQ(d.jointCount(), 2);
  EXPECT_EQ(d.tip_link, "l2");

  options.tip_link = "nowhere";
  EXPECT_FALSE(loadUrdfString(kBranched, d, &error, options));
  EXPECT_TRUE(contains(error, "tip link 'nowhere' not found")) << error;

  options.tip_link = "l2";
  options.base_link = "f";
  EXPECT_FALSE(loadUrdfString(kBranched, d, &error, options));
  EXPECT_TRUE(contains(error, "not below base link 'f'")) << error;
}

TEST(UrdfLoader, MoreThanSevenJointsIsAnError) {
  std::string xml = R"(<?xml version="1.0"?><robot name="long"><link name="l0"/>)";
  for (int i = 1; i <= 8; ++i) {
    xml += "<joint name=\"j" + std::to_string(i) + "\" type=\"revolute\"><parent link=\"l" +
           std::to_string(i - 1) + "\"/><child link=\"l" + std::to_string(i) + "\"/>" + kGoodJoint +
           "</joint><link name=\"l" + std::to_string(i) + "\"/>";
  }
  xml += "</robot>";
  RobotDescription d;
  std::string error;
  EXPECT_FALSE(loadUrdfString(xml, d, &error, {}, "long.urdf"));
  EXPECT_TRUE(contains(error, "8 moving joints")) << error;
  EXPECT_TRUE(contains(error, "at most 7")) << error;
}

TEST(UrdfLoader, FailedLoadLeavesTheOutputUntouched) {
  RobotDescription d;
  ASSERT_TRUE(panda::loadDescription(d));
  std::string error;
  EXPECT_FALSE(loadUrdfFile(kData + "mesh_collision.urdf", d, &error));
  EXPECT_EQ(d.jointCount(), 7);
  EXPECT_EQ(d.name, "panda");
}

}  // namespace
}  // namespace hri::robot

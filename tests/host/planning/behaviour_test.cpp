#include "planning/behaviour.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hri::planning {
namespace {

TEST(Behaviour, BuiltinPresetsFollowThePaper) {
  const BehaviourTable& t = builtinBehaviours();
  ASSERT_EQ(t.presets.size(), 4u);
  const Behaviour* b1 = t.find("B1");
  const Behaviour* b2 = t.find("B2");
  const Behaviour* b3 = t.find("B3");
  const Behaviour* b4 = t.find("B4");
  ASSERT_TRUE(b1 && b2 && b3 && b4);
  // B1: low v, short d; B2: low v, long d; B3: high v, short d; B4: high v, long d.
  EXPECT_EQ(b1->v_max, b2->v_max);
  EXPECT_EQ(b3->v_max, b4->v_max);
  EXPECT_LT(b1->v_max, b3->v_max);
  EXPECT_EQ(b1->d_max, b3->d_max);
  EXPECT_EQ(b2->d_max, b4->d_max);
  EXPECT_LT(b1->d_max, b2->d_max);
  EXPECT_EQ(b1->name, "Reactive and cautious");
  EXPECT_EQ(b4->name, "Anticipatory yet efficient");
}

TEST(Behaviour, BoundsScaleWithVmaxAndDmaxAndRespectTheArm) {
  const BehaviourMapping m{1.5, 1.0};
  const JointVector arm = JointVector::Constant(2.0);
  const BehaviourBounds slow = boundsFor({"x", "x", 0.4, 0.1}, m, arm);
  const BehaviourBounds fast = boundsFor({"x", "x", 0.8, 0.3}, m, arm);
  EXPECT_NEAR(slow.joint_velocity[0], 0.6, 1e-12);
  EXPECT_NEAR(fast.joint_velocity[0], 1.2, 1e-12);
  EXPECT_NEAR(fast.d_safe / slow.d_safe, 3.0, 1e-12);
  const BehaviourBounds capped = boundsFor({"x", "x", 2.0, 0.1}, m, arm);
  EXPECT_EQ(capped.joint_velocity, arm);  // never beyond the arm's limits
}

TEST(Behaviour, BrokenConfigsNameTheProblem) {
  std::string err;
  EXPECT_FALSE(parseBehaviours("[mapping\n", "b.toml", err));
  EXPECT_NE(err.find("b.toml"), std::string::npos);
  EXPECT_NE(err.find("line"), std::string::npos);
  EXPECT_FALSE(parseBehaviours("[mapping]\njoint_speed_per_ee_speed = 1.5\n", "b.toml", err));
  EXPECT_NE(err.find("mapping.d_safe_per_d_max"), std::string::npos) << err;
  const std::string head = "[mapping]\njoint_speed_per_ee_speed = 1.5\nd_safe_per_d_max = 1.0\n";
  EXPECT_FALSE(parseBehaviours(head, "b.toml", err));
  EXPECT_NE(err.find("no [behaviour"), std::string::npos) << err;
  EXPECT_FALSE(
      parseBehaviours(head + "[behaviour.X]\nv_max = 'fast'\nd_max = 0.1\n", "b.toml", err));
  EXPECT_NE(err.find("behaviour.X.v_max"), std::string::npos) << err;
  EXPECT_FALSE(parseBehaviours(head + "[behaviour.X]\nv_max = 5.0\nd_max = 0.1\n", "b.toml", err));
  EXPECT_NE(err.find("v_max must be in (0, 2]"), std::string::npos) << err;
  EXPECT_TRUE(parseBehaviours(head + "[behaviour.X]\nv_max = 0.5\nd_max = 0.1\n", "b.toml", err));
}

// The mapping scales d_safe and the joint speed bound: no value may remove or invert them.
TEST(Behaviour, MappingOutOfRangeNamesTheKey) {
  const std::string preset = "[behaviour.X]\nv_max = 0.5\nd_max = 0.1\n";
  for (const char* bad : {"-1.0", "0.0", "nan", "inf", "-inf", "11.0"}) {
    std::string err;
    EXPECT_FALSE(parseBehaviours(std::string("[mapping]\njoint_speed_per_ee_speed = 1.5\n") +
                                     "d_safe_per_d_max = " + bad + "\n" + preset,
                                 "b.toml", err))
        << bad;
    EXPECT_NE(err.find("b.toml: key 'mapping.d_safe_per_d_max' must be in (0, 10]"),
              std::string::npos)
        << err;
    EXPECT_FALSE(parseBehaviours(std::string("[mapping]\njoint_speed_per_ee_speed = ") + bad +
                                     "\nd_safe_per_d_max = 1.0\n" + preset,
                                 "b.toml", err))
        << bad;
    EXPECT_NE(err.find("key 'mapping.joint_speed_per_ee_speed'"), std::string::npos) << err;
  }
}

TEST(Behaviour, ValidationRejectsNaNAndNegative) {
  std::string err;
  EXPECT_FALSE(validateBehaviour({"c", "c", std::nan(""), 0.1}, err));
  EXPECT_FALSE(validateBehaviour({"c", "c", 0.5, -0.1}, err));
  EXPECT_FALSE(validateBehaviour({"c", "c", 0.0, 0.1}, err));
  EXPECT_FALSE(validateBehaviour({"c", "c", 0.5, std::nan("")}, err));
  EXPECT_FALSE(validateBehaviour({"c", "c", HUGE_VAL, 0.1}, err));
  EXPECT_TRUE(validateBehaviour({"c", "c", 0.5, 0.0}, err));
}

}  // namespace
}  // namespace hri::planning

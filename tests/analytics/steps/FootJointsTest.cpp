// Finding the foot joints by name, overrides, and the errors when they are missing.

#include <gtest/gtest.h>

#include "stepgraph/analytics/Contacts.h"

namespace stepgraph {
namespace {

// A leg chain per side: hip > knee > ankle > toe (> end site), with the given names.
Skeleton legs(const std::vector<std::string>& left, const std::vector<std::string>& right) {
  Skeleton s;
  Joint root;
  root.name = "Hips";
  s.addJoint(root);
  for (const auto* names : {&left, &right}) {
    int parent = 0;
    for (const std::string& name : *names) {
      Joint j;
      j.name = name;
      j.parent = parent;
      j.restOffsetM = {0.0, -0.4, 0.0};
      parent = s.addJoint(j);
    }
  }
  return s;
}

struct NamingCase {
  const char* convention;
  std::vector<std::string> left, right;
  const char *leftAnkle, *leftToe, *rightAnkle, *rightToe;
};

TEST(FootJoints, FindsTheUsualNamingConventions) {
  const std::vector<NamingCase> cases = {
      {"CMU BVH",
       {"LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase"},
       {"RightUpLeg", "RightLeg", "RightFoot", "RightToeBase"},
       "LeftFoot",
       "LeftToeBase",
       "RightFoot",
       "RightToeBase"},
      {"CMU ASF",
       {"lhipjoint", "lfemur", "ltibia", "lfoot", "ltoes"},
       {"rhipjoint", "rfemur", "rtibia", "rfoot", "rtoes"},
       "lfoot",
       "ltoes",
       "rfoot",
       "rtoes"},
      {"Bandai Namco",
       {"UpperLeg_L", "LowerLeg_L", "Foot_L", "Toes_L"},
       {"UpperLeg_R", "LowerLeg_R", "Foot_R", "Toes_R"},
       "Foot_L",
       "Toes_L",
       "Foot_R",
       "Toes_R"},
      {"ankle words",
       {"LeftHip", "LeftKnee", "LeftAnkle", "LeftToe"},
       {"RightHip", "RightKnee", "RightAnkle", "RightToe"},
       "LeftAnkle",
       "LeftToe",
       "RightAnkle",
       "RightToe"},
      {"snake case",
       {"l_hip", "l_knee", "l_ankle", "l_toe"},
       {"r_hip", "r_knee", "r_ankle", "r_toe"},
       "l_ankle",
       "l_toe",
       "r_ankle",
       "r_toe"},
      {"suffix",
       {"Hip_L", "Knee_L", "Ankle_L", "Toe_L"},
       {"Hip_R", "Knee_R", "Ankle_R", "Toe_R"},
       "Ankle_L",
       "Toe_L",
       "Ankle_R",
       "Toe_R"},
      {"mixamo",
       {"mixamorig:LeftUpLeg", "mixamorig:LeftLeg", "mixamorig:LeftFoot", "mixamorig:LeftToeBase"},
       {"mixamorig:RightUpLeg", "mixamorig:RightLeg", "mixamorig:RightFoot",
        "mixamorig:RightToeBase"},
       "mixamorig:LeftFoot",
       "mixamorig:LeftToeBase",
       "mixamorig:RightFoot",
       "mixamorig:RightToeBase"},
      {"3ds Max biped",
       {"Bip01 L Thigh", "Bip01 L Calf", "Bip01 L Foot", "Bip01 L Toe0"},
       {"Bip01 R Thigh", "Bip01 R Calf", "Bip01 R Foot", "Bip01 R Toe0"},
       "Bip01 L Foot",
       "Bip01 L Toe0",
       "Bip01 R Foot",
       "Bip01 R Toe0"},
  };
  for (const NamingCase& c : cases) {
    SCOPED_TRACE(c.convention);
    const Skeleton s = legs(c.left, c.right);
    const FootJoints feet = findFootJoints(s);
    EXPECT_EQ(s.joint(feet.leftAnkle).name, c.leftAnkle);
    EXPECT_EQ(s.joint(feet.leftToe).name, c.leftToe);
    EXPECT_EQ(s.joint(feet.rightAnkle).name, c.rightAnkle);
    EXPECT_EQ(s.joint(feet.rightToe).name, c.rightToe);
    EXPECT_TRUE(feet.warnings.empty());
  }
}

TEST(FootJoints, PrefersAnkleOverFootAndTakesTheFootAsToe) {
  // Kinect-style: the "foot" point hangs below the ankle.
  const Skeleton s = legs({"HipLeft", "KneeLeft", "AnkleLeft", "FootLeft"},
                          {"HipRight", "KneeRight", "AnkleRight", "FootRight"});
  const FootJoints feet = findFootJoints(s);
  EXPECT_EQ(s.joint(feet.leftAnkle).name, "AnkleLeft");
  EXPECT_EQ(s.joint(feet.leftToe).name, "FootLeft");
  EXPECT_EQ(s.joint(feet.rightAnkle).name, "AnkleRight");
  EXPECT_EQ(s.joint(feet.rightToe).name, "FootRight");
  ASSERT_EQ(feet.warnings.size(), 2u);  // the toes were found as children, not by name
  EXPECT_NE(feet.warnings[0].find("child"), std::string::npos) << feet.warnings[0];
}

TEST(FootJoints, FallsBackToTheAnkleWithoutToe) {
  const Skeleton s =
      legs({"LeftUpLeg", "LeftLeg", "LeftFoot"}, {"RightUpLeg", "RightLeg", "RightFoot"});
  const FootJoints feet = findFootJoints(s);
  EXPECT_EQ(feet.leftToe, feet.leftAnkle);
  EXPECT_EQ(feet.rightToe, feet.rightAnkle);
  ASSERT_EQ(feet.warnings.size(), 2u);
  EXPECT_NE(feet.warnings[0].find("alone"), std::string::npos) << feet.warnings[0];
}

TEST(FootJoints, MappingOverridesTheNames) {
  const Skeleton s = legs({"a1", "a2", "a3", "a4"}, {"b1", "b2", "b3", "b4"});
  EXPECT_THROW(findFootJoints(s), FootJointError);
  FootJointNames names{"a3", "a4", "b3", "b4"};
  const FootJoints feet = findFootJoints(s, names);
  EXPECT_EQ(s.joint(feet.leftAnkle).name, "a3");
  EXPECT_EQ(s.joint(feet.leftToe).name, "a4");
  EXPECT_EQ(s.joint(feet.rightAnkle).name, "b3");
  EXPECT_EQ(s.joint(feet.rightToe).name, "b4");
}

TEST(FootJoints, ErrorsNameTheMissingJoint) {
  const Skeleton s = legs({"LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase"}, {"x", "y", "z"});
  try {
    findFootJoints(s);
    FAIL() << "expected FootJointError";
  } catch (const FootJointError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("right ankle"), std::string::npos) << what;
    EXPECT_NE(what.find("rightfoot"), std::string::npos) << what;  // what was tried
    EXPECT_NE(what.find("LeftFoot"), std::string::npos) << what;   // the joints present
  }
  FootJointNames names;
  names.rightAnkle = "RightAnkle";
  try {
    findFootJoints(s, names);
    FAIL() << "expected FootJointError";
  } catch (const FootJointError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'RightAnkle'"), std::string::npos) << what;
    EXPECT_NE(what.find("right ankle"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace stepgraph

// The URDF of the virtual human: mass, DoF count and split, frames, standing CoM height.
#include <algorithm>
#include <map>

#include "dynamics/center_of_mass.hpp"
#include "model_fixture.hpp"

namespace vh::test {
namespace {

TEST(VirtualHumanUrdf, MassAndDegreesOfFreedom) {
  const Model& model = virtualHuman();
  EXPECT_NEAR(model.total_mass, 70.0, 0.5);
  EXPECT_EQ(model.nq, 46);
  EXPECT_EQ(model.nv, 45);
  EXPECT_EQ(model.nActuated(), 39);
  EXPECT_EQ(model.body_names[0], "pelvis");
}

TEST(VirtualHumanUrdf, JointSplitAsThePaper) {
  // ROBIO 2011: 8 per leg, 7 per arm, 3 thorax, 3 chest, 3 head.
  const Model& model = virtualHuman();
  std::map<std::string, int> count;
  for (int i = 1; i < model.nbodies; ++i) {
    const std::string& name = model.joint_names[i];
    const std::string group =
        name.rfind("l_", 0) == 0 || name.rfind("r_", 0) == 0
            ? name.substr(0, 2) + (name.find("hip") != std::string::npos ||
                                           name.find("knee") != std::string::npos ||
                                           name.find("ankle") != std::string::npos ||
                                           name.find("toe") != std::string::npos
                                       ? "leg"
                                       : "arm")
            : name.substr(0, name.find('_'));
    ++count[group];
  }
  const std::map<std::string, int> expected{{"l_leg", 8},  {"r_leg", 8}, {"l_arm", 7}, {"r_arm", 7},
                                            {"thorax", 3}, {"chest", 3}, {"head", 3}};
  EXPECT_EQ(count, expected);
}

TEST(VirtualHumanUrdf, NamedFramesExist) {
  const Model& model = virtualHuman();
  for (const char* name : {"lhand", "rhand", "lfoot_c1", "lfoot_c2", "lfoot_c3", "lfoot_c4",
                           "rfoot_c1", "rfoot_c2", "rfoot_c3", "rfoot_c4"})
    EXPECT_NO_THROW(model.frameId(name)) << name;
  EXPECT_THROW(model.frameId("no_such_frame"), ModelError);
}

TEST(VirtualHumanUrdf, JointLimitsAreOrderedAndContainZero) {
  const Model& model = virtualHuman();
  for (int j = 0; j < model.nActuated(); ++j) {
    EXPECT_LT(model.lower_limit[j], model.upper_limit[j]) << model.joint_names[j + 1];
    EXPECT_LE(model.lower_limit[j], 0.0) << model.joint_names[j + 1];
    EXPECT_GE(model.upper_limit[j], 0.0) << model.joint_names[j + 1];
  }
}

TEST(VirtualHumanUrdf, StandingCoMHeight) {
  // Flat feet, straight legs: CoM at about 0.96 - 1.00 m (Winter: 0.57 H).
  const Model& model = virtualHuman();
  Data data(model);
  Eigen::VectorXd q = model.neutralConfiguration();
  forwardKinematics(model, data, q);
  updateFramePlacements(model, data);
  const double sole = data.oMf[model.frameId("lfoot_c1")].p.z();
  for (const char* c : {"lfoot_c2", "lfoot_c3", "lfoot_c4", "rfoot_c1", "rfoot_c4"})
    EXPECT_NEAR(data.oMf[model.frameId(c)].p.z(), sole, 1e-12) << "soles are flat";
  q[2] = -sole;
  const Vector3 com = centerOfMass(model, data, q);
  EXPECT_GT(com.z(), 0.96);
  EXPECT_LT(com.z(), 1.00);
  EXPECT_NEAR(com.y(), 0.0, 1e-12) << "left and right mirror";
}

}  // namespace
}  // namespace vh::test

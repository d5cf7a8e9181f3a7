#include "plant/standing_posture.hpp"

#include <string>

namespace vh {

Eigen::VectorXd standingPosture(const Model& model, StartPose pose) {
  const bool holding = pose == StartPose::kHolding;
  Eigen::VectorXd angles = Eigen::VectorXd::Zero(model.nActuated());
  const double knee = 0.1;
  for (int i = 1; i < model.nbodies; ++i) {
    const std::string& name = model.joint_names[i];
    const auto is = [&](const char* suffix) {
      return name.size() == std::string(suffix).size() + 2 &&
             name.compare(2, std::string::npos, suffix) == 0;
    };
    double angle = 0.0;
    // Flat soles need -hip + knee - ankle = 0. Most of the knee's bend taken at the ankle leans
    // the shanks forward, which moves the CoM about 3.5 cm ahead of the ankles, near the middle
    // of the sole (heel -0.05 m, forefoot +0.13..0.15 m): every corner carries load.
    if (is("knee_flex")) angle = knee;
    if (is("ankle_flex")) angle = 0.9 * knee;
    if (is("hip_flex")) angle = 0.1 * knee;
    if (is("elbow_flex")) angle = holding ? 1.1 : 0.15;
    if (is("shoulder_flex") && holding) angle = 0.2;
    angles[model.idxV(i) - Model::kRootNv] = angle;
  }
  return angles;
}

}  // namespace vh

// The body: its URDF (a String parameter), its start pose, and what the FMU computes from it before
// a run (calculated parameters: the mass, the shoulder height, the standing pose's CoM and hands).
#include <string>

#include "fmu/variables/areas.hpp"
#include "fmu/variables/table_builder.hpp"
#include "multibody/urdf_file.hpp"

namespace vh::fmu::table {

void addBodyParameters(Builder& b) {
  Variable urdf;
  urdf.name = "model.urdf";
  urdf.type = VariableType::kString;
  urdf.causality = Causality::kParameter;
  urdf.variability = Variability::kFixed;
  urdf.string = [](F& f) -> std::string& { return f.urdf; };
  urdf.description = "Path of the body's URDF, a readable regular file of at most " +
                     std::to_string(kMaxUrdfBytes >> 20) +
                     " MiB (no FIFO or device); empty: the URDF in the FMU's resources";
  b.table.push_back(urdf);
  b.add("model.hold_pose", VariableType::kBoolean, Causality::kParameter, Variability::kFixed,
        "Start with the forearms forward, the hands in front of the pelvis at belly height (the "
        "pose that holds a box in both hands: shoulders 0.2 rad, elbows 1.1 rad flexed), in "
        "static equilibrium at t = 0; false: arms down, the paper's scenarios' start. The hand "
        "targets the master does not set follow the pose")
      .boolean = [](F& f, int) -> bool& { return f.hold_pose; };

  // Calculated parameters: the body and its standing pose.
  b.calculated(
      "model.mass", "kg", [](const OutputView& o, int) { return o.simulation.mass(); }, 0,
      "Total mass of the body");
  b.calculated(
      "model.shoulder_height", "m",
      [](const OutputView& o, int) { return o.simulation.shoulderHeight(); }, 0,
      "Height of the left shoulder joint in the standing pose (the scenarios' target height)");
  for (int i = 0; i < 3; ++i) {
    b.calculated(
        std::string("initial.com.") + kAxes[i], "m",
        [](const OutputView& o, int k) { return o.simulation.initialTargets().com[k]; }, i,
        "CoM in the standing pose at t = 0");
  }
  for (int i = 0; i < 3; ++i) {
    b.calculated(
        std::string("initial.lhand.") + kAxes[i], "m",
        [](const OutputView& o, int k) { return o.simulation.initialTargets().lhand[k]; }, i,
        "Left hand in the standing pose at t = 0");
  }
  for (int i = 0; i < 3; ++i) {
    b.calculated(
        std::string("initial.rhand.") + kAxes[i], "m",
        [](const OutputView& o, int k) { return o.simulation.initialTargets().rhand[k]; }, i,
        "Right hand in the standing pose at t = 0");
  }
}

}  // namespace vh::fmu::table

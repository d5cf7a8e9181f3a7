// The QP's solution, held over the control period: the norms of the task forces and the joint
// torques tau[1..39].
#include <string>

#include "fmu/variables/areas.hpp"
#include "fmu/variables/table_builder.hpp"

namespace vh::fmu::table {

void addQpOutputs(Builder& b) {
  b.real(
      "force.lhand.norm", "N", FT::kAllInputs,
      [](O o, int) { return o.control.lhand_wrench.head<3>().norm(); },
      "Norm of the optimal left hand task force (QP)");
  b.real(
      "force.rhand.norm", "N", FT::kAllInputs,
      [](O o, int) { return o.control.rhand_wrench.head<3>().norm(); },
      "Norm of the optimal right hand task force (QP)");
  b.real(
      "force.com.norm", "N", FT::kAllInputs, [](O o, int) { return o.control.com_force.norm(); },
      "Norm of the optimal CoM task force (QP)");
  for (int j = 0; j < kInterfaceNv - 6; ++j)
    b.real(
        "tau[" + std::to_string(j + 1) + "]", "N.m", FT::kAllInputs,
        [](O o, int k) { return o.control.tau[k]; },
        "Joint torque " + std::to_string(j + 1) + " (held over the control period, eq. 5)", j);
}

}  // namespace vh::fmu::table

// The tasks' parameters: the gains (stiffness, damping) of the CoM, hand and waist tasks, their
// QP weights, and the admissible domains the energy bound is built from. All tunable.
#include "fmu/variables/areas.hpp"
#include "fmu/variables/table_builder.hpp"

namespace vh::fmu::table {

void addTaskParameters(Builder& b) {
  b.gain(
      "com.kp", "N/m", 2e4, [](F& f, int) -> double& { return f.settings.control.com_kp; },
      "CoM task stiffness (high priority); at most 2e4: sqrt(kp / 70 kg) = 17 rad/s, well inside "
      "what a 10 ms control period tracks");
  b.gain(
      "com.kd", "N.s/m", 5e3, [](F& f, int) -> double& { return f.settings.control.com_kd; },
      "CoM task damping; at most 5e3: damping ratio 2 at the largest com.kp");
  b.gain(
      "hand.kp", "N/m", 1e4, [](F& f, int) -> double& { return f.settings.control.hand_kp; },
      "Hand task translational stiffness (low priority; ICRA 2011: 400); at most 1e4, 25 times the "
      "paper's");
  b.gain(
      "hand.kd", "N.s/m", 1e3, [](F& f, int) -> double& { return f.settings.control.hand_kd; },
      "Hand task translational damping (ICRA 2011: 40); at most 1e3");
  b.gain(
      "hand.kp_rot", "N.m/rad", 100,
      [](F& f, int) -> double& { return f.settings.control.hand_kp_rot; },
      "Hand task rotational stiffness (ICRA 2011: 2); at most 100, 50 times the paper's");
  b.gain(
      "hand.kd_rot", "N.m.s/rad", 10,
      [](F& f, int) -> double& { return f.settings.control.hand_kd_rot; },
      "Hand task rotational damping (ICRA 2011: 0.1); at most 10");
  b.gain(
      "waist.kp", "N.m/rad", 2e3, [](F& f, int) -> double& { return f.settings.control.waist_kp; },
      "Waist (pelvis orientation) task stiffness; at most 2e3: about 40 rad/s on the trunk, inside "
      "what the control period tracks");
  b.gain(
      "waist.kd", "N.m.s/rad", 200,
      [](F& f, int) -> double& { return f.settings.control.waist_kd; },
      "Waist task damping; at most 200");
  b.weight(
      "weight.com", 1, 1e6, [](F& f, int) -> double& { return f.settings.control.weight_com; },
      "QP weight of the CoM task (ICRA 2011: 1e4); the range spans the paper's value by decades "
      "and keeps the QP's conditioning workable");
  b.weight(
      "weight.hand", 0.1, 1e5, [](F& f, int) -> double& { return f.settings.control.weight_hand; },
      "QP weight of each hand task (ICRA 2011: 2000); the range spans the paper's value by decades "
      "and keeps the QP's conditioning workable");
  b.weight(
      "weight.waist", 0.1, 1e5,
      [](F& f, int) -> double& { return f.settings.control.weight_waist; },
      "QP weight of the waist task (ICRA 2011: 1000); the range spans the paper's value by decades "
      "and keeps the QP's conditioning workable");
  b.weight(
      "weight.contact", 1e-3, 1e3,
      [](F& f, int) -> double& { return f.settings.control.weight_contact; },
      "QP weight of the contact forces (ICRA 2011: 1); the range spans the paper's value by "
      "decades and keeps the QP's conditioning workable");
  b.weight(
      "weight.gravity", 100, 1e7,
      [](F& f, int) -> double& { return f.settings.control.weight_gravity; },
      "QP weight of the root's gravity term (ICRA 2011: 1e5); the range spans the paper's value by "
      "decades and keeps the QP's conditioning workable");
  b.parameter(
      "domain.radius", Variability::kTunable, "m", 0.005, false, 0.5,
      [](F& f, int) -> double& { return f.settings.control.domain_radius; },
      "Radius of the CoM's admissible sphere around its target (motion constraint); 5 mm to 0.5 m, "
      "beyond which the CoM would leave the feet behind");
  b.parameter(
      "domain.waist_angle", Variability::kTunable, "rad", 0.001, false, 1.5,
      [](F& f, int) -> double& { return f.settings.control.waist_domain_angle; },
      "Admissible angle of the waist (pelvis orientation) from upright, when the waist is on a "
      "level above others: U_waist^max = 1/2 waist.kp angle^2 bounds the levels below "
      "(docs/energy_bound.md)");
}

}  // namespace vh::fmu::table

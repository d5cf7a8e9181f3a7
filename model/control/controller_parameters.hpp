// Parameters of the energy-based two-level prioritized controller (Liu et al., ROBIO 2011).
// Published defaults from the ICRA 2011 companion paper; the unpublished ones are ours, with
// the reason next to each.
#pragma once

#include "control/priority_levels.hpp"
#include "solver/qp_problem.hpp"

namespace vh {

struct ControllerParameters {
  double period = 0.01;  // s, ROBIO 2011

  // CoM task (high priority), 3-D force. Ours: 1000 N/m puts the CoM's own mode at
  // sqrt(k / m) = 3.8 rad/s for 70 kg, slow against the 10 ms period; 500 N s/m is close to
  // critical damping (2 sqrt(k m) = 529).
  double com_kp = 1000.0;  // N/m
  double com_kd = 500.0;   // N s/m
  // Hand tasks (low priority), 6-D wrench: ICRA 2011.
  double hand_kp = 400.0;    // N/m
  double hand_kd = 40.0;     // N s/m
  double hand_kp_rot = 2.0;  // N m/rad
  double hand_kd_rot = 0.1;  // N m s/rad
  // Waist (pelvis orientation) task, ICRA 2011 weight 1000. Gains ours: they hold the trunk
  // upright against the hands' pull (100 N m/rad: 0.1 rad for 10 N m) and damp it about
  // critically for the trunk's ~10 kg m^2 (2 sqrt(100 x 10) = 63).
  double waist_kp = 100.0;  // N m/rad
  double waist_kd = 10.0;   // N m s/rad
  // Joint posture spring and damper (a weak task added to the torques): each joint gets this
  // natural frequency, critically damped, with the inertia it sees (postureGainsFromInertia).
  // Its spring potential is shrunk with the hands (it belongs to the low-priority set).
  double posture_frequency = 4.0;  // rad/s

  // QP weights (eq. 2): ICRA 2011.
  double weight_com = 1e4;
  double weight_hand = 2000.0;
  double weight_waist = 1000.0;
  double weight_contact = 1.0;
  double weight_gravity = 1e5;

  // Motion constraint (eq. 13-17): admissible sphere around the CoM target. Ours: 5 cm
  // (DESIGN.md says to start there).
  double domain_radius = 0.05;  // m
  bool constraint_enabled = true;
  // Priority levels of the bounded tasks (docs/energy_bound.md), fixed when a controller is
  // built; the paper's by default: CoM on 1, hands' positions and the posture on 2.
  TaskLevels task_levels = paperTaskLevels();
  // Admissible domain of the waist (pelvis orientation) task when it is on a level above
  // others: its angle from upright stays below this. Ours: 0.05 rad (2.9 deg); with the
  // paper's levels (the waist unbounded) the trunk turns 0.017 rad in S1 and 0.078 rad in S2.
  double waist_domain_angle = 0.05;  // rad

  // Contacts in the QP (eq. 2c): linearized friction cone with 4 faces, each face's normal
  // component at least `contact_margin` (ours: 5 N, as DESIGN.md), and mu as the plant's.
  double friction = 1.0;
  double contact_margin = 5.0;  // N
  // Once the VH has fallen (the plant's balance monitor), stop balancing and reaching: only the
  // posture task's joint damping acts, and the body comes to rest where it lies. Ours: the
  // paper's controller assumes feet on the ground; on a body lying on its back it drives the
  // joints at their effort limits with no end.
  bool relax_when_fallen = true;
  // Take a partner's interaction wrenches, held over the coming step, as known external wrenches:
  // they enter the root equilibrium (eq. 2b) and the torques (eq. 5), so that a held load is
  // compensated in the period it arrives and not only through the tasks' errors. Off by default:
  // the paper's controller knows no partner.
  bool interaction_feedforward = false;
  // Task wrench bounds (eq. 2d), wide by default: forces in N, moments in N m.
  double wrench_force_bound = 2000.0;
  double wrench_moment_bound = 500.0;

  // The engine of the QP (solver/least_distance_qp.hpp), fixed when a controller is built: DAQP's
  // dual active set (hot-started from the last period's working set) or NLopt's SLSQP. Both give
  // quadprog's solutions to 3e-16 relative on the recorded S1-S3 QPs
  // (tests/python/test_qp_oracle.py); DAQP is ~25 times faster (vh_qp_benchmark).
  QpEngine qp_engine = QpEngine::kActiveSet;
};

// Every tunable field, for snapshots (Archive: SnapshotWriter or SnapshotReader); the period,
// the posture frequency, the task levels and the QP engine are fixed when a controller is built.
template <class Archive, class Parameters>
void visitControllerParameters(Archive& a, Parameters& p) {
  a("params.com_kp", p.com_kp);
  a("params.com_kd", p.com_kd);
  a("params.hand_kp", p.hand_kp);
  a("params.hand_kd", p.hand_kd);
  a("params.hand_kp_rot", p.hand_kp_rot);
  a("params.hand_kd_rot", p.hand_kd_rot);
  a("params.waist_kp", p.waist_kp);
  a("params.waist_kd", p.waist_kd);
  a("params.weight_com", p.weight_com);
  a("params.weight_hand", p.weight_hand);
  a("params.weight_waist", p.weight_waist);
  a("params.weight_contact", p.weight_contact);
  a("params.weight_gravity", p.weight_gravity);
  a("params.domain_radius", p.domain_radius);
  a("params.waist_domain_angle", p.waist_domain_angle);
  a("params.constraint_enabled", p.constraint_enabled);
  a("params.relax_when_fallen", p.relax_when_fallen);
  a("params.interaction_feedforward", p.interaction_feedforward);
  a("params.friction", p.friction);
  a("params.contact_margin", p.contact_margin);
  a("params.wrench_force_bound", p.wrench_force_bound);
  a("params.wrench_moment_bound", p.wrench_moment_bound);
}

}  // namespace vh

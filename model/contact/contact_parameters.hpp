// Parameters of the compliant foot-ground contact (one set for all 8 sole corners).
#pragma once

namespace vh {

struct ContactParameters {
  // Hunt-Crossley normal force f_n = k d^1.5 (1 + 1.5 c d_dot) (OpenSim's form). Stiffness from
  // OpenSim's DynamicJumperModel (E = 1e8 N/m^2, 1 cm spheres: k ~ 4.7e6 N/m^1.5, about 0.6 mm
  // at a standing corner's 86 N); damping c = 2 s/m from OpenSim's 2D gait example rather than
  // the jumper's 0.5 s/m, which leaves the foot's roll on its corners (~120 Hz) at a damping
  // ratio of ~0.2 instead of ~0.6 (it did not change CVODE's step count measurably).
  double stiffness = 4.7e6;  // N/m^1.5
  double damping = 2.0;      // s/m
  // Coulomb friction, mu = 1.0 as in the ICRA 2011 companion paper.
  double friction = 1.0;
  // Tangential (bristle) spring and damper per corner, ours: 0.1 mm of elastic deflection
  // under a 20 N tangential load, and a damping that makes the foot's tangential mode
  // overdamped (foot ~1 kg: 2 sqrt(k m) ~ 900 N s/m).
  double tangential_stiffness = 2.0e5;  // N/m
  double tangential_damping = 1.0e3;    // N s/m
  // Elasto-plastic bristle (Dupont et al. 2002): below this fraction of the Coulomb limit the
  // anchor does not move at all (true stiction, no creep); between it and the limit the
  // anchor starts to follow the motion smoothly.
  double breakaway_fraction = 0.7;
  // Time constant with which a bristle stretched past the Coulomb limit (the normal force
  // fell) or out of contact relaxes; short against the 10 ms control period.
  double relaxation_time = 1.0e-3;  // s
  // Normal force over which the anchor's law blends from "follow the point" (in the air) to
  // the bristle (in contact): 1 N, about 1 % of a corner's standing load.
  double touchdown_force = 1.0;  // N
};

}  // namespace vh

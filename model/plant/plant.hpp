// The plant: the virtual human on flat ground, with compliant sole contacts and joint stops.
// Its state is y = [q, v, bristle anchors, work integrals] (plant_state.hpp); the joint torques
// are inputs held constant between control instants.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "contact/ground_contact.hpp"
#include "dynamics/aba.hpp"
#include "multibody/data.hpp"
#include "multibody/model.hpp"
#include "plant/interaction.hpp"
#include "plant/plant_parameters.hpp"
#include "plant/plant_state.hpp"

namespace vh {

// A point of the body that the ground can push: a sole corner (a frame of a foot, radius 0) or
// the lowest point of one of the body's collision spheres.
struct ContactPoint {
  std::string name;
  int body = 0;
  Vector3 center = Vector3::Zero();  // in the body frame: the corner, or the sphere's centre
  double radius = 0.0;               // 0 for a sole corner
  bool sole = true;
  // The columns of v that can move it: its body's and the body's ancestors', which come first
  // (depth-first order), so its Jacobian is zero from column `support` on.
  int support = 0;
};

struct Plant {
  Plant(Model body, const PlantParameters& parameters);  // the body's gravity becomes the plant's
  Model model;
  PlantParameters params;
  ContactParameters body_contact;  // bodyContactLaw(params)
  // The sole corners (lfoot_c1..c4, rfoot_c1..c4: indices 0..7), then the collision spheres.
  std::vector<ContactPoint> contacts;
  std::vector<int> contact_bodies;  // the bodies that carry a contact point, each once
  // The bodies external forces reach in the right-hand side (contacts, interaction wrenches,
  // the root), each once: the ones whose force the right-hand side clears.
  std::vector<int> loaded_bodies;
  StateLayout layout;
  std::array<int, kSoleContactCount> contact_frames;  // the sole corners' frames
  std::array<int, 2> foot_bodies;                     // left, right
  std::array<int, 2> hand_frames;  // "lhand", "rhand": where the interaction wrenches act

  int contactCount() const { return static_cast<int>(contacts.size()); }
  const ContactParameters& contactLaw(int contact) const {
    return contacts[contact].sole ? params.contact : body_contact;
  }
  static int footOfContact(int sole_contact) {
    return sole_contact < kSoleContactCount / 2 ? 0 : 1;
  }
};

// What the plant takes from outside, held over a control period.
struct PlantInputs {
  explicit PlantInputs(const Plant& plant)
      : tau(Eigen::VectorXd::Zero(plant.model.nActuated())),
        servo_reference(Eigen::VectorXd::Zero(plant.model.nActuated())),
        servo_stiffness(Eigen::VectorXd::Zero(plant.model.nActuated())),
        servo_damping(Eigen::VectorXd::Zero(plant.model.nActuated())) {}
  Eigen::VectorXd tau;  // joint torques (nv - 6)
  // A joint servo that runs inside the plant, i.e. far faster than the control period (a robot's
  // kHz joint loop, or muscles' intrinsic stiffness): servo_stiffness (servo_reference - theta)
  // - servo_damping theta_dot is added to tau. Zero gains (the default) switch it off.
  Eigen::VectorXd servo_reference, servo_stiffness, servo_damping;
  // A partner's wrenches (world axes), applied at every right-hand side evaluation.
  InteractionWrenches interaction;
};

// Workspace of the plant's functions; every buffer sized once.
struct PlantData {
  explicit PlantData(const Plant& plant);
  Data dyn;
  Eigen::VectorXd q_unit;                 // q with the quaternion normalized
  Eigen::VectorXd generalized_force;      // nv: joint torques + stops + contacts + push
  Eigen::VectorXd stop_torque;            // nv - 6
  Eigen::VectorXd actuator_torque;        // nv - 6: tau + servo
  std::vector<ContactPointState> points;  // per contact point
  std::vector<ContactResponse> contacts;
  std::vector<Vector3> local_points;  // each contact's point in its body's frame
  BodyForces body_forces;  // external forces of the right-hand side (contacts, interaction)
};

// y' = f(y) with the inputs held. Returns 0, or 1 (recoverable) if the result is not finite.
int plantDerivative(const Plant& plant, PlantData& data, const PlantInputs& inputs,
                    const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> ydot);

// Its approximate Jacobian: plant_jacobian.hpp; CVODE's Newton systems: plant_newton.hpp.

// Contact points and forces at state y (data.points, data.contacts, data.local_points); also
// forward kinematics with velocities in data.dyn (not the joint Jacobians). A sphere's contact
// point is its lowest point; one above the ground gets no force and its anchor follows it.
void evaluateContacts(const Plant& plant, PlantData& data,
                      const Eigen::Ref<const Eigen::VectorXd>& y);

// The joint stops' damping beyond a joint's velocity limit (N m s/rad): overspeed_damping times
// its effort over its velocity limit, the slope of the actuators' torque-velocity limit.
double overspeedDamping(const Plant& plant, int joint);

// The deepest any contact point is below the ground in data (after evaluateContacts); 0 if none.
double deepestContact(const Plant& plant, const PlantData& data);

struct PlantEnergies {
  double kinetic = 0.0;
  double potential = 0.0;  // gravity, zero at CoM height 0
  std::array<double, kWorkTermCount> work{};
  double total() const { return kinetic + potential; }
  double externalWork() const { return work[0] + work[1] + work[2] + work[3]; }
  double portWork() const { return work[kExternalWork]; }
};
PlantEnergies plantEnergies(const Plant& plant, PlantData& data,
                            const Eigen::Ref<const Eigen::VectorXd>& y);

// The state at rest in static equilibrium for the given joint angles: the root's height, roll and
// pitch solved so that the compliant contacts carry the weight with the centre of pressure under
// the CoM; anchors at the corners, work zero. Root x, y and yaw as given. Throws ModelError if
// the posture has no such equilibrium (for example, the feet are not flat).
Eigen::VectorXd standingState(const Plant& plant, PlantData& data,
                              const Eigen::VectorXd& joint_angles, double x = 0.0, double y = 0.0);

// The sole corners' forces, world, of the ground on the body.
using ContactForces = std::array<Eigen::Vector3d, kSoleContactCount>;

// Gravity compensation at the configuration of y with given contact forces:
// tau = g_act(q) - (J_c(q)^T f_c)_act (DESIGN.md, "Static check").
void gravityCompensationTorques(const Plant& plant, PlantData& data,
                                const Eigen::Ref<const Eigen::VectorXd>& y,
                                const ContactForces& forces, Eigen::Ref<Eigen::VectorXd> tau);

// The same with the contact forces of state y itself: the torques that hold a state at rest.
void staticHoldingTorques(const Plant& plant, PlantData& data,
                          const Eigen::Ref<const Eigen::VectorXd>& y,
                          Eigen::Ref<Eigen::VectorXd> tau);
// The contact forces at state y (evaluates the contacts).
ContactForces contactForces(const Plant& plant, PlantData& data,
                            const Eigen::Ref<const Eigen::VectorXd>& y);

}  // namespace vh

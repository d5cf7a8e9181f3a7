#include "plant/plant.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "dynamics/aba.hpp"
#include "dynamics/center_of_mass.hpp"
#include "dynamics/crba.hpp"
#include "dynamics/energy.hpp"
#include "dynamics/jacobians.hpp"
#include "dynamics/rnea.hpp"
#include "multibody/model_error.hpp"
#include "plant/configuration_rate.hpp"

namespace vh {
namespace {

const char* const kContactFrameNames[kSoleContactCount] = {
    "lfoot_c1", "lfoot_c2", "lfoot_c3", "lfoot_c4", "rfoot_c1", "rfoot_c2", "rfoot_c3", "rfoot_c4"};

Model withGravity(Model body, const Eigen::Vector3d& gravity) {
  body.gravity = gravity;
  return body;
}

// Adds the sole corners' forces, as generalized forces J_c^T f_c, to `out` (nv). Needs the
// joint Jacobians (computeJointJacobians) at the contacts' configuration.
void addContactForces(const Plant& plant, const PlantData& data, Eigen::Ref<Eigen::VectorXd> out) {
  const Model& model = plant.model;
  for (int foot = 0; foot < 2; ++foot) {
    Vector6 wrench = Vector6::Zero();  // world, about the origin
    for (int j = foot * 4; j < foot * 4 + 4; ++j) {
      const Eigen::Vector3d& f = data.contacts[j].force;
      wrench.head<3>() += f;
      wrench.tail<3>() += data.points[j].position.cross(f);
    }
    for (int i = plant.foot_bodies[foot]; i >= 0; i = model.parent[i]) {
      const int first = model.idxV(i);
      out.segment(first, model.nvOf(i)).noalias() +=
          data.dyn.oJ.middleCols(first, model.nvOf(i)).transpose() * wrench;
    }
  }
}

// The actuators' torque-velocity limit (Hill's force-velocity relation, linearised, as a DC
// motor's): a torque that drives the motion reaches at most effort (1 - |rate| / velocity
// limit), none beyond the velocity limit; one that brakes it up to the effort.
void limitActuatorTorques(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& rates,
                          Eigen::Ref<Eigen::VectorXd> tau) {
  for (int j = 0; j < model.nActuated(); ++j) {
    const double effort = model.effort_limit[j];
    const double driving =
        tau[j] * rates[j] > 0.0
            ? effort * std::max(0.0, 1.0 - std::abs(rates[j]) / model.velocity_limit[j])
            : effort;
    tau[j] = std::clamp(tau[j], -driving, driving);
  }
}

}  // namespace

double overspeedDamping(const Plant& plant, int joint) {
  return plant.params.stops.overspeed_damping * plant.model.effort_limit[joint] /
         plant.model.velocity_limit[joint];
}

namespace {

void computeStopTorques(const Plant& plant, PlantData& data,
                        const Eigen::Ref<const Eigen::VectorXd>& v) {
  const Model& model = plant.model;
  const JointStopParameters& p = plant.params.stops;
  for (int j = 0; j < model.nActuated(); ++j) {
    const double angle = data.q_unit[Model::kRootNq + j];
    const double rate = v[Model::kRootNv + j];
    double torque = 0.0;
    if (angle > model.upper_limit[j]) {
      const double depth = angle - model.upper_limit[j];
      torque = std::min(
          0.0, -p.stiffness * depth - p.damping * std::min(1.0, depth / p.damping_depth) * rate);
    } else if (angle < model.lower_limit[j]) {
      const double depth = model.lower_limit[j] - angle;
      torque = std::max(
          0.0, p.stiffness * depth - p.damping * std::min(1.0, depth / p.damping_depth) * rate);
    }
    // Beyond the velocity limit a viscous stop (JointStopParameters::overspeed_damping).
    const double overspeed = std::abs(rate) - model.velocity_limit[j];
    if (overspeed > 0.0) torque -= std::copysign(overspeedDamping(plant, j) * overspeed, rate);
    data.stop_torque[j] = torque;
  }
}

}  // namespace

namespace {

// The columns of v that move a point of `body` (see ContactPoint::support).
int supportOf(const Model& model, int body) {
  const int support = model.idxV(body) + model.nvOf(body);
  for (int i = body; i >= 0; i = model.parent[i])
    if (model.idxV(i) + model.nvOf(i) > support)
      throw ModelError("model '" + model.source + "': joints not in depth-first order");
  return support;
}

std::vector<ContactPoint> contactPoints(const Model& model) {
  std::vector<ContactPoint> points;
  for (const char* name : kContactFrameNames) {
    const Frame& frame = model.frames[model.frameId(name)];
    points.push_back(
        {name, frame.body, frame.placement.p, 0.0, true, supportOf(model, frame.body)});
  }
  for (const CollisionSphere& sphere : model.collision_spheres)
    points.push_back({sphere.name, sphere.body, sphere.center, sphere.radius, false,
                      supportOf(model, sphere.body)});
  return points;
}

// Every joint must move some inertia: a revolute joint whose links beyond it carry no mass about
// its axis (a leaf link without <inertial>, or one urdfdom read without it) makes the joint-space
// inertia singular, and the dynamics would be NaN. Checked at the neutral configuration, where
// the diagonal of M is the subtree's inertia about each joint's axis.
void checkEveryJointMovesInertia(const Model& model) {
  Data data(model);
  const Eigen::MatrixXd& M = crba(model, data, model.neutralConfiguration());
  const double scale = M.diagonal().maxCoeff();
  for (int i = Model::kRootNv; i < model.nv; ++i) {
    if (!(M(i, i) > 1e-12 * scale)) {
      const int body = i - Model::kRootNv + 1;
      throw ModelError("model '" + model.source + "': joint '" + model.joint_names[body] +
                       "' moves no inertia (link '" + model.body_names[body] +
                       "' and the links beyond it carry no mass about its axis): the dynamics "
                       "would be singular");
    }
  }
  if (Eigen::LLT<Eigen::MatrixXd>(M).info() != Eigen::Success)
    throw ModelError("model '" + model.source +
                     "': the joint-space inertia is not positive definite at the neutral pose");
}

}  // namespace

Plant::Plant(Model body, const PlantParameters& parameters)
    : model(withGravity(std::move(body), parameters.gravity)),
      params(parameters),
      body_contact(bodyContactLaw(parameters)),
      contacts(contactPoints(model)),
      layout(model, contactCount()) {
  checkEveryJointMovesInertia(model);
  for (const ContactPoint& c : contacts)
    if (std::find(contact_bodies.begin(), contact_bodies.end(), c.body) == contact_bodies.end())
      contact_bodies.push_back(c.body);
  for (int j = 0; j < kSoleContactCount; ++j)
    contact_frames[j] = model.frameId(kContactFrameNames[j]);
  foot_bodies = {contacts[0].body, contacts[4].body};
  hand_frames = {model.frameId("lhand"), model.frameId("rhand")};
  loaded_bodies = contact_bodies;
  for (int body : {0, model.frames[hand_frames[0]].body, model.frames[hand_frames[1]].body})
    if (std::find(loaded_bodies.begin(), loaded_bodies.end(), body) == loaded_bodies.end())
      loaded_bodies.push_back(body);
  for (int j = 0; j < kSoleContactCount; ++j) {
    if (contacts[j].body != foot_bodies[footOfContact(j)])
      throw ModelError("model '" + model.source +
                       "': the corners of one foot must be on one body (" + kContactFrameNames[j] +
                       ")");
  }
}

PlantData::PlantData(const Plant& plant)
    : dyn(plant.model),
      q_unit(Eigen::VectorXd::Zero(plant.model.nq)),
      generalized_force(Eigen::VectorXd::Zero(plant.model.nv)),
      stop_torque(Eigen::VectorXd::Zero(plant.model.nActuated())),
      actuator_torque(Eigen::VectorXd::Zero(plant.model.nActuated())),
      points(plant.contactCount()),
      contacts(plant.contactCount()),
      local_points(plant.contactCount(), Vector3::Zero()),
      body_forces(plant.model.nbodies, Vector6::Zero()) {}

void evaluateContacts(const Plant& plant, PlantData& data,
                      const Eigen::Ref<const Eigen::VectorXd>& y) {
  const Model& model = plant.model;
  const StateLayout& s = plant.layout;
  data.q_unit = y.segment(s.q, s.nq);
  data.q_unit.segment<4>(3).normalize();
  forwardKinematics(model, data.dyn, data.q_unit, y.segment(s.v, s.nv));
  for (int j = 0; j < plant.contactCount(); ++j) {
    const ContactPoint& contact = plant.contacts[j];
    ContactPointState& point = data.points[j];
    const SE3& placement = data.dyn.oMi[contact.body];
    const Vector6& body_velocity = data.dyn.v[contact.body];  // in the body's frame
    // A sphere's lowest point: its centre less the radius along the world's up, in body axes.
    Vector3& local = data.local_points[j];
    local = contact.center;
    if (contact.radius > 0.0) local.noalias() -= contact.radius * placement.R.row(2).transpose();
    point.position = placement.actPoint(local);
    point.velocity = placement.R * (body_velocity.head<3>() + body_velocity.tail<3>().cross(local));
    point.anchor = y.segment<2>(s.anchors + 2 * j);
    groundContact(plant.contactLaw(j), point, data.contacts[j]);
  }
}

namespace {

// A world wrench [F; M] at a hand frame's origin, as a force on the hand's body in its frame
// (about the body's origin); returns its power F.v + M.omega (after forwardKinematics with v).
// A zero wrench is skipped, so that a body without a partner pays nothing for the ports.
double addHandWrench(const Plant& plant, PlantData& data, InteractionHand hand,
                     const Vector6& wrench) {
  if (wrench.isZero(0.0)) return 0.0;
  const Frame& frame = plant.model.frames[plant.hand_frames[hand]];
  const SE3& placement = data.dyn.oMi[frame.body];
  const Vector6& velocity = data.dyn.v[frame.body];  // in the body's frame
  const Vector3& point = frame.placement.p;
  const Vector3 force = placement.R.transpose() * wrench.head<3>();
  const Vector3 moment = placement.R.transpose() * wrench.tail<3>();
  data.body_forces[frame.body].head<3>() += force;
  data.body_forces[frame.body].tail<3>() += point.cross(force) + moment;
  // In the body's axes, as the dot products are frame-independent.
  return force.dot(velocity.head<3>() + velocity.tail<3>().cross(point)) +
         moment.dot(velocity.tail<3>());
}

}  // namespace

int plantDerivative(const Plant& plant, PlantData& data, const PlantInputs& inputs,
                    const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> ydot) {
  const Model& model = plant.model;
  const StateLayout& s = plant.layout;
  const int n = model.nActuated();
  if (!y.allFinite()) return 1;
  const auto v = y.segment(s.v, s.nv);
  evaluateContacts(plant, data, y);
  computeStopTorques(plant, data, v);

  const auto angles = data.q_unit.tail(n);
  // The actuators saturate at the URDF's effort limits (a human's peak joint torques): what the
  // controller asks beyond them (its out-of-reach hand tasks without the motion constraint ask
  // 12 times the wrists' 20 N m) does not reach the body.
  data.actuator_torque = inputs.tau +
                         inputs.servo_stiffness.cwiseProduct(inputs.servo_reference - angles) -
                         inputs.servo_damping.cwiseProduct(v.tail(n));
  limitActuatorTorques(model, v.tail(n), data.actuator_torque);
  Eigen::VectorXd& force = data.generalized_force;
  force.head<6>().setZero();
  force.tail(n) = data.actuator_torque + data.stop_torque;
  // The contacts and the interaction wrenches as external forces on their bodies, in the
  // bodies' frames.
  for (int body : plant.loaded_bodies) data.body_forces[body].setZero();
  for (int j = 0; j < plant.contactCount(); ++j) {
    const ContactResponse& contact = data.contacts[j];
    if (contact.normal_force == 0.0 && contact.force.isZero(0.0)) continue;
    const int body = plant.contacts[j].body;
    const Eigen::Vector3d local = data.dyn.oMi[body].R.transpose() * contact.force;
    data.body_forces[body].head<3>() += local;
    data.body_forces[body].tail<3>() += data.local_points[j].cross(local);
  }
  const SE3& root = data.dyn.oMi[0];
  data.body_forces[0].head<3>() += root.R.transpose() * inputs.interaction.pelvis_force;
  const double hand_power = addHandWrench(plant, data, kLeftHand, inputs.interaction.lhand) +
                            addHandWrench(plant, data, kRightHand, inputs.interaction.rhand);

  const Eigen::VectorXd& ddq = abaAfterKinematics(model, data.dyn, v, force, data.body_forces);

  // Configuration rate: root position in world, quaternion, joint angles.
  const Eigen::Vector4d quat = y.segment<4>(s.q + 3);
  const Eigen::Vector3d root_velocity = root.R * v.head<3>();
  ydot.segment<3>(s.q) = root_velocity;
  ydot.segment<4>(s.q + 3) =
      quaternionRateMatrix(quat) * v.segment<3>(3) + quaternionCorrection(quat);
  ydot.segment(s.q + Model::kRootNq, n) = v.tail(n);
  ydot.segment(s.v, s.nv) = ddq;

  double contact_power = 0.0;
  for (int j = 0; j < plant.contactCount(); ++j) {
    ydot.segment<2>(s.anchors + 2 * j) = data.contacts[j].anchor_rate;
    contact_power += data.contacts[j].force.dot(data.points[j].velocity);
  }
  ydot[s.work + kActuatorWork] = data.actuator_torque.dot(v.tail(n));
  ydot[s.work + kContactWork] = contact_power;
  ydot[s.work + kJointStopWork] = data.stop_torque.dot(v.tail(n));
  ydot[s.work + kExternalWork] = inputs.interaction.pelvis_force.dot(root_velocity) + hand_power;
  return ydot.allFinite() ? 0 : 1;
}

double deepestContact(const Plant& plant, const PlantData& data) {
  double depth = 0.0;
  for (int j = 0; j < plant.contactCount(); ++j)
    depth = std::max(depth, -data.points[j].position.z());
  return depth;
}

PlantEnergies plantEnergies(const Plant& plant, PlantData& data,
                            const Eigen::Ref<const Eigen::VectorXd>& y) {
  const StateLayout& s = plant.layout;
  data.q_unit = y.segment(s.q, s.nq);
  data.q_unit.segment<4>(3).normalize();
  PlantEnergies e;
  e.kinetic = kineticEnergy(plant.model, data.dyn, data.q_unit, y.segment(s.v, s.nv));
  e.potential = potentialEnergy(plant.model, data.dyn, data.q_unit);
  for (int k = 0; k < kWorkTermCount; ++k) e.work[k] = y[s.work + k];
  return e;
}

namespace {

// Residual of static equilibrium at root height z, roll and pitch: total normal force minus the
// weight, and the moments of the normal forces about the CoM's vertical (x and y).
Eigen::Vector3d equilibriumResidual(const Plant& plant, PlantData& data, Eigen::VectorXd& y,
                                    const Eigen::Vector3d& u) {
  const StateLayout& s = plant.layout;
  const Eigen::Quaterniond quat(Eigen::AngleAxisd(u[1], Eigen::Vector3d::UnitX()) *
                                Eigen::AngleAxisd(u[2], Eigen::Vector3d::UnitY()));
  y[s.q + 2] = u[0];
  y.segment<4>(s.q + 3) = quat.coeffs();
  y.segment(s.anchors, 2 * s.contacts).setZero();
  evaluateContacts(plant, data, y);
  const Vector3 com = centerOfMass(plant.model, data.dyn, data.q_unit);
  const double weight = plant.model.total_mass * plant.params.gravity.norm();
  Eigen::Vector3d r(-weight, 0.0, 0.0);
  for (int j = 0; j < kSoleContactCount; ++j) {
    const double f = staticNormalForce(plant.params.contact, -data.points[j].position.z());
    r[0] += f;
    r[1] += (data.points[j].position.y() - com.y()) * f;
    r[2] += (data.points[j].position.x() - com.x()) * f;
  }
  return r / weight;
}

}  // namespace

Eigen::VectorXd standingState(const Plant& plant, PlantData& data,
                              const Eigen::VectorXd& joint_angles, double x, double y_position) {
  const Model& model = plant.model;
  const StateLayout& s = plant.layout;
  if (joint_angles.size() != model.nActuated())
    throw ModelError("standingState: " + std::to_string(joint_angles.size()) +
                     " joint angles for " + std::to_string(model.nActuated()) + " joints");
  if (!(plant.params.gravity.norm() > 0.0))
    throw ModelError("standingState: no gravity, no standing");
  Eigen::VectorXd y = Eigen::VectorXd::Zero(s.size);
  y.segment(s.q, model.nq) = model.neutralConfiguration();
  y[s.q] = x;
  y[s.q + 1] = y_position;
  y.segment(s.q + Model::kRootNq, model.nActuated()) = joint_angles;

  // Start with the lowest corner at the penetration that would carry an eighth of the weight.
  y[s.q + 2] = 0.0;
  evaluateContacts(plant, data, y);
  double lowest = data.points[0].position.z();
  for (int j = 0; j < kSoleContactCount; ++j)
    lowest = std::min(lowest, data.points[j].position.z());
  const double weight = model.total_mass * plant.params.gravity.norm();
  Eigen::Vector3d u(-lowest - staticPenetration(plant.params.contact, weight / kSoleContactCount),
                    0.0, 0.0);

  // Newton on (height, roll, pitch) with a difference-quotient Jacobian: three unknowns, once.
  Eigen::Vector3d r = equilibriumResidual(plant, data, y, u);
  for (int iteration = 0; iteration < 50 && r.norm() > 1e-13; ++iteration) {
    Eigen::Matrix3d jac;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d du = Eigen::Vector3d::Zero();
      du[k] = 1e-7;
      jac.col(k) = (equilibriumResidual(plant, data, y, u + du) -
                    equilibriumResidual(plant, data, y, u - du)) /
                   2e-7;
    }
    u -= jac.fullPivLu().solve(r);
    r = equilibriumResidual(plant, data, y, u);
  }
  if (!(r.norm() <= 1e-10))
    throw ModelError(
        "standingState: no static equilibrium on flat feet for this posture (residual " +
        std::to_string(r.norm()) + " of the weight)");
  for (int foot = 0; foot < 2; ++foot) {
    double load = 0.0;
    for (int j = 4 * foot; j < 4 * foot + 4; ++j) load += data.contacts[j].normal_force;
    if (!(load > 0.0)) throw ModelError("standingState: a foot carries no load in this posture");
  }
  for (int j = kSoleContactCount; j < plant.contactCount(); ++j) {
    if (data.contacts[j].normal_force > 0.0)
      throw ModelError("standingState: '" + plant.contacts[j].name +
                       "' touches the ground in this posture");
  }
  for (int j = 0; j < plant.contactCount(); ++j)  // every bristle unstretched
    y.segment<2>(s.anchors + 2 * j) = data.points[j].position.head<2>();
  return y;
}

ContactForces contactForces(const Plant& plant, PlantData& data,
                            const Eigen::Ref<const Eigen::VectorXd>& y) {
  evaluateContacts(plant, data, y);
  ContactForces forces;
  for (int j = 0; j < kSoleContactCount; ++j) forces[j] = data.contacts[j].force;
  return forces;
}

void gravityCompensationTorques(const Plant& plant, PlantData& data,
                                const Eigen::Ref<const Eigen::VectorXd>& y,
                                const ContactForces& forces, Eigen::Ref<Eigen::VectorXd> tau) {
  const Model& model = plant.model;
  evaluateContacts(plant, data, y);
  computeJointJacobians(model, data.dyn, data.q_unit);
  for (int j = 0; j < kSoleContactCount; ++j) data.contacts[j].force = forces[j];
  Eigen::VectorXd& force = data.generalized_force;
  force.setZero();
  addContactForces(plant, data, force);
  const Eigen::VectorXd& g = computeGeneralizedGravity(model, data.dyn, data.q_unit);
  tau = g.tail(model.nActuated()) - force.tail(model.nActuated());
}

void staticHoldingTorques(const Plant& plant, PlantData& data,
                          const Eigen::Ref<const Eigen::VectorXd>& y,
                          Eigen::Ref<Eigen::VectorXd> tau) {
  gravityCompensationTorques(plant, data, y, contactForces(plant, data, y), tau);
}

}  // namespace vh

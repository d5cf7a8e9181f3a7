#include "partners/box/box_model.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace vh::box {
namespace {

// The box frame at the start: z up, y along the hands' line projected horizontal.
Eigen::Matrix3d boxFrame(const Hands& hands) {
  Eigen::Vector3d y = hands[0].position - hands[1].position;
  y.z() = 0.0;
  if (y.norm() < 1e-9)
    y = Eigen::Vector3d::UnitY();
  else
    y.normalize();
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  Eigen::Matrix3d R;
  R.col(0) = y.cross(z);
  R.col(1) = y;
  R.col(2) = z;
  return R;
}

}  // namespace

Eigen::Vector3d rotationVector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(Eigen::Quaterniond(R).normalized());
  return aa.angle() * aa.axis();
}

Eigen::Matrix3d rotationOf(const Eigen::Vector3d& r) {
  const double angle = r.norm();
  if (angle == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, r / angle).toRotationMatrix();
}

double substepFor(const BoxParameters& p, const Hands& hands) {
  if (p.mass == 0.0) return p.max_substep;
  // The fastest modes: the box bouncing on both grips, and turning on them (the springs' lever
  // arms about the centre plus the rotational springs), against the smallest principal inertia;
  // the damping rates likewise.
  const Eigen::Vector3d& s = p.size;
  const double i_min = p.mass *
                       std::min({s.y() * s.y() + s.z() * s.z(), s.x() * s.x() + s.z() * s.z(),
                                 s.x() * s.x() + s.y() * s.y()}) /
                       12.0;
  const double arm2 = 0.25 * (hands[0].position - hands[1].position).squaredNorm();
  const double omega = std::sqrt(std::max(
      2.0 * p.stiffness / p.mass, (2.0 * p.stiffness_rot + 2.0 * p.stiffness * arm2) / i_min));
  const double rate =
      std::max(2.0 * p.damping / p.mass, (2.0 * p.damping_rot + 2.0 * p.damping * arm2) / i_min);
  // RK4 is stable up to |lambda h| ~ 2.8; a tenth of that keeps the energy error small.
  return std::min(p.max_substep, kSubstepResolution / std::max(omega, rate));
}

std::string substepProblem(const BoxParameters& p, const Hands& hands) {
  const double h = substepFor(p, hands);
  if (h >= kMinSubstep) return "";
  std::ostringstream why;
  why << "box.mass = " << p.mass << " kg with box.size = (" << p.size.x() << ", " << p.size.y()
      << ", " << p.size.z() << ") m and the grips (grip.stiffness = " << p.stiffness
      << " N/m, grip.damping = " << p.damping << " N.s/m, grip.stiffness_rot = " << p.stiffness_rot
      << " N.m/rad, grip.damping_rot = " << p.damping_rot
      << " N.m.s/rad) has modes so fast that RK4 would need substeps of " << h
      << " s, below the shortest this FMU takes (" << kMinSubstep
      << " s): a heavier or larger box, or softer grips";
  return why.str();
}

BoxSimulation::BoxSimulation(const BoxParameters& parameters) : parameters_(parameters) {
  const double m = parameters.mass;
  const Eigen::Vector3d s2 = parameters.size.cwiseProduct(parameters.size);
  inertia_body_.diagonal() << m * (s2.y() + s2.z()) / 12.0, m * (s2.x() + s2.z()) / 12.0,
      m * (s2.x() + s2.y()) / 12.0;
  for (int i = 0; i < 2; ++i) {
    handle_[i].setZero();
    rest_[i].setIdentity();
    hand_end_position_[i].setZero();
    hand_end_rotation_[i].setIdentity();
  }
}

double BoxSimulation::sag() const {
  return parameters_.mass * parameters_.gravity / (2.0 * parameters_.stiffness);
}

void BoxSimulation::initialize(const Hands& hands) {
  const Eigen::Matrix3d R = boxFrame(hands);
  const Eigen::Vector3d mid = 0.5 * (hands[0].position + hands[1].position);
  time_ = 0.0;
  position_ = mid - sag() * Eigen::Vector3d::UnitZ();
  orientation_ = Eigen::Quaterniond(R);
  velocity_ = 0.5 * (hands[0].velocity + hands[1].velocity);
  angular_velocity_ = 0.5 * (hands[0].angular_velocity + hands[1].angular_velocity);
  if (parameters_.mass == 0.0) {  // no box: it stays where it starts
    velocity_.setZero();
    angular_velocity_.setZero();
  }
  for (int i = 0; i < 2; ++i) {
    handle_[i] = R.transpose() * (hands[i].position - mid);
    rest_[i] = R.transpose() * rotationOf(hands[i].rotation);
    hand_end_position_[i] = hands[i].position;
    hand_end_rotation_[i] = rotationOf(hands[i].rotation);
  }
  dissipated_ = port_work_ = jump_work_ = 0.0;
  energy0_ = 0.0;
  const BoxEnergies e = energies(hands);
  energy0_ = e.kinetic + e.potential + e.spring;
}

BoxSimulation::HeldHand BoxSimulation::handAt(const HandInput& hand, double s) {
  HeldHand h;
  h.position = hand.position + s * hand.velocity;
  h.velocity = hand.velocity;
  h.angular_velocity = hand.angular_velocity;
  h.rotation = rotationOf(s * hand.angular_velocity) * rotationOf(hand.rotation);
  return h;
}

Wrench BoxSimulation::gripOnBox(int i, const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
                                const Eigen::Vector3d& v, const Eigen::Vector3d& w,
                                const HeldHand& hand, double* dissipation) const {
  const BoxParameters& k = parameters_;
  const Eigen::Vector3d r = R * handle_[i];
  const Eigen::Vector3d stretch_rate = hand.velocity - (v + w.cross(r));
  const Eigen::Vector3d twist_rate = hand.angular_velocity - w;
  const Eigen::Vector3d e = rotationVector(hand.rotation * rest_[i].transpose() * R.transpose());
  Wrench on_box;
  on_box.force = k.stiffness * (hand.position - (p + r)) + k.damping * stretch_rate;
  on_box.moment = k.stiffness_rot * e + k.damping_rot * twist_rate;
  if (dissipation)
    *dissipation =
        k.damping * stretch_rate.squaredNorm() + k.damping_rot * twist_rate.squaredNorm();
  return on_box;
}

BoxSimulation::State BoxSimulation::pack() const {
  State x;
  x << position_, orientation_.coeffs(), velocity_, angular_velocity_, dissipated_, port_work_;
  return x;
}

void BoxSimulation::unpack(const State& x) {
  position_ = x.segment<3>(0);
  orientation_.coeffs() = x.segment<4>(3);
  orientation_.normalize();
  velocity_ = x.segment<3>(7);
  angular_velocity_ = x.segment<3>(10);
  dissipated_ = x(13);
  port_work_ = x(14);
}

BoxSimulation::State BoxSimulation::derivative(const State& x,
                                               const std::array<HeldHand, 2>& hands) const {
  const Eigen::Vector3d p = x.segment<3>(0);
  Eigen::Quaterniond q;
  q.coeffs() = x.segment<4>(3);
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  const Eigen::Vector3d v = x.segment<3>(7);
  const Eigen::Vector3d w = x.segment<3>(10);
  Eigen::Vector3d force = -parameters_.mass * parameters_.gravity * Eigen::Vector3d::UnitZ();
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  double dissipation = 0.0, power = 0.0;
  for (int i = 0; i < 2; ++i) {
    double d = 0.0;
    const Wrench g = gripOnBox(i, p, R, v, w, hands[i], &d);
    force += g.force;
    torque += (R * handle_[i]).cross(g.force) + g.moment;
    dissipation += d;
    power += g.force.dot(hands[i].velocity) + g.moment.dot(hands[i].angular_velocity);
  }
  const Eigen::Matrix3d inertia = R * inertia_body_ * R.transpose();
  State dx;
  dx.segment<3>(0) = v;
  // q' = ½ (w, 0) ⊗ q for a world angular velocity.
  const Eigen::Quaterniond wq(0.0, w.x(), w.y(), w.z());
  dx.segment<4>(3) = 0.5 * (wq * q).coeffs();
  dx.segment<3>(7) = force / parameters_.mass;
  dx.segment<3>(10) = inertia.ldlt().solve(torque - w.cross(inertia * w));
  dx(13) = dissipation;
  dx(14) = power;
  return dx;
}

void BoxSimulation::advance(double dt, const Hands& hands) {
  // The hands as the master set them now: a jump from where the last step left them changes the
  // spring energy, and that is work the inputs did.
  std::array<Eigen::Vector3d, 2> now_p;
  std::array<Eigen::Matrix3d, 2> now_R;
  for (int i = 0; i < 2; ++i) {
    now_p[i] = hands[i].position;
    now_R[i] = rotationOf(hands[i].rotation);
  }
  if (parameters_.mass > 0.0) {
    const Eigen::Matrix3d R = rotation();
    jump_work_ += springEnergy(position_, R, now_p, now_R) -
                  springEnergy(position_, R, hand_end_position_, hand_end_rotation_);
    const double longest = std::max(kMinSubstep, substepFor(parameters_, hands));
    const int n = std::max(1, static_cast<int>(std::ceil(dt / longest - 1e-9)));
    const double h = dt / n;
    State x = pack();
    for (int k = 0; k < n; ++k) {
      const double s = k * h;
      const std::array<HeldHand, 2> h0 = {handAt(hands[0], s), handAt(hands[1], s)};
      const std::array<HeldHand, 2> hm = {handAt(hands[0], s + 0.5 * h),
                                          handAt(hands[1], s + 0.5 * h)};
      const std::array<HeldHand, 2> h1 = {handAt(hands[0], s + h), handAt(hands[1], s + h)};
      const State k1 = derivative(x, h0);
      const State k2 = derivative(x + 0.5 * h * k1, hm);
      const State k3 = derivative(x + 0.5 * h * k2, hm);
      const State k4 = derivative(x + h * k3, h1);
      x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      x.segment<4>(3).normalize();
    }
    unpack(x);
  }
  for (int i = 0; i < 2; ++i) {
    const HeldHand end = handAt(hands[i], dt);
    hand_end_position_[i] = end.position;
    hand_end_rotation_[i] = end.rotation;
  }
  time_ += dt;
}

double BoxSimulation::springEnergy(const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
                                   const std::array<Eigen::Vector3d, 2>& hand_p,
                                   const std::array<Eigen::Matrix3d, 2>& hand_R) const {
  double s = 0.0;
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d stretch = hand_p[i] - (p + R * handle_[i]);
    const Eigen::Vector3d e = rotationVector(hand_R[i] * rest_[i].transpose() * R.transpose());
    s += 0.5 * parameters_.stiffness * stretch.squaredNorm() +
         0.5 * parameters_.stiffness_rot * e.squaredNorm();
  }
  return s;
}

double BoxSimulation::kineticEnergy() const {
  const Eigen::Matrix3d R = rotation();
  return 0.5 * parameters_.mass * velocity_.squaredNorm() +
         0.5 * angular_velocity_.dot(R * inertia_body_ * R.transpose() * angular_velocity_);
}

Wrench BoxSimulation::wrenchOnHand(int i, const Hands& hands) const {
  Wrench on_hand;
  if (parameters_.mass == 0.0) return on_hand;  // no box: exactly nothing
  const Wrench on_box = gripOnBox(i, position_, rotation(), velocity_, angular_velocity_,
                                  handAt(hands[i], 0.0), nullptr);
  on_hand.force = -on_box.force;
  on_hand.moment = -on_box.moment;
  return on_hand;
}

BoxEnergies BoxSimulation::energies(const Hands& hands) const {
  BoxEnergies e;
  if (parameters_.mass == 0.0) return e;
  const Eigen::Matrix3d R = rotation();
  std::array<Eigen::Vector3d, 2> now_p;
  std::array<Eigen::Matrix3d, 2> now_R;
  for (int i = 0; i < 2; ++i) {
    now_p[i] = hands[i].position;
    now_R[i] = rotationOf(hands[i].rotation);
  }
  const double spring_end = springEnergy(position_, R, hand_end_position_, hand_end_rotation_);
  e.kinetic = kineticEnergy();
  e.potential = parameters_.mass * parameters_.gravity * position_.z();
  e.spring = springEnergy(position_, R, now_p, now_R);
  e.dissipated = dissipated_;
  e.port_work = port_work_;
  e.input_jump_work = jump_work_ + e.spring - spring_end;
  // (K + V + S)(t) - (K + V + S)(0) + dissipated - port work - input jump work, with the spring
  // energy of the current inputs cancelled out: it depends on no input directly.
  e.balance_error =
      e.kinetic + e.potential + spring_end - energy0_ + dissipated_ - port_work_ - jump_work_;
  return e;
}

bool BoxSimulation::finite() const {
  return position_.allFinite() && orientation_.coeffs().allFinite() && velocity_.allFinite() &&
         angular_velocity_.allFinite() && std::isfinite(dissipated_) && std::isfinite(port_work_);
}

}  // namespace vh::box

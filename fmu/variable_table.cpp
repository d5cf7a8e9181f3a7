#include "fmu/variable_table.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "fmu/model_description_parts.hpp"
#include "multibody/urdf_file.hpp"

namespace vh::fmu {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr const char* kAxes[3] = {"x", "y", "z"};

using RealRef = double& (*)(FmuValues&, int);
using Getter = double (*)(const OutputView&, int);

struct Builder {
  std::vector<Variable> table;

  // A variable of this kind, appended: the caller sets its accessor (and range).
  Variable& add(const std::string& name, VariableType type, Causality causality,
                Variability variability, const std::string& description) {
    Variable v;
    v.name = name;
    v.type = type;
    v.causality = causality;
    v.variability = variability;
    v.description = description;
    table.push_back(v);
    return table.back();
  }

  // A Real parameter, with its allowed range [min, max] (or (min, max] if min_exclusive).
  void parameter(const std::string& name, Variability variability, const char* unit, double min,
                 bool min_exclusive, double max, RealRef ref, const std::string& description) {
    Variable v;
    v.name = name;
    v.causality = Causality::kParameter;
    v.variability = variability;
    v.unit = unit;
    v.min = min;
    v.min_exclusive = min_exclusive;
    v.max = max;
    v.real = ref;
    // FMI 2.0's min is inclusive; an open bound is said in the description (and enforced).
    v.description =
        min_exclusive ? description + " (must be > " + formatNumber(min) + ")" : description;
    table.push_back(v);
  }
  // A task gain in [0, max]: 0 switches that part of the task off.
  void gain(const std::string& name, const char* unit, double max, RealRef ref,
            const std::string& what) {
    parameter(name, Variability::kTunable, unit, 0.0, false, max, ref, what);
  }
  // A QP weight: only ratios matter, and the range keeps the QP's conditioning workable.
  void weight(const std::string& name, double min, double max, RealRef ref,
              const std::string& what) {
    parameter(name, Variability::kTunable, "1", min, false, max, ref, what);
  }
  void calculated(const std::string& name, const char* unit, Getter get, int index,
                  const std::string& description) {
    Variable v;
    v.name = name;
    v.causality = Causality::kCalculatedParameter;
    v.variability = Variability::kFixed;
    v.unit = unit;
    v.output = get;
    v.index = index;
    v.description = description;
    table.push_back(v);
  }
  void input(const std::string& name, double min, double max, RealRef ref, int index,
             const std::string& description, const char* unit = "m") {
    Variable v;
    v.name = name;
    v.causality = Causality::kInput;
    v.variability = Variability::kContinuous;
    v.unit = unit;
    v.min = min;
    v.max = max;
    v.real = ref;
    v.index = index;
    v.description = description;
    table.push_back(v);
  }
  void output(const std::string& name, VariableType type, const char* unit, Feedthrough feedthrough,
              Getter get, int index, const std::string& description) {
    Variable v;
    v.name = name;
    v.type = type;
    v.causality = Causality::kOutput;
    v.variability = type == VariableType::kReal ? Variability::kContinuous : Variability::kDiscrete;
    v.unit = type == VariableType::kReal ? unit : "";
    v.feedthrough = feedthrough;
    v.output = get;
    v.index = index;
    v.description = description;
    table.push_back(v);
  }
  void real(const std::string& name, const char* unit, Feedthrough feedthrough, Getter get,
            const std::string& description, int index = 0) {
    output(name, VariableType::kReal, unit, feedthrough, get, index, description);
  }
  // name.x, name.y, name.z (or the given suffixes) of a 3-vector.
  void vector3(const std::string& name, const char* unit, Feedthrough feedthrough, Getter get,
               const std::string& description, const char* const* suffixes = kAxes) {
    for (int i = 0; i < 3; ++i)
      real(name + "." + suffixes[i], unit, feedthrough, get, description + " (" + suffixes[i] + ")",
           i);
  }
};

// What FMI 3.0's arrays hold, element by element (each element's own description says it too).
std::string arrayDescription(const std::string& array) {
  if (array == "q")
    return "Configuration (46): root position in m (1-3), root orientation quaternion x, y, z, w "
           "(4-7), joint angles in rad (8-46), depth-first URDF order";
  if (array == "v")
    return "Velocity (45): root linear velocity in m/s, root frame (1-3), root angular velocity "
           "in rad/s, root frame (4-6), joint velocities in rad/s (7-45)";
  if (array == "tau") return "Joint torques (39), held over the control period (eq. 5)";
  if (array == "contact.fn") return "Normal force at the 8 sole corners (1-4 left, 5-8 right)";
  if (array == "constraint.alpha_levels")
    return "Shrink factor alpha_k of each priority level's targets (EB-8), levels 1-5 "
           "(FMI 2.0: constraint.alpha[k])";
  if (array == "energy.theta_levels")
    return "Storage Theta_k = E + potentials of levels 1..k at their shrunk targets (EB-6), levels "
           "1-5 (FMI 2.0: energy.theta[k])";
  if (array == "energy.bound_levels")
    return "Energy B_k left below level k: U^max_k - Theta_k (EB-7), levels 1-5 (FMI 2.0: "
           "energy.bound[k])";
  throw std::logic_error("no description for the array '" + array + "'");
}

// FMI 3.0's name of the array whose elements FMI 2.0 calls "base[k]": the base, except where a
// scalar already has that name (constraint.alpha, energy.bound: the per-level arrays get
// "_levels", energy.theta too, so that the three read alike).
std::string fmi3ArrayName(const std::string& base) {
  if (base == "constraint.alpha" || base == "energy.bound" || base == "energy.theta")
    return base + "_levels";
  return base;
}

// The elements named "name[k]" form FMI 3.0's array "name": they are consecutive in the table,
// k from 1; the first holds the length and the array's description.
void markArrays(std::vector<Variable>& table) {
  for (std::size_t i = 0; i < table.size(); ++i) {
    const std::string& name = table[i].name;
    const std::size_t bracket = name.find('[');
    if (bracket == std::string::npos) continue;
    table[i].array = fmi3ArrayName(name.substr(0, bracket));
    const bool first = i == 0 || table[i - 1].array != table[i].array;
    table[i].array_length = first ? 1 : 0;
    if (first) table[i].array_description = arrayDescription(table[i].array);
    if (!first) {
      std::size_t start = i;
      while (start > 0 && table[start - 1].array == table[i].array) --start;
      ++table[start].array_length;
    }
  }
}

template <int kTask>
int& taskLevel(FmuValues& f) {
  return f.settings.control.task_levels[kTask];
}

template <int... kTasks>
void addLevelParameters(Builder& b, std::integer_sequence<int, kTasks...>) {
  const TaskLevels paper = paperTaskLevels();
  (
      [&] {
        const auto task = static_cast<BoundedTask>(kTasks);
        Variable& v = b.add(std::string("level.") + boundedTaskName(task), VariableType::kInteger,
                            Causality::kParameter, Variability::kFixed,
                            std::string("Priority level of the ") + boundedTaskName(task) +
                                " task in the energy bound: 1 highest, 0 outside the bound (acts "
                                "whole, never shrunk); the paper's is " +
                                std::to_string(paper[kTasks]) +
                                ". Level 1 must hold the CoM or the waist (docs/energy_bound.md)");
        v.min = 0;
        v.max = kMaxPriorityLevels;
        v.integer = &taskLevel<kTasks>;
      }(),
      ...);
}

void addLevelParameters(Builder& b) {
  addLevelParameters(b, std::make_integer_sequence<int, kBoundedTaskCount>());
}

std::vector<Variable> buildTable() {
  Builder b;
  using F = FmuValues;
  // Parameters. Tunable ones apply from the next control instant on.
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
  addLevelParameters(b);
  b.parameter(
      "contact.margin", Variability::kTunable, "N", 0.0, false, 50.0,
      [](F& f, int) -> double& { return f.settings.control.contact_margin; },
      "Least normal component of each friction-cone face in the QP; at most 50 N, below a corner's "
      "share of body weight (86 N)");
  b.parameter(
      "contact.mu", Variability::kFixed, "1", 0.05, false, 2.0,
      [](F& f, int) -> double& { return f.settings.plant.contact.friction; },
      "Foot-ground friction coefficient (plant and QP; ICRA 2011: 1.0); 0.05 (ice) to 2 (rubber on "
      "rough concrete)");
  b.parameter(
      "contact.stiffness", Variability::kFixed, "N/m1.5", 1e5, false, 1e8,
      [](F& f, int) -> double& { return f.settings.plant.contact.stiffness; },
      "Hunt-Crossley contact stiffness k in f = k d^1.5 (1 + 1.5 c d'); 1e5 (a soft mat: 9 mm "
      "under a corner's share of weight) to 1e8 (0.1 mm)");
  b.parameter(
      "contact.damping", Variability::kFixed, "s/m", 0.0, false, 10.0,
      [](F& f, int) -> double& { return f.settings.plant.contact.damping; },
      "Hunt-Crossley contact damping c; at most 10 s/m, beyond the softest materials' "
      "Hunt-Crossley damping");
  b.parameter(
      "contact.body.stiffness", Variability::kFixed, "N/m1.5", 1e5, false, 1e8,
      [](F& f, int) -> double& { return f.settings.plant.body_contact_stiffness; },
      "Hunt-Crossley stiffness of the body's collision spheres (trunk, limbs, head, hands) "
      "against the ground; damping and friction as the soles'; 1e5 to 1e8, as the soles'");
  b.parameter(
      "fall.duration", Variability::kFixed, "s", 0.0, false, 10.0,
      [](F& f, int) -> double& { return f.settings.plant.fall_duration; },
      "How long the pelvis must stay below its threshold, or the body other than the soles "
      "carry ground load, for a fall (status.fallen)");
  b.add("control.relax_when_fallen", VariableType::kBoolean, Causality::kParameter,
        Variability::kTunable,
        "Once fallen, stop balancing and reaching: the joints are only damped, and the body "
        "comes to rest (qp.status 3)")
      .boolean = [](F& f, int) -> bool& { return f.settings.control.relax_when_fallen; };
  b.parameter(
      "control.period", Variability::kFixed, "s", 1e-3, false, 0.05,
      [](F& f, int) -> double& { return f.settings.control.period; },
      "Control period: torques are held between control instants (ROBIO 2011: 0.01); 1 ms (a 1 kHz "
      "servo) to 50 ms (slower than human reflexes), which bounds the controller's work per "
      "simulated second");
  b.parameter(
      "posture.frequency", Variability::kFixed, "rad/s", 0.0, false, 20.0,
      [](F& f, int) -> double& { return f.settings.control.posture_frequency; },
      "Natural frequency of the weak joint posture task; at most 20 rad/s: a weak task, inside "
      "what the control period tracks");
  b.parameter(
      "solver.rtol", Variability::kFixed, "1", 1e-10, false, 1e-2,
      [](F& f, int) -> double& { return f.settings.rtol; },
      "CVODE relative tolerance (fmi2SetupExperiment's tolerance, if given, replaces it); the "
      "default keeps S1's CoM within 3e-5 m of a run at 1e-10; 1e-10 to 1e-2 (a tolerance from "
      "fmi2SetupExperiment outside it is clamped to it, with a warning)");
  b.parameter(
      "solver.atol", Variability::kFixed, "1", 1e-12, false, 1e-3,
      [](F& f, int) -> double& { return f.settings.atol; },
      "CVODE absolute tolerance of positions in m and rad (velocities: 100 times it; joint "
      "coordinates scaled by sqrt(1 kg m^2 / their inertia)); 1e-12 to 1e-3");
  {
    Variable& steps = b.add(
        "solver.max_steps", VariableType::kInteger, Causality::kParameter, Variability::kFixed,
        "CVODE steps allowed per control period (200 to 20000): a period that needs more is "
        "discarded (fmi2Discard) instead of running on, which bounds the work of any fmi2DoStep "
        "(standing needs 2-6 steps per period after the first ones, a landing over 400)");
    steps.min = 200;
    steps.max = 20000;
    steps.integer = [](F& f) -> int& { return f.settings.max_steps; };
  }
  {
    Variable& solver = b.add(
        "qp.solver", VariableType::kInteger, Causality::kParameter, Variability::kFixed,
        "QP engine of the controller: 1 = dual active set (DAQP, the default; hot-started from "
        "the last period's working set), 2 = SQP (NLopt's SLSQP; about 30 times slower)");
    solver.min = static_cast<int>(QpEngine::kActiveSet);
    solver.max = static_cast<int>(QpEngine::kSlsqp);
    solver.integer = [](F& f) -> int& { return f.qp_solver; };
  }
  {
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
  }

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

  // Inputs: targets in the world frame, held over each communication step.
  for (int i = 0; i < 3; ++i)
    b.input(
        std::string("target.com.") + kAxes[i], i < 2 ? -1.0 : 0.3, i < 2 ? 1.0 : 1.5,
        [](F& f, int k) -> double& { return f.inputs.targets.com[k]; }, i,
        "CoM target (high priority task), world frame; within 1 m of the feet horizontally, "
        "0.3 m (a deep squat) to 1.5 m high");
  for (int i = 0; i < 3; ++i)
    b.input(
        std::string("target.lhand.") + kAxes[i], i < 2 ? -3.0 : -0.5, 3.0,
        [](F& f, int k) -> double& { return f.inputs.targets.lhand[k]; }, i,
        "Left hand target (low priority task), world frame; within 3 m of the feet horizontally "
        "(the paper's out-of-reach targets are 2 m away), -0.5 to 3 m high");
  for (int i = 0; i < 3; ++i)
    b.input(
        std::string("target.rhand.") + kAxes[i], i < 2 ? -3.0 : -0.5, 3.0,
        [](F& f, int k) -> double& { return f.inputs.targets.rhand[k]; }, i,
        "Right hand target (low priority task), world frame; within 3 m of the feet "
        "horizontally, -0.5 to 3 m high");
  for (const char* hand : {"lhand", "rhand"}) {
    const bool left = hand[0] == 'l';
    for (int i = 0; i < 3; ++i)
      b.input(
          std::string("target.") + hand + ".rotation." + kAxes[i], -M_PI, M_PI,
          left ? [](F& f, int k) -> double& { return f.inputs.targets.lhand_rotation[k]; }
               : [](F& f, int k) -> double& { return f.inputs.targets.rhand_rotation[k]; },
          i,
          std::string(left ? "Left" : "Right") +
              " hand orientation target: rotation vector from the standing orientation, world "
              "frame (R^d = exp(r) R_0; 0 holds the hand as it stands); each component within "
              "+-pi",
          "rad");
  }
  b.add("constraint.enabled", VariableType::kBoolean, Causality::kInput, Variability::kDiscrete,
        "Energy-based motion constraint on the low-priority targets (eq. 13-17)")
      .boolean = [](F& f, int) -> bool& { return f.inputs.constraint_enabled; };

  // Outputs. The plant's are at the current time; the controller's are those of the period
  // that holds now (computed at its control instant).
  using O = const OutputView&;
  using FT = Feedthrough;
  b.vector3(
      "com", "m", FT::kNone, [](O o, int i) { return o.plant.com[i]; }, "Centre of mass");
  constexpr const char* kVelocity[3] = {"vx", "vy", "vz"};
  b.vector3(
      "com", "m/s", FT::kNone, [](O o, int i) { return o.plant.com_velocity[i]; },
      "Centre of mass velocity", kVelocity);
  b.real(
      "com.distance", "m", FT::kComTarget, [](O o, int) { return o.plant.com_distance; },
      "Distance of the CoM from its target");
  b.vector3(
      "lhand", "m", FT::kNone, [](O o, int i) { return o.plant.lhand[i]; }, "Left hand position");
  b.vector3(
      "rhand", "m", FT::kNone, [](O o, int i) { return o.plant.rhand[i]; }, "Right hand position");
  b.real(
      "energy.kinetic", "J", FT::kNone, [](O o, int) { return o.plant.kinetic_energy; },
      "Kinetic energy E = 1/2 v^T M v");
  b.real(
      "energy.U_com", "J", FT::kComTarget, [](O o, int) { return o.control.constraint.U_com; },
      "CoM task potential at the control instant (eq. 13)");
  b.real(
      "energy.U_hands", "J", FT::kHandTargets, [](O o, int) { return o.control.constraint.U_low; },
      "Low-priority potentials at the original targets, control instant (eq. 13)");
  b.real(
      "energy.U_hands_constrained", "J", FT::kAllInputs,
      [](O o, int) { return o.control.constraint.U_low_constrained; },
      "Low-priority potentials at the shrunk targets, control instant (eq. 17)");
  b.real(
      "energy.theta1", "J", FT::kComTarget, [](O o, int) { return o.control.constraint.theta1; },
      "Theta1 = E + U_com at the control instant (eq. 14)");
  b.real(
      "energy.bound", "J", FT::kComTarget, [](O o, int) { return o.control.constraint.bound; },
      "Bound U_com_max - Theta1 at the control instant (eq. 15)");
  b.real(
      "energy.balance_error", "J", FT::kNone, [](O o, int) { return o.plant.balance_error; },
      "(E + V)(t) - (E + V)(0) - work of actuators, contacts and stops");
  b.real(
      "constraint.alpha", "1", FT::kAllInputs, [](O o, int) { return o.control.constraint.alpha; },
      "Shrink factor of the low-priority targets (eq. 17): the smallest of constraint.alpha[k]");
  b.output(
      "constraint.active", VariableType::kBoolean, "", FT::kAllInputs,
      [](O o, int) { return o.control.constraint.active ? 1.0 : 0.0; }, 0,
      "The motion constraint shrinks the targets (alpha < 1)");
  b.real(
      "waist.angle", "rad", FT::kNone, [](O o, int) { return o.control.waist_angle; },
      "Angle of the waist (pelvis) from upright at the control instant");
  for (int k = 1; k <= kMaxPriorityLevels; ++k)
    b.real(
        "constraint.alpha[" + std::to_string(k) + "]", "1", FT::kAllInputs,
        [](O o, int l) { return o.control.constraint.level_alpha[l]; },
        "Shrink factor of priority level " + std::to_string(k) + "'s targets (EB-8)", k - 1);
  for (int k = 1; k <= kMaxPriorityLevels; ++k)
    b.real(
        "energy.theta[" + std::to_string(k) + "]", "J", FT::kAllInputs,
        [](O o, int l) { return o.control.constraint.level_theta[l]; },
        "Storage of levels 1.." + std::to_string(k) +
            ": E + their potentials at the shrunk "
            "targets (EB-6)",
        k - 1);
  for (int k = 1; k <= kMaxPriorityLevels; ++k)
    b.real(
        "energy.bound[" + std::to_string(k) + "]", "J", FT::kAllInputs,
        [](O o, int l) { return o.control.constraint.level_bound[l]; },
        "Energy left below level " + std::to_string(k) + ": U^max_k - Theta_k (EB-7)", k - 1);
  b.vector3(
      "target.lhand_constrained", "m", FT::kAllInputs,
      [](O o, int i) { return o.control.lhand_constrained[i]; },
      "Left hand target after the constraint");
  b.vector3(
      "target.rhand_constrained", "m", FT::kAllInputs,
      [](O o, int i) { return o.control.rhand_constrained[i]; },
      "Right hand target after the constraint");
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
  for (int j = 0; j < kInterfaceNq; ++j) {
    const char* unit = j < 3 ? "m" : (j < 7 ? "1" : "rad");
    const std::string what = j < 3   ? "root position"
                             : j < 7 ? "root orientation quaternion (x, y, z, w)"
                                     : "joint angle " + std::to_string(j - 6);
    b.real(
        "q[" + std::to_string(j + 1) + "]", unit, FT::kNone,
        [](O o, int k) { return o.plant.q[k]; }, "Configuration: " + what, j);
  }
  for (int j = 0; j < kInterfaceNv; ++j) {
    const char* unit = j < 3 ? "m/s" : "rad/s";
    const std::string what = j < 3   ? "root linear velocity, root frame"
                             : j < 6 ? "root angular velocity, root frame"
                                     : "joint velocity " + std::to_string(j - 5);
    b.real(
        "v[" + std::to_string(j + 1) + "]", unit, FT::kNone,
        [](O o, int k) { return o.plant.v[k]; }, "Velocity: " + what, j);
  }
  for (int j = 0; j < kSoleContactCount; ++j)
    b.real(
        "contact.fn[" + std::to_string(j + 1) + "]", "N", FT::kNone,
        [](O o, int k) { return o.plant.normal_force[k]; },
        "Normal force at sole corner " + std::to_string(j + 1) + " (1-4 left, 5-8 right)", j);
  b.real(
      "contact.slip_max", "m", FT::kNone, [](O o, int) { return o.plant.slip_max; },
      "Largest tangential travel of a sole corner since its touchdown");
  b.real(
      "contact.body.fn_total", "N", FT::kNone, [](O o, int) { return o.plant.body_load; },
      "Sum of the ground's normal forces on the body other than the soles (trunk, limbs, head, "
      "hands)");
  b.output(
      "contact.body.count", VariableType::kInteger, "", FT::kNone,
      [](O o, int) { return static_cast<double>(o.plant.body_contacts); }, 0,
      "How many of the body's collision spheres touch the ground");
  b.real(
      "contact.depth_max", "m", FT::kNone, [](O o, int) { return o.plant.depth_max; },
      "The deepest any contact point (sole corner or sphere) is below the ground now");
  b.output(
      "status.fallen", VariableType::kBoolean, "", FT::kNone,
      [](O o, int) { return o.plant.fallen ? 1.0 : 0.0; }, 0,
      "The VH has fallen: the pelvis below 0.45 m, or the body other than the soles carrying "
      "more than 20 N, for fall.duration; latched");
  b.real(
      "status.fall_time", "s", FT::kNone, [](O o, int) { return o.plant.fall_time; },
      "When the condition that made it a fall began; -1 until status.fallen");
  b.output(
      "status.com_in_domain", VariableType::kBoolean, "", FT::kComTarget,
      [](O o, int) { return o.plant.com_in_domain ? 1.0 : 0.0; }, 0,
      "The CoM is inside its admissible sphere");
  b.output(
      "qp.status", VariableType::kInteger, "", FT::kAllInputs,
      [](O o, int) { return static_cast<double>(o.control.qp.status); }, 0,
      "QP of the control instant: 0 solved, 1 inaccurate, 2 failed (fallback: gravity "
      "compensation), 3 not run (fallen, control.relax_when_fallen)");
  markArrays(b.table);
  return b.table;
}

}  // namespace

const char* causalityName(Causality c) {
  switch (c) {
    case Causality::kParameter:
      return "parameter";
    case Causality::kCalculatedParameter:
      return "calculatedParameter";
    case Causality::kInput:
      return "input";
    case Causality::kOutput:
      return "output";
    case Causality::kIndependent:
      return "independent";
  }
  return "";
}

const char* variabilityName(Variability v) {
  switch (v) {
    case Variability::kFixed:
      return "fixed";
    case Variability::kTunable:
      return "tunable";
    case Variability::kDiscrete:
      return "discrete";
    case Variability::kContinuous:
      return "continuous";
  }
  return "";
}

const char* typeName(VariableType t) {
  switch (t) {
    case VariableType::kReal:
      return "Real";
    case VariableType::kInteger:
      return "Integer";
    case VariableType::kBoolean:
      return "Boolean";
    case VariableType::kString:
      return "String";
  }
  return "";
}

std::string xmlEscaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

bool isInputOf(const Variable& v, Feedthrough feedthrough) {
  if (v.causality != Causality::kInput) return false;
  switch (feedthrough) {
    case Feedthrough::kNone:
      return false;
    case Feedthrough::kComTarget:
      return v.name.rfind("target.com.", 0) == 0;
    case Feedthrough::kHandTargets:
      return v.name.rfind("target.lhand.", 0) == 0 || v.name.rfind("target.rhand.", 0) == 0;
    case Feedthrough::kAllInputs:
      return true;
  }
  return false;
}

const std::vector<UnitRow>& unitRows() {
  static const std::vector<UnitRow> rows = {
      {"1", ""},
      {"J", "kg=\"1\" m=\"2\" s=\"-2\""},
      {"N", "kg=\"1\" m=\"1\" s=\"-2\""},
      {"N.m", "kg=\"1\" m=\"2\" s=\"-2\""},
      {"N.m.s/rad", "kg=\"1\" m=\"2\" s=\"-1\" rad=\"-1\""},
      {"N.m/rad", "kg=\"1\" m=\"2\" s=\"-2\" rad=\"-1\""},
      {"N.s/m", "kg=\"1\" s=\"-1\""},
      {"N/m", "kg=\"1\" s=\"-2\""},
      {"N/m1.5", ""},  // kg m^-0.5 s^-2: BaseUnit exponents are integers, so none is given
      {"kg", "kg=\"1\""},
      {"m", "m=\"1\""},
      {"m/s", "m=\"1\" s=\"-1\""},
      {"rad", "rad=\"1\""},
      {"rad/s", "s=\"-1\" rad=\"1\""},
      {"s", "s=\"1\""},
      {"s/m", "m=\"-1\" s=\"1\""},
  };
  return rows;
}

std::string rangeText(const Variable& v) {
  return std::string(v.min_exclusive ? "(" : "[") + formatNumber(v.min) + ", " +
         (std::isinf(v.max) ? std::string("inf)") : formatNumber(v.max) + "]");
}

bool acceptable(const Variable& v, double x) {
  const bool below = v.min_exclusive ? !(x > v.min) : !(x >= v.min);
  return std::isfinite(x) && !below && !(x > v.max);
}

std::string formatNumber(double value) {
  char buffer[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof(buffer), "%.*g", digits, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

const std::vector<Variable>& variables() {
  static const std::vector<Variable> table = buildTable();  // immutable once built
  return table;
}

const Variable& timeVariable() {
  static const Variable time = [] {
    Variable v;
    v.name = "time";
    v.causality = Causality::kIndependent;
    v.variability = Variability::kContinuous;
    v.unit = "s";
    v.description = "Simulation time";
    return v;
  }();
  return time;
}

const Variable& variableNamed(const std::string& name) {
  for (const Variable& v : variables())
    if (v.name == name) return v;
  throw std::logic_error("no FMU variable named '" + name + "'");
}

FmuValues defaultValues(const std::string& resource_urdf, const CoSimulation& simulation) {
  FmuValues values;
  values.settings = CoSimulationSettings();
  values.settings.urdf_path = resource_urdf;
  values.settings.control.friction = values.settings.plant.contact.friction;
  values.urdf.clear();
  values.qp_solver = static_cast<int>(values.settings.control.qp_engine);
  values.inputs.targets = simulation.initialTargets();
  values.inputs.constraint_enabled = values.settings.control.constraint_enabled;
  return values;
}

std::string interfaceGuid() {
  // FNV-1a, 64 bits, twice with different offsets: 128 bits shown as a GUID.
  std::uint64_t h1 = 14695981039346656037ull, h2 = 1099511628211ull * 31;
  const auto mix = [&](const std::string& text) {
    for (unsigned char c : text) {
      h1 = (h1 ^ c) * 1099511628211ull;
      h2 = (h2 ^ c) * 1099511628211ull + 0x9e3779b97f4a7c15ull;
    }
  };
  for (const Variable& v : variables()) {
    mix(v.name);
    mix(typeName(v.type));
    mix(causalityName(v.causality));
    mix(variabilityName(v.variability));
  }
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "{%08x-%04x-%04x-%04x-%012llx}",
                static_cast<unsigned>(h1 >> 32), static_cast<unsigned>((h1 >> 16) & 0xffff),
                static_cast<unsigned>(h1 & 0xffff), static_cast<unsigned>(h2 >> 48),
                static_cast<unsigned long long>(h2 & 0xffffffffffffull));
  return buffer;
}

std::string modelDescriptionXml(const FmuValues& start) {
  FmuValues values = start;  // the accessors take a mutable reference
  const std::vector<Variable>& table = variables();
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<!-- Generated from fmu/variable_table.cpp by modelDescription/write_model_description;"
       " do not edit. -->\n"
    << "<fmiModelDescription\n"
    << "  fmiVersion=\"2.0\"\n"
    << "  modelName=\"VirtualHuman\"\n"
    << "  guid=\"" << interfaceGuid() << "\"\n"
    << "  description=\"A 70 kg virtual human (6 root + 39 joint DoF) on flat ground that keeps its"
       " balance while it reaches with its hands: energy-based two-level prioritized control"
       " (Liu et al., ROBIO 2011), CVODE integration\"\n"
    << "  version=\"" << VH_VERSION << "\"\n"
    << "  generationTool=\"VirtualHuman " << VH_VERSION << " (fmu/variable_table.cpp)\"\n"
    << "  variableNamingConvention=\"structured\"\n"
    << "  numberOfEventIndicators=\"0\">\n"
    << "  <CoSimulation\n"
    << "    modelIdentifier=\"VirtualHuman\"\n"
    << "    needsExecutionTool=\"false\"\n"
    << "    canHandleVariableCommunicationStepSize=\"true\"\n"
    << "    canInterpolateInputs=\"false\"\n"
    << "    maxOutputDerivativeOrder=\"0\"\n"
    << "    canRunAsynchronuously=\"false\"\n"
    << "    canBeInstantiatedOnlyOncePerProcess=\"false\"\n"
    << "    canNotUseMemoryManagementFunctions=\"true\"\n"
    << "    canGetAndSetFMUstate=\"true\"\n"
    << "    canSerializeFMUstate=\"true\"\n"
    << "    providesDirectionalDerivative=\"false\"/>\n";
  x << "  <UnitDefinitions>\n";
  for (const UnitRow& u : unitRows()) {
    if (u.base[0] == '\0')
      x << "    <Unit name=\"" << u.name << "\"/>\n";
    else
      x << "    <Unit name=\"" << u.name << "\"><BaseUnit " << u.base << "/></Unit>\n";
  }
  x << "  </UnitDefinitions>\n";
  x << "  <LogCategories>\n"
    << "    <Category name=\"logStatusError\" description=\"Errors: refused calls and values,"
       " failed initialization\"/>\n"
    << "    <Category name=\"logStatusWarning\" description=\"Warnings: a step discarded"
       " (integration failed), a QP fallback\"/>\n"
    << "    <Category name=\"logEvents\" description=\"Lifecycle: instantiation, initialization,"
       " reset, FMU states\"/>\n"
    << "    <Category name=\"logAll\" description=\"Every call\"/>\n"
    << "  </LogCategories>\n";
  x << "  <DefaultExperiment startTime=\"0\" stopTime=\"10\" stepSize=\"0.01\"/>\n";
  x << "  <ModelVariables>\n";
  for (std::size_t i = 0; i < table.size(); ++i) {
    const Variable& v = table[i];
    x << "    <!-- " << i + 1 << " -->\n";
    x << "    <ScalarVariable name=\"" << xmlEscaped(v.name) << "\" valueReference=\"" << i
      << "\" description=\"" << xmlEscaped(v.description) << "\" causality=\""
      << causalityName(v.causality) << "\" variability=\"" << variabilityName(v.variability)
      << "\"";
    if (v.causality == Causality::kParameter) x << " initial=\"exact\"";
    if (v.causality == Causality::kCalculatedParameter || v.causality == Causality::kOutput)
      x << " initial=\"calculated\"";
    x << ">\n      <" << typeName(v.type);
    if (v.type == VariableType::kReal && v.unit[0] != '\0') x << " unit=\"" << v.unit << "\"";
    if (v.settable() && (v.type == VariableType::kReal || v.type == VariableType::kInteger)) {
      // xs:int for Integer attributes ("200", not "2e+02").
      const auto bound = [&](double b) {
        return v.type == VariableType::kInteger ? std::to_string(static_cast<long long>(b))
                                                : formatNumber(b);
      };
      if (v.min > -1e300) x << " min=\"" << bound(v.min) << "\"";
      if (v.max < kInf) x << " max=\"" << bound(v.max) << "\"";
    }
    if (v.settable()) {
      x << " start=\"";
      if (v.real) x << formatNumber(v.real(values, v.index));
      if (v.integer) x << v.integer(values);
      if (v.boolean) x << (v.boolean(values, v.index) ? "true" : "false");
      if (v.string) x << xmlEscaped(v.string(values));
      x << "\"";
    }
    x << "/>\n    </ScalarVariable>\n";
  }
  x << "  </ModelVariables>\n";
  x << "  <ModelStructure>\n    <Outputs>\n";
  for (std::size_t i = 0; i < table.size(); ++i) {
    const Variable& v = table[i];
    if (v.causality != Causality::kOutput) continue;
    x << "      <Unknown index=\"" << i + 1 << "\" dependencies=\"";
    bool first = true;
    for (std::size_t k = 0; k < table.size(); ++k) {
      if (!isInputOf(table[k], v.feedthrough)) continue;
      x << (first ? "" : " ") << k + 1;
      first = false;
    }
    x << "\"/>\n";
  }
  x << "    </Outputs>\n    <InitialUnknowns>\n";
  // Every output and calculated parameter; each may depend on every input and parameter (the
  // standing equilibrium depends on the body and the contact law), so no dependency list.
  for (std::size_t i = 0; i < table.size(); ++i) {
    const Variable& v = table[i];
    if (v.causality == Causality::kOutput || v.causality == Causality::kCalculatedParameter)
      x << "      <Unknown index=\"" << i + 1 << "\"/>\n";
  }
  x << "    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n";
  return x.str();
}

}  // namespace vh::fmu

#include "fmu/box/box_variables.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace vh::fmu::box {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr const char* kAxes[3] = {"x", "y", "z"};
constexpr const char* kHands[2] = {"lhand", "rhand"};
constexpr const char* kHandWords[2] = {"left", "right"};

struct Builder {
  std::vector<BoxVariable> table;

  void parameter(const std::string& name, const char* unit, double min, bool min_exclusive,
                 double max, double start, const std::string& description) {
    BoxVariable v;
    v.name = name;
    v.causality = Causality::kParameter;
    v.variability = Variability::kFixed;
    v.unit = unit;
    v.min = min;
    v.min_exclusive = min_exclusive;
    v.max = max;
    v.start = start;
    // FMI's min is inclusive; an open bound is said in the description (and enforced).
    v.description =
        min_exclusive ? description + " (must be > " + formatNumber(min) + ")" : description;
    table.push_back(v);
  }
  void input(int hand, const std::string& name, const char* unit, double min, double max,
             double start, const std::string& description) {
    BoxVariable v;
    v.name = name;
    v.causality = Causality::kInput;
    v.unit = unit;
    v.min = min;
    v.max = max;
    v.start = start;
    v.hand = hand;
    v.description = description;
    table.push_back(v);
  }
  void output(const std::string& name, const char* unit, const std::string& description,
              Dependency dependency = Dependency::kNone, int hand = -1) {
    BoxVariable v;
    v.name = name;
    v.unit = unit;
    v.description = description;
    v.dependency = dependency;
    v.hand = hand;
    table.push_back(v);
  }
};

std::vector<BoxVariable> buildTable() {
  Builder b;
  b.parameter("box.mass", "kg", 0.0, false, 100.0, 5.0,
              "Mass of the box; 0: no box (every grip wrench exactly 0, the box does not move)");
  const double size[3] = {0.3, 0.4, 0.3};
  for (int i = 0; i < 3; ++i)
    b.parameter(std::string("box.size.") + kAxes[i], "m", 0.01, false, 3.0, size[i],
                std::string("Edge of the uniform cuboid along its ") + kAxes[i] +
                    " axis (its inertia: I_xx = m (b^2 + c^2) / 12 ...)");
  const vh::box::BoxParameters defaults;  // the grips' defaults and why: box_model.hpp
  b.parameter("grip.stiffness", "N/m", 100.0, false, 1e6, defaults.stiffness,
              "Stiffness of each grip spring between the hand point and the box's handle (from "
              "100 N/m: the box hangs m g / (2 k) below the hands, under 5 m)");
  b.parameter("grip.damping", "N.s/m", 0.0, false, 1e5, defaults.damping,
              "Damping of each grip between the hand's and the handle's velocities (tunable: "
              "it stores no energy)");
  b.table.back().variability = Variability::kTunable;
  b.parameter("grip.stiffness_rot", "N.m/rad", 0.0, false, 1e5, defaults.stiffness_rot,
              "Rotational stiffness of each grip: moment k_rot log(R_hand R_rest^T R_box^T)");
  b.parameter("grip.damping_rot", "N.m.s/rad", 0.0, false, 1e4, defaults.damping_rot,
              "Rotational damping of each grip between the hand's and the box's angular "
              "velocities (tunable: it stores no energy)");
  b.table.back().variability = Variability::kTunable;
  b.parameter("solver.max_substep", "s", 1e-6, false, 2.5e-4, 2.5e-4,
              "Longest RK4 substep inside a communication step (each step is cut into equal "
              "substeps no longer than this, shorter where the box's fastest mode needs it)");
  const double start_y[2] = {0.2, -0.2};
  for (int h = 0; h < 2; ++h) {
    const std::string hand = kHands[h], word = kHandWords[h];
    const double start_p[3] = {0.3, start_y[h], 0.9};
    for (int i = 0; i < 3; ++i)
      b.input(h, hand + "." + kAxes[i], "m", i < 2 ? -10.0 : -1.0, i < 2 ? 10.0 : 5.0, start_p[i],
              "Position of the " + word + " hand frame's origin (world " + kAxes[i] +
                  "), held over the step");
    for (int i = 0; i < 3; ++i)
      b.input(h, hand + ".v" + kAxes[i], "m/s", -20.0, 20.0, 0.0,
              "Velocity of the " + word + " hand (world " + kAxes[i] +
                  "), held over the step: the hand moves on with it");
    for (int i = 0; i < 3; ++i)
      b.input(h, hand + ".rotation." + kAxes[i], "rad", -EIGEN_PI, EIGEN_PI, 0.0,
              "Orientation of the " + word + " hand frame, rotation vector (" + kAxes[i] +
                  "): R_hand = exp([r]x)");
    for (int i = 0; i < 3; ++i)
      b.input(h, hand + ".w" + kAxes[i], "rad/s", -100.0, 100.0, 0.0,
              "Angular velocity of the " + word + " hand (world " + kAxes[i] +
                  "), held over the step: the hand turns on with it");
  }
  for (int h = 0; h < 2; ++h) {
    const std::string hand = kHands[h], word = kHandWords[h];
    for (int i = 0; i < 3; ++i)
      b.output("interaction." + hand + ".force." + kAxes[i], "N",
               std::string("Grip force the box applies ON the ") + word +
                   " hand at the hand point (world " + kAxes[i] + ")",
               Dependency::kHandMotion, h);
    for (int i = 0; i < 3; ++i)
      b.output("interaction." + hand + ".moment." + kAxes[i], "N.m",
               std::string("Grip moment the box applies ON the ") + word + " hand (world " +
                   kAxes[i] + ")",
               Dependency::kHandTurn, h);
  }
  for (int i = 0; i < 3; ++i)
    b.output(std::string("box.") + kAxes[i], "m",
             std::string("Position of the box's centre (world ") + kAxes[i] + ")");
  for (int i = 0; i < 3; ++i)
    b.output(std::string("box.rotation.") + kAxes[i], "rad",
             std::string("Orientation of the box, rotation vector (") + kAxes[i] + ")");
  for (int i = 0; i < 3; ++i)
    b.output(std::string("box.v") + kAxes[i], "m/s",
             std::string("Velocity of the box's centre (world ") + kAxes[i] + ")");
  for (int i = 0; i < 3; ++i)
    b.output(std::string("box.w") + kAxes[i], "rad/s",
             std::string("Angular velocity of the box (world ") + kAxes[i] + ")");
  b.output("energy.kinetic", "J", "Kinetic energy of the box");
  b.output("energy.potential", "J", "Gravity potential of the box, m g z");
  b.output("energy.spring", "J",
           "Energy in the four grip springs (translational and rotational) for the current hand "
           "inputs",
           Dependency::kHandPoses);
  b.output("energy.dissipated", "J", "Energy the grip dampers dissipated since the start (>= 0)");
  b.output("energy.port_work", "J",
           "Work the hands did on the box since the start: integral of sum F.v_hand + M.w_hand "
           "with F, M the grip wrench on the box (minus the interaction outputs)");
  b.output("energy.input_jump_work", "J",
           "Spring energy the hand inputs added at communication points by putting a hand "
           "elsewhere than where its held velocity took it (0 when they continue it)",
           Dependency::kHandPoses);
  b.output("energy.balance_error", "J",
           "(K + V + S)(t) - (K + V + S)(0) + dissipated - port work - input jump work (about 0)");
  BoxVariable sag;
  sag.name = "box.sag";
  sag.causality = Causality::kCalculatedParameter;
  sag.variability = Variability::kFixed;
  sag.unit = "m";
  sag.description =
      "Stretch of each grip spring at rest, m g / (2 k): how far the box hangs "
      "below the hands";
  b.table.push_back(sag);
  return b.table;
}

// Whether input `in` is one output `out` depends on directly.
bool dependsOn(const BoxVariable& out, const BoxVariable& in) {
  if (in.causality != Causality::kInput) return false;
  const std::string suffix = in.name.substr(in.name.find('.') + 1);
  const bool turn = suffix.rfind("rotation.", 0) == 0 || suffix[0] == 'w';
  const bool pose = suffix.size() == 1 || suffix.rfind("rotation.", 0) == 0;
  if (out.dependency == Dependency::kHandPoses) return pose;
  if (in.hand != out.hand) return false;
  if (out.dependency == Dependency::kHandMotion) return !turn;
  if (out.dependency == Dependency::kHandTurn) return turn;
  return false;
}

constexpr const char* kDescription =
    "A rigid box (uniform cuboid, 6 DoF, under gravity) carried in both hands of the virtual "
    "human: two grip spring-dampers between the hand frames and the box's handles; it starts at "
    "rest in the hands. Connect by name to VirtualHuman's hand outputs and interaction inputs";

}  // namespace

const std::vector<BoxVariable>& variables() {
  static const std::vector<BoxVariable> table = buildTable();  // immutable once built
  return table;
}

const BoxVariable& timeVariable() {
  static const BoxVariable time = [] {
    BoxVariable v;
    v.name = "time";
    v.unit = "s";
    v.description = "Simulation time";
    return v;
  }();
  return time;
}

std::string rangeText(const BoxVariable& v) {
  return std::string(v.min_exclusive ? "(" : "[") + formatNumber(v.min) + ", " +
         (std::isinf(v.max) ? std::string("inf)") : formatNumber(v.max) + "]");
}

bool acceptable(const BoxVariable& v, double x) {
  const bool below = v.min_exclusive ? !(x > v.min) : !(x >= v.min);
  return std::isfinite(x) && !below && !(x > v.max);
}

std::vector<double> startValues() {
  std::vector<double> values;
  for (const BoxVariable& v : variables()) values.push_back(v.start);
  return values;
}

vh::box::BoxParameters parametersOf(const std::vector<double>& values) {
  vh::box::BoxParameters p;
  p.mass = values[kMass];
  p.size = Eigen::Vector3d(values[kSize], values[kSize + 1], values[kSize + 2]);
  p.stiffness = values[kStiffness];
  p.damping = values[kDamping];
  p.stiffness_rot = values[kStiffnessRot];
  p.damping_rot = values[kDampingRot];
  p.max_substep = values[kMaxSubstep];
  return p;
}

vh::box::Hands handsOf(const std::vector<double>& values) {
  vh::box::Hands hands;
  for (int h = 0; h < 2; ++h) {
    const double* x = &values[kFirstInput + h * kInputsPerHand];
    hands[h].position = Eigen::Vector3d(x[0], x[1], x[2]);
    hands[h].velocity = Eigen::Vector3d(x[3], x[4], x[5]);
    hands[h].rotation = Eigen::Vector3d(x[6], x[7], x[8]);
    hands[h].angular_velocity = Eigen::Vector3d(x[9], x[10], x[11]);
  }
  return hands;
}

std::vector<double> outputsOf(const vh::box::BoxSimulation& simulation,
                              const vh::box::Hands& hands) {
  std::vector<double> out;
  out.reserve(kOutputCount);
  const auto put = [&](const Eigen::Vector3d& x) { out.insert(out.end(), x.data(), x.data() + 3); };
  for (int h = 0; h < 2; ++h) {
    const vh::box::Wrench w = simulation.wrenchOnHand(h, hands);
    put(w.force);
    put(w.moment);
  }
  put(simulation.position());
  put(vh::box::rotationVector(simulation.rotation()));
  put(simulation.velocity());
  put(simulation.angularVelocity());
  const vh::box::BoxEnergies e = simulation.energies(hands);
  for (double x : {e.kinetic, e.potential, e.spring, e.dissipated, e.port_work, e.input_jump_work,
                   e.balance_error})
    out.push_back(x);
  out.push_back(simulation.sag());
  return out;
}

std::string interfaceGuid() {
  std::string text;
  for (const BoxVariable& v : variables())
    text += v.name + "|" + causalityName(v.causality) + "|" + variabilityName(v.variability) + "\n";
  return guidOf("Box\n" + text);
}

std::string modelDescriptionXml(int fmi_version) {
  const bool fmi3 = fmi_version == 3;
  const std::vector<BoxVariable>& table = variables();
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<!-- Generated from fmu/box/box_variables.cpp by "
       "modelDescription/box/write_box_model_description; do not edit. -->\n"
    << "<fmiModelDescription\n"
    << "  fmiVersion=\"" << (fmi3 ? "3.0" : "2.0") << "\"\n"
    << "  modelName=\"Box\"\n"
    << "  " << (fmi3 ? "instantiationToken" : "guid") << "=\"" << interfaceGuid() << "\"\n"
    << "  description=\"" << kDescription << "\"\n"
    << "  version=\"" << VH_VERSION << "\"\n"
    << "  generationTool=\"VirtualHuman " << VH_VERSION << " (fmu/box/box_variables.cpp)\"\n"
    << "  variableNamingConvention=\"structured\""
    << (fmi3 ? "" : "\n  numberOfEventIndicators=\"0\"") << ">\n"
    << "  <CoSimulation\n"
    << "    modelIdentifier=\"Box\"\n"
    << "    needsExecutionTool=\"false\"\n"
    << "    canBeInstantiatedOnlyOncePerProcess=\"false\"\n"
    << "    canHandleVariableCommunicationStepSize=\"true\"\n"
    << "    maxOutputDerivativeOrder=\"0\"\n";
  if (fmi3)
    x << "    canGetAndSetFMUState=\"true\"\n"
      << "    canSerializeFMUState=\"true\"\n"
      << "    providesDirectionalDerivatives=\"false\"\n"
      << "    providesAdjointDerivatives=\"false\"\n"
      << "    providesPerElementDependencies=\"false\"\n"
      << "    providesIntermediateUpdate=\"false\"\n"
      << "    mightReturnEarlyFromDoStep=\"false\"\n"
      << "    canReturnEarlyAfterIntermediateUpdate=\"false\"\n"
      << "    hasEventMode=\"false\"\n"
      << "    providesEvaluateDiscreteStates=\"false\"/>\n";
  else
    x << "    canInterpolateInputs=\"false\"\n"
      << "    canRunAsynchronuously=\"false\"\n"
      << "    canNotUseMemoryManagementFunctions=\"true\"\n"
      << "    canGetAndSetFMUstate=\"true\"\n"
      << "    canSerializeFMUstate=\"true\"\n"
      << "    providesDirectionalDerivative=\"false\"/>\n";
  x << "  <UnitDefinitions>\n";
  for (const UnitRow& u : unitRows()) {
    bool used = false;  // the box declares only the units it uses
    for (const BoxVariable& v : table) used = used || u.name == std::string(v.unit);
    if (!used) continue;
    if (u.base[0] == '\0')
      x << "    <Unit name=\"" << u.name << "\"/>\n";
    else
      x << "    <Unit name=\"" << u.name << "\"><BaseUnit " << u.base << "/></Unit>\n";
  }
  x << "  </UnitDefinitions>\n";
  x << "  <LogCategories>\n"
    << "    <Category name=\"logStatusError\" description=\"Errors: refused calls and values\"/>\n"
    << "    <Category name=\"logStatusWarning\" description=\"Warnings: a step discarded (the "
       "box's state is no longer finite)\"/>\n"
    << "    <Category name=\"logEvents\" description=\"Lifecycle: instantiation, initialization,"
       " reset, FMU states\"/>\n"
    << "    <Category name=\"logAll\" description=\"Every call\"/>\n"
    << "  </LogCategories>\n";
  x << "  <DefaultExperiment startTime=\"0\" stopTime=\"5\" stepSize=\"0.001\"/>\n";
  x << "  <ModelVariables>\n";
  if (fmi3)
    x << "    <Float64 name=\"time\" valueReference=\"" << timeReference()
      << "\" description=\"Simulation time\" causality=\"independent\" "
         "variability=\"continuous\" unit=\"s\"/>\n";
  for (std::size_t i = 0; i < table.size(); ++i) {
    const BoxVariable& v = table[i];
    if (!fmi3) x << "    <!-- " << i + 1 << " -->\n";
    x << (fmi3 ? "    <Float64" : "    <ScalarVariable") << " name=\"" << v.name
      << "\" valueReference=\"" << i << "\" description=\"" << xmlEscaped(v.description)
      << "\" causality=\"" << causalityName(v.causality) << "\" variability=\""
      << variabilityName(v.variability) << "\"";
    if (v.causality == Causality::kParameter) x << " initial=\"exact\"";
    if (v.causality == Causality::kCalculatedParameter || v.causality == Causality::kOutput)
      x << " initial=\"calculated\"";
    x << (fmi3 ? "" : ">\n      <Real") << " unit=\"" << v.unit << "\"";
    if (v.settable()) {
      x << " min=\"" << formatNumber(v.min) << "\"";
      if (v.max < kInf) x << " max=\"" << formatNumber(v.max) << "\"";
      x << " start=\"" << formatNumber(v.start) << "\"";
    }
    x << (fmi3 ? "/>\n" : "/>\n    </ScalarVariable>\n");
  }
  x << "  </ModelVariables>\n";
  x << "  <ModelStructure>\n" << (fmi3 ? "" : "    <Outputs>\n");
  // FMI 2.0 counts variables from 1 (their index in ModelVariables), FMI 3.0 names value
  // references.
  const std::size_t base = fmi3 ? 0 : 1;
  for (std::size_t i = 0; i < table.size(); ++i) {
    const BoxVariable& v = table[i];
    if (v.causality != Causality::kOutput) continue;
    x << (fmi3 ? "    <Output valueReference=\"" : "      <Unknown index=\"") << i + base
      << "\" dependencies=\"";
    bool first = true;
    for (std::size_t k = 0; k < table.size(); ++k) {
      if (!dependsOn(v, table[k])) continue;
      x << (first ? "" : " ") << k + base;
      first = false;
    }
    x << "\"/>\n";
  }
  x << (fmi3 ? "" : "    </Outputs>\n    <InitialUnknowns>\n");
  // The start pose follows from every parameter and the hands' inputs: no dependency list.
  for (std::size_t i = 0; i < table.size(); ++i) {
    const BoxVariable& v = table[i];
    if (v.causality == Causality::kOutput || v.causality == Causality::kCalculatedParameter)
      x << (fmi3 ? "    <InitialUnknown valueReference=\"" : "      <Unknown index=\"") << i + base
        << "\"/>\n";
  }
  x << (fmi3 ? "" : "    </InitialUnknowns>\n") << "  </ModelStructure>\n</fmiModelDescription>\n";
  return x.str();
}

}  // namespace vh::fmu::box

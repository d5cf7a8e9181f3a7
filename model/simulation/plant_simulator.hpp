// The plant integrated by CVODE from one control instant to the next, torques held between.
#pragma once

#include "plant/balance_monitor.hpp"
#include "plant/plant.hpp"
#include "simulation/plant_ode.hpp"
#include "solver/cvode_integrator.hpp"

namespace vh {

// CVODE's settings for the plant. Tolerances rtol 1e-4 and atol 1e-6 (m, rad; velocities 1e-4,
// scaled per coordinate by its inertia: withComponentTolerances): on S1 the CoM stays within
// 3e-5 m of a run at 1e-10 (the goal is 1e-4 m), at 6.5 CVODE steps per 10 ms period against
// 20 at rtol 1e-6, atol 1e-8 (CoM within 2.5e-7 m); tests/benchmarks/whole_loop.py prints both. A
// new Newton matrix only when gamma changed by 100 % (CVODE: 30 %): with the torques jumping every
// 10 ms the set-ups were a quarter of the plant's time when they were dense (111 x 111).
inline IntegratorOptions plantIntegratorDefaults() {
  IntegratorOptions o;
  o.rtol = 1e-4;
  o.atol = 1e-6;
  o.delta_gamma_max = 1.0;
  return o;
}

struct PlantSimulatorOptions {
  // rtol, and atol for positions and angles (velocities and energies get 100 atol, joints scaled
  // by their inertia) unless integrator.atol_vector is given.
  IntegratorOptions integrator = plantIntegratorDefaults();
  PlantLinearSolver linear_solver = PlantLinearSolver::kStructured;
  bool reinit_each_advance = false;     // restart CVODE at every control instant
  bool continue_through_jumps = false;  // keep CVODE's history when the inputs jump (fragile)
};

class PlantSimulator {
 public:
  PlantSimulator(const Plant& plant, const PlantSimulatorOptions& options);

  // Starts from state y0 at time t0 (CVODE re-initialised); the energy reference is y0.
  void reset(double t0, const Eigen::Ref<const Eigen::VectorXd>& y0);
  // Integrates to t_next with the inputs held from now on: hold(inputs), then integrate(t_next).
  // On failure the state is the last one CVODE reached and the status says where and why.
  IntegrationStatus advance(double t_next, const PlantInputs& inputs) {
    hold(inputs);
    return integrate(t_next, t_next);
  }
  // The inputs held from the current state on (a control instant). CVODE restarts here if they
  // jump (or always, with reinit_each_advance).
  // `initial_step`: CVODE's first step after a restart here (0: its own estimate).
  void hold(const PlantInputs& inputs, double initial_step = 0.0);
  // Integrates towards t_stop, the end of the stretch of held inputs, and stops at
  // t_out <= t_stop; intermediate stops do not change the steps CVODE takes.
  IntegrationStatus integrate(double t_out, double t_stop);
  // Restarts CVODE at (t, y) with these inputs held, keeping the energy reference and the
  // balance monitor (a restored snapshot replays its period from here).
  void restartAt(double t, const Eigen::Ref<const Eigen::VectorXd>& y, const PlantInputs& inputs,
                 double initial_step = 0.0);

  const Plant& plant() const { return plant_; }
  const Eigen::VectorXd& state() const { return y_; }
  double time() const { return integrator_.time(); }
  const IntegratorStats& stats() const { return integrator_.stats(); }
  const CvodeIntegrator& integrator() const { return integrator_; }
  // Contacts and CoM at the current state (fills data().points/contacts and data().dyn.com).
  PlantData& evaluate();
  // The same, computed only if integrate() has run since (a master that reads no output in
  // between, or a benchmark, does not pay for it).
  const PlantData& evaluated();
  // The balance monitor's sample of the current state: the closed loop samples it at its control
  // instants only, so that what it says does not depend on where a master stops in between.
  const BalanceStatus& sampleBalance();
  PlantData& data() { return data_; }  // the workspace: see evaluate(), evaluated()
  PlantEnergies energies() { return plantEnergies(plant_, data_, y_); }
  // (E + V)(t) - (E + V)(0) - the work of actuators, contacts, stops and pushes.
  double energyBalanceError();
  const BalanceStatus& balance() const { return monitor_.status(); }

  // The energy reference and the balance monitor, for snapshots.
  template <class Archive, class Self>
  static void visitMemory(Archive& archive, Self& self) {
    archive("plant.initial_energy", self.initial_energy_);
    BalanceMonitor::visit(archive, self.monitor_);
  }

 private:
  void copyInputs(const PlantInputs& inputs);  // element-wise: no allocation
  const Plant& plant_;
  PlantSimulatorOptions options_;
  PlantData data_;
  PlantInputs inputs_;
  PlantOde ode_;
  CvodeIntegrator integrator_;
  Eigen::VectorXd y_;
  double initial_energy_ = 0.0;
  bool evaluated_ = false;  // data_ holds the contacts and CoM of y_
  BalanceMonitor monitor_;
};

}  // namespace vh

// The controlled virtual human: the plant integrated by CVODE, the controller every period.
#pragma once

#include <string>

#include "control/controller.hpp"
#include "plant/standing_posture.hpp"
#include "serialization/snapshot_archive.hpp"
#include "simulation/plant_simulator.hpp"

namespace vh {

class ClosedLoop {
 public:
  // Starts at rest in static equilibrium in the standing posture, targets at the initial pose.
  ClosedLoop(const Plant& plant, const ControllerParameters& control,
             const PlantSimulatorOptions& integration, StartPose pose = StartPose::kArmsDown);

  // Back to t = 0 in the initial state (CVODE re-initialised, warm starts cleared).
  void reset();
  // The controller at the current state, which must be a control instant (a multiple of the
  // period): torques for the period that starts now. Called again at the same instant (other
  // targets or parameters), it recomputes from the same warm start, as if called once.
  const ControllerOutput& control(const ControllerTargets& targets, bool constraint_enabled);
  // A partner's wrenches on the body from the current time on (held until the next call): the
  // plant restarts here if they change, so that it feels them from now on. They also reach the
  // controller at the control instants that follow, which takes them as known external wrenches
  // when interaction_feedforward is on.
  void setInteraction(const InteractionWrenches& wrenches);
  const InteractionWrenches& interaction() const { return inputs_.interaction; }
  // The plant to the next control instant with those torques held.
  IntegrationStatus advance() { return advanceTo(periodEnd()); }
  // The plant to t_out, at most the end of the current period; the steps CVODE takes do not
  // depend on where it stops within the period.
  IntegrationStatus advanceTo(double t_out);
  // Both: one control period.
  IntegrationStatus step(const ControllerTargets& targets, bool constraint_enabled) {
    control(targets, constraint_enabled);
    return advance();
  }

  // The period being held: it started at control instant `periodIndex()` (-1 before the first
  // call of control() after reset) and ends at periodEnd().
  long periodIndex() const { return period_index_; }
  double periodStart() const { return static_cast<double>(period_index_) * period(); }
  double periodEnd() const { return static_cast<double>(period_index_ + 1) * period(); }

  // Parameters for the next control() (the period, the posture frequency, the QP engine and the
  // task levels are ignored: they are fixed when the loop is built).
  void setControllerParameters(const ControllerParameters& parameters);

  // Everything that the continuation depends on: the period's starting state and warm start,
  // the held controller output, the plant's energy reference and balance monitor, the time.
  // restore() replays the current period up to the saved time, so that CVODE's history is the
  // same as in the run that was saved: continuing gives bit-identical results.
  void save(SnapshotWriter& archive) const;
  void restore(SnapshotReader& archive);

  double time() const { return simulator_.time(); }
  const Eigen::VectorXd& state() const { return simulator_.state(); }
  const Eigen::VectorXd& initialState() const { return initial_state_; }
  const Controller& controller() const { return controller_; }
  const ControllerOutput& lastControl() const { return output_; }
  const ControllerData& controlData() const { return control_data_; }
  PlantSimulator& plant() { return simulator_; }
  const PlantSimulator& plant() const { return simulator_; }
  double period() const { return controller_.params.period; }

 private:
  template <class Archive, class Self>
  static void visitMemory(Archive& archive, Self& self);
  // The plant's inputs for the controller's output that holds now.
  void holdControllerOutput();
  // Holds the plant's inputs from the current state on (CVODE restarts there).
  void holdPlantInputs(double initial_step = 0.0);

  PlantSimulator simulator_;
  Eigen::VectorXd initial_state_;
  Controller controller_;
  ControllerData control_data_;
  ControllerOutput output_;
  PlantInputs inputs_;
  long period_index_ = -1;
  Eigen::VectorXd period_start_state_;
  // Where the plant's inputs were last held (a control instant, or a change of the interaction
  // wrenches within the period): a restored state replays from here, as CVODE restarted here.
  double hold_start_time_ = 0.0;
  Eigen::VectorXd hold_start_state_;
  double hold_start_step_ = 0.0;  // CVODE's first step there (0: its estimate)
  // The warm start the period's first control() started from, for a recomputation.
  Eigen::VectorXd warm_start_, warm_start_feasible_;
  Eigen::VectorXi warm_working_set_;
};

}  // namespace vh

// The areas of the variable table, one file each (fmu/variables/), declared in the table's
// order: buildTable() (fmu/variable_table.cpp) calls them in this order. A variable's value
// reference is its position in the table, so an area keeps its references only while the areas
// before it keep their variables; a new area is appended after the last one, which leaves every
// existing value reference as it is.
#pragma once

namespace vh::fmu::table {

struct Builder;

// Parameters. Tunable ones apply from the next control instant on.
void addTaskParameters(Builder& b);   // gains, QP weights, admissible domains
void addLevelParameters(Builder& b);  // each bounded task's priority level
void addPlantParameters(Builder& b);  // contacts and falls
void addRunParameters(Builder& b);    // control loop and solvers
void addBodyParameters(Builder& b);   // the URDF and what it gives (calculated parameters)

// Inputs, held over each communication step.
void addTargetInputs(Builder& b);  // CoM and hand targets, the motion constraint's switch

// Outputs. The plant's are at the current time; the controller's are those of the period that
// holds now (computed at its control instant).
void addTaskOutputs(Builder& b);        // CoM and hands
void addEnergyOutputs(Builder& b);      // kinetic energy, the two-level bound, energy balance
void addConstraintOutputs(Builder& b);  // shrink factors and the levels' bounds
void addQpOutputs(Builder& b);          // task force norms, joint torques
void addStateOutputs(Builder& b);       // q, v
void addContactOutputs(Builder& b);     // ground contacts
void addStatusOutputs(Builder& b);      // fall, CoM domain, QP status

// A co-simulation partner's connection: wrench inputs at the hands and the pelvis, their motion
// as outputs, the port work, the feedforward switch.
void addInteractionPorts(Builder& b);

}  // namespace vh::fmu::table

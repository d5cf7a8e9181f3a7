"""Shared helpers for the VirtualHuman.fmu examples (run_scenario.py, sweep.py) and their tests.

What lives here, so that no script repeats it, one module a job:
- fmu_file: locating the FMU, reading its model description and the URDF it simulates, and
  opening it for a script (`open_fmu`);
- parameters: checking `name=value` parameter overrides against the FMU's parameters;
- scenarios: the paper's scenarios as input targets (the same formulas as
  model/simulation/scenario.cpp), the input signals, what a run records;
- levels: S4 (palm: orientation in the energy bound) and S5 (upright: three priority levels)
  with the paper's or their own task levels;
- results: what a run gives back (RunResult, LogMessage, FmuRunError);
- single_run: one run through fmpy.simulate_fmu (`simulate`);
- session: many runs on one FMU2Slave instance reused with fmi2Reset (`FmuSession`), with the
  FMU's log messages captured;
- metrics: per-run summary numbers (`run_metrics`);
- dask_worker: one sweep run (`sweep_run`) on a per-process cached session, and this
  package as a zip for the workers (`package_zip`);
- csv_io: CSV in and out;
- kinematics: forward kinematics from the URDF in numpy (`UrdfKinematics`);
- drawing: the body drawn as its collision shapes and a stick figure (`draw_stick_figure`);
- urdf_visuals: the URDF's visual shapes with their colours, its mass (`urdf_visuals`);
- replay_data: the runs as the 3-D replay page shows them: link poses by forward kinematics of
  q, the sole corners, the drawn series (`ReplayModel`);
- replay_page: the self-contained 3-D replay page, viewer and data inlined (`write_replay_page`);
- push: a push at the pelvis through the interaction port (S7), and the largest push the body
  survives in a direction (`largest_survived_push`).

Everything the scripts and tests use is re-exported here: `import vhfmu; vhfmu.simulate(...)`.

Conventions (DESIGN.md): world x forward, y left, z up; q = [root position (3), root quaternion
(x, y, z, w), 39 joint angles in depth-first URDF order].
"""
from __future__ import annotations

from .csv_io import read_csv, write_csv
from .dask_worker import SWEEP_KEYS, cached_session, package_zip, sweep_run, warm_worker
from .drawing import VIEW_LABELS, VIEWS, draw_collision_shapes, draw_stick_figure, shape_outline
from .fmu_file import (DEFAULT_FMU, REPO, REPO_URDF, fmu_path, model_description, open_fmu,
                       urdf_source, variables)
from .levels import EXTENDED_LEVELS, LEVEL_SCENARIOS, PALM_GAINS, PALM_REACH, level_scenario
from .push import (DEFAULT_PUSH_DURATION, DEFAULT_PUSH_FORCE, DEFAULT_PUSH_START,
                   PELVIS_FORCE_INPUTS, Push, PushLimit, largest_survived_push, push_run,
                   standing_targets, survives)
from .kinematics import UrdfJoint, UrdfKinematics, UrdfShape, quaternion_matrix
from .metrics import METRIC_KEYS, run_metrics
from .replay_data import MissingColumnError, ReplayModel, find_column
from .replay_page import ViewerBundleError, write_replay_page
from .urdf_visuals import UrdfVisual, matrix_quaternion, urdf_mass, urdf_visuals
from .parameters import _bound  # noqa: F401 - a variable's declared min/max; the tests read it
from .parameters import (describe_parameters, parameter_variables, parse_assignments,
                         validate_parameters)
from .results import (FMI2_DISCARD, FMI2_ERROR, FMI2_FATAL, FMI2_OK, FMI2_WARNING, STATUS_LABELS,
                      FmuRunError, LogMessage, RunResult)
from .scenarios import (CONSTRAINT_INPUT, GROUND_TARGET_HEIGHT, INPUT_NAMES, INTERACTION_NAMES,
                        ORIENTATION_NAMES,
                        OUTPUT_INTERVAL, RECORDED_PARAMETERS, SCENARIO_DISTANCE, SCENARIOS, TARGET_NAMES,
                        InitialPose, input_signals, recorded_names, scenario_targets,
                        with_orientations)
from .session import FmuSession, read_initial_pose, run_many
from .single_run import simulate

__all__ = [
    "CONSTRAINT_INPUT", "DEFAULT_FMU", "EXTENDED_LEVELS", "LEVEL_SCENARIOS", "PALM_GAINS",
    "PALM_REACH", "level_scenario", "FMI2_DISCARD", "FMI2_ERROR", "FMI2_FATAL", "FMI2_OK",
    "FMI2_WARNING", "GROUND_TARGET_HEIGHT", "INPUT_NAMES", "INTERACTION_NAMES", "METRIC_KEYS", "OUTPUT_INTERVAL",
    "ORIENTATION_NAMES", "RECORDED_PARAMETERS", "REPO", "REPO_URDF", "SCENARIO_DISTANCE", "SCENARIOS", "STATUS_LABELS",
    "SWEEP_KEYS", "TARGET_NAMES", "VIEW_LABELS", "VIEWS", "FmuRunError", "FmuSession",
    "InitialPose", "LogMessage", "MissingColumnError", "ReplayModel", "RunResult", "UrdfJoint",
    "UrdfKinematics", "UrdfShape", "UrdfVisual", "ViewerBundleError", "find_column",
    "matrix_quaternion", "urdf_mass", "urdf_visuals", "write_replay_page",
    "cached_session", "describe_parameters", "draw_collision_shapes", "draw_stick_figure",
    "fmu_path", "input_signals", "model_description", "open_fmu", "package_zip",
    "parameter_variables", "parse_assignments", "quaternion_matrix", "read_csv",
    "read_initial_pose", "recorded_names", "run_many", "run_metrics", "scenario_targets",
    "shape_outline", "simulate", "sweep_run", "urdf_source", "validate_parameters", "variables",
    "warm_worker", "with_orientations", "write_csv",
    "DEFAULT_PUSH_DURATION", "DEFAULT_PUSH_FORCE", "DEFAULT_PUSH_START", "PELVIS_FORCE_INPUTS",
    "Push", "PushLimit", "largest_survived_push", "push_run", "standing_targets", "survives",
]

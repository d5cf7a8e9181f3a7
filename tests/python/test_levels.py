"""Orientation in the energy bound and N priority levels through the FMU (docs/energy_bound.md),
with both FMUs.

- S4 (palm) and S5 (upright), each with the paper's task levels and with its own, through
  fmpy (examples/vhfmu/levels.py): the same numbers as the C++ runner (vh_run_scenario
  --levels), and the differences the levels make: S4's CoM keeps more of its sphere and B_1
  stays >= 0 with orientation in the bound; S5's trunk stays within its admissible angle with
  three levels and leaves it without.
- The per-level outputs (constraint.alpha[k], energy.theta[k], energy.bound[k]) follow EB-6 to
  EB-8 at every output instant, and agree with the paper's scalars.
- A level assignment without an admissible domain on level 1, and levels out of range, are
  refused with a message naming them; nothing is simulated.
- examples/compare_levels.py writes its CSVs, figure and replay pages and prints the figures.
"""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
sys.path.insert(0, str(EXAMPLES))
import vhfmu  # noqa: E402

import fmu_helpers as H  # noqa: E402

LEVELS = 5
# FMU vs the C++ runner: the same core; the runner's CSV has 10 significant digits.
COM_TOLERANCE_CPP = 1e-9  # m


@pytest.fixture(scope="module")
def pose(fmu_file):
    return vhfmu.read_initial_pose(fmu_file)


@pytest.fixture(scope="module")
def runs(fmu_file, pose):
    cache = {}

    def get(scenario, extended):
        if (scenario, extended) not in cache:
            targets, start = vhfmu.level_scenario(scenario, pose, extended)
            result = vhfmu.simulate(fmu_file, targets, True, 10.0, start)
            assert not result.stopped_early, result.note()
            cache[scenario, extended] = result.data
        return cache[scenario, extended]

    return get


def com_distance(data):
    return np.sqrt(sum((data[f"com.{a}"] - data[f"target.com.{a}"]) ** 2 for a in "xyz"))


@pytest.mark.parametrize("scenario", vhfmu.LEVEL_SCENARIOS)
@pytest.mark.parametrize("extended", [False, True], ids=["paper", "extended"])
def test_same_numbers_as_the_cpp_runner(scenario, extended, runs, runner, tmp_path):
    data = runs(scenario, extended)
    out = tmp_path / "run.csv"
    done = subprocess.run([str(runner), scenario, "--levels", "extended" if extended else "paper",
                           "--out", str(out)], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    cpp = H.read_csv(out)
    assert len(cpp["time"]) == len(data)
    com = np.sqrt(sum((data[f"com.{a}"] - cpp[f"com.{a}"]) ** 2 for a in "xyz"))
    print(f"\n{scenario} ({'extended' if extended else 'paper'}): FMU vs vh_run_scenario, max "
          f"|com| difference {com.max():.2e} m")
    assert com.max() < COM_TOLERANCE_CPP
    for name in ["waist.angle"] + [f"{f}[{k}]" for f in ("constraint.alpha", "energy.theta")
                                   for k in range(1, LEVELS + 1)]:
        np.testing.assert_allclose(data[name], cpp[name], rtol=1e-8, atol=1e-12, err_msg=name)


def test_palm_turn_with_orientation_in_the_bound_keeps_the_coms_margin(runs, fmu_file):
    paper, extended = runs("palm", False), runs("palm", True)
    radius = float(paper["domain.radius"][0])
    e_paper, e_extended = com_distance(paper).max(), com_distance(extended).max()
    print(f"\nS4: CoM at most {e_paper:.4f} m (paper's levels) vs {e_extended:.4f} m (orientation "
          f"in the bound); smallest B_1 {paper['energy.bound[1]'].min():.3f} vs "
          f"{extended['energy.bound[1]'].min():.3f} J")
    assert e_extended < radius
    assert 2.0 * e_extended < e_paper
    assert paper["energy.bound[1]"].min() < 0.0 <= extended["energy.bound[1]"].min()
    # Outside the bound, the turning hand spends the energy: the bound runs out and the hands'
    # positions are frozen (alpha_2 = 0) for a while (measured: 43 instants). Inside it, never.
    assert np.count_nonzero(paper["constraint.alpha[2]"] == 0.0) > 10
    assert extended["constraint.alpha[2]"].min() > 0.0


def test_three_levels_keep_the_trunk_in_its_admissible_angle(runs, md):
    paper, extended = runs("upright", False), runs("upright", True)
    admissible = float(vhfmu.variables(md)["domain.waist_angle"].start)
    print(f"\nS5: trunk at most {paper['waist.angle'].max():.4f} rad (paper's levels) vs "
          f"{extended['waist.angle'].max():.4f} rad (three levels), admissible {admissible} rad")
    assert paper["waist.angle"].max() > admissible
    assert extended["waist.angle"].max() <= admissible
    assert extended["force.rhand.norm"].mean() > 1.0  # the hands still reach
    # Three levels in use: the waist's level (2) has energy to spare, the hands' (3) are shrunk.
    assert np.all(extended["constraint.alpha[1]"] == 1.0)
    assert extended["constraint.alpha[3]"].min() < 0.1
    assert np.all(extended["constraint.alpha[4]"] == 1.0)


@pytest.mark.parametrize("scenario", vhfmu.LEVEL_SCENARIOS)
def test_level_outputs_follow_the_recursion(scenario, runs):
    """EB-6 to EB-8 at every output instant: Theta_k rises by alpha_k^2 U_k, B_k = U^max_k -
    Theta_k, alpha_1 = 1; each level's shrunk potential fits the energy left above it (EB-10);
    the paper's scalars are level 1's theta and bound and the smallest alpha."""
    data = runs(scenario, True)
    theta = np.stack([data[f"energy.theta[{k}]"] for k in range(1, LEVELS + 1)])
    bound = np.stack([data[f"energy.bound[{k}]"] for k in range(1, LEVELS + 1)])
    alpha = np.stack([data[f"constraint.alpha[{k}]"] for k in range(1, LEVELS + 1)])
    assert np.all(alpha[0] == 1.0) and np.all((alpha >= 0.0) & (alpha <= 1.0))
    assert np.all(np.diff(theta, axis=0) >= -1e-12), "storage grows level by level"
    np.testing.assert_array_equal(data["energy.theta1"], theta[0])
    np.testing.assert_array_equal(data["energy.bound"], bound[0])
    np.testing.assert_array_equal(data["constraint.alpha"], alpha.min(axis=0))
    added = np.diff(theta, axis=0)  # alpha_k^2 U_k for k >= 2
    room = np.maximum(bound[:-1], 0.0)
    assert np.all(added <= room + 1e-12 * np.maximum(np.abs(bound[:-1]), 1.0))
    assert np.all(data["constraint.active"] == (alpha.min(axis=0) < 1.0))


@pytest.mark.parametrize("levels, expected", [
    ({"level.com": 2}, "level 1 holds neither the CoM (level.com = 2) nor the waist"),
    ({"level.com": 0, "level.posture": 1}, "level 1 holds neither the CoM (level.com = 0)"),
])
def test_level_one_without_an_admissible_domain_is_refused(levels, expected, fmu_file, pose):
    targets = vhfmu.scenario_targets("front", pose)
    with pytest.raises(vhfmu.FmuRunError) as refused:
        vhfmu.simulate(fmu_file, targets, True, 0.1, levels)
    assert expected in str(refused.value), str(refused.value)


@pytest.mark.parametrize("name, value", [("level.posture", 6), ("level.rhand.orientation", -1)])
def test_levels_outside_their_range_are_refused_with_the_name(name, value, fmu_file, pose):
    targets = vhfmu.scenario_targets("front", pose)
    with pytest.raises(vhfmu.FmuRunError) as refused:
        vhfmu.simulate(fmu_file, targets, True, 0.1, {name: value})
    assert name in str(refused.value) and str(value) in str(refused.value), str(refused.value)


def test_waist_on_level_one_may_carry_the_bound(fmu_file, pose):
    """The waist's admissible angle can be level 1's domain: the CoM then yields to the trunk."""
    targets = vhfmu.scenario_targets("right", pose)
    levels = {"level.com": 2, "level.waist": 1}
    data = vhfmu.simulate(fmu_file, targets, True, 2.0, levels).data
    U_waist_max = 0.5 * 100.0 * 0.05 ** 2  # waist.kp, domain.waist_angle defaults
    np.testing.assert_allclose(data["energy.bound[1]"], U_waist_max - data["energy.theta[1]"],
                               rtol=0, atol=1e-12)
    assert data["waist.angle"].max() < 0.05


def test_compare_levels_example_writes_its_files(fmu_file, tmp_path):
    done = subprocess.run([sys.executable, str(EXAMPLES / "compare_levels.py"), "--fmu",
                           str(fmu_file), "--out", str(tmp_path), "--duration", "1"],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert "Warning" not in done.stdout + done.stderr, "every input has a signal"
    for scenario in vhfmu.LEVEL_SCENARIOS:
        for kind in ("paper", "extended"):
            rows = vhfmu.read_csv(tmp_path / f"levels_{scenario}_{kind}.csv")
            assert len(rows["time"]) == 101
    assert (tmp_path / "levels_palm_upright.png").stat().st_size > 10_000
    assert done.stdout.count("CoM at most") == 4
    for scenario in vhfmu.LEVEL_SCENARIOS:  # the replay pages, both runs in each
        page = (tmp_path / f"levels_{scenario}.html").read_text()
        assert "paper's levels" in page and "extended levels" in page

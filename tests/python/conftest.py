"""Shared fixtures: where the repository, the build, its FMU and runner and the URDF are; random
configurations of a Pinocchio model."""
import os
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def repo():
    return REPO


@pytest.fixture(scope="session")
def build_dir():
    path = Path(os.environ.get("VH_BUILD_DIR", REPO / "build"))
    if not path.is_dir():
        pytest.fail(f"build directory {path} does not exist: run scripts/test.sh (or set VH_BUILD_DIR)")
    return path


def _built(build_dir, relative, target):
    """A file the build makes; a test that needs it fails (not skips) when it is missing."""
    path = build_dir / relative
    if not path.is_file():
        pytest.fail(f"{path} does not exist: cmake --build {build_dir} --target {target}")
    return path


@pytest.fixture(scope="session")
def fmu_file(build_dir):
    return _built(build_dir, Path("fmu") / "VirtualHuman.fmu", "VirtualHuman_fmu")


@pytest.fixture(scope="session")
def md(fmu_file):
    """The FMU's model description, as fmpy reads it."""
    import fmpy

    return fmpy.read_model_description(str(fmu_file))


@pytest.fixture(scope="session")
def unzipdir(fmu_file, tmp_path_factory):
    """The FMU extracted once, for fmpy.fmi2.FMU2Slave(unzipDirectory=...)."""
    import fmpy

    directory = tmp_path_factory.mktemp("VirtualHuman_fmu")
    fmpy.extract(str(fmu_file), str(directory))
    return directory


@pytest.fixture(scope="session")
def runner(build_dir):
    """The C++ scenario runner (the core without the FMU, to CSV)."""
    return _built(build_dir, Path("examples") / "vh_run_scenario", "vh_run_scenario")


@pytest.fixture(scope="session")
def urdf_path():
    return REPO / "model" / "urdf" / "virtual_human.urdf"


@pytest.fixture(scope="session")
def random_configuration():
    """A function (model, rng) -> q for a Pinocchio model on a free flyer: the root position in
    [-1, 1]^3, a uniformly random unit quaternion (a normalized 4-D normal draw), the joint
    angles uniform within their limits; drawn from rng in that order (quaternion first)."""
    def draw(model, rng):
        lower, upper = model.lowerPositionLimit[7:], model.upperPositionLimit[7:]
        quat = rng.normal(size=4)
        quat /= np.linalg.norm(quat)
        return np.concatenate([rng.uniform(-1, 1, 3), quat, rng.uniform(lower, upper)])

    return draw


@pytest.fixture(scope="session")
def fmu3_file(build_dir):
    return _built(build_dir, Path("fmu") / "VirtualHuman-fmi3.fmu", "VirtualHuman_fmi3_fmu")


@pytest.fixture(scope="session")
def md3(fmu3_file):
    """The FMI 3.0 FMU's model description, as fmpy reads it (and checks it)."""
    import fmpy

    return fmpy.read_model_description(str(fmu3_file), validate=True)


@pytest.fixture(scope="session")
def unzipdir3(fmu3_file, tmp_path_factory):
    """The FMI 3.0 FMU extracted once, for fmpy.fmi3.FMU3Slave(unzipDirectory=...)."""
    import fmpy

    directory = tmp_path_factory.mktemp("VirtualHuman_fmi3_fmu")
    fmpy.extract(str(fmu3_file), str(directory))
    return directory


def _box_fmu(build_dir, name):
    """The partner Box FMU: $VH_BOX_FMU_DIR/<name> if set (a Box built in another build tree),
    else <build>/fmu/<name>, which the same CMake builds (target Box_fmu / Box_fmi3_fmu). None
    while this checkout has no Box target at all (fmu/box/ absent): the co-simulation tests then
    skip; with the target there, a missing file fails like any other build product."""
    directory = os.environ.get("VH_BOX_FMU_DIR")
    path = Path(directory) / name if directory else build_dir / "fmu" / name
    if path.is_file():
        return path
    if not (REPO / "fmu" / "box").is_dir() and not directory:
        return None
    pytest.fail(f"{path} does not exist: cmake --build {build_dir} --target "
                f"{'Box_fmi3_fmu' if 'fmi3' in name else 'Box_fmu'} (or set VH_BOX_FMU_DIR)")


@pytest.fixture(scope="session")
def box_fmu_file(build_dir):
    return _box_fmu(build_dir, "Box.fmu")


@pytest.fixture(scope="session")
def box_fmu3_file(build_dir):
    return _box_fmu(build_dir, "Box-fmi3.fmu")

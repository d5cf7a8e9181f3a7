"""VirtualHuman.fmu on a system with nothing but glibc: a Debian 12 root of essential packages
only, without libstdc++.so.6 and libgcc_s.so.1 (.cache/debian12-essential, built by
scripts/setup.sh with mmdebstrap, which says why libgcc_s.so.1 is left out).

The plan loader (tests/platforms/plan_loader.c, glibc only) instantiates the unpacked FMU of the
native build, takes 5 steps of 10 ms and prints the outputs; it runs once on the host and once
inside the root through chroot. The host run separates a broken loader or FMU from a missing
library; inside the root, a library the FMU needs and the root lacks makes the load fail, and
its message is the test's.

Run alone: .venv/bin/python -m pytest -q tests/python/test_portability.py (as root, or where
user namespaces let `unshare --map-root-user` chroot). About a second.
"""
import os
import re
import zipfile
from pathlib import Path

import numpy as np
import pytest

import plan_runs

OUTPUTS = (["com.x", "com.y", "com.z", "energy.kinetic", "model.mass"]
           + [f"contact.fn[{i}]" for i in range(1, 9)])
STEP, STEPS = 0.01, 5
CXX_RUNTIME = re.compile(r"^(libstdc\+\+\.so|libgcc_s\.so)")


@pytest.fixture(scope="module")
def essential_root(repo):
    return plan_runs.debian_root(repo, "debian12-essential")


@pytest.fixture(scope="module")
def loader(build_dir):
    return plan_runs.tree_loader(build_dir, "x86_64-linux")


@pytest.fixture(scope="module")
def unpacked(fmu_file, tmp_path_factory):
    from fmpy import read_model_description

    folder = tmp_path_factory.mktemp("fmu")
    with zipfile.ZipFile(fmu_file) as archive:
        archive.extractall(folder)
    return folder, read_model_description(str(fmu_file))


def plan(folder: Path, md) -> str:
    return plan_runs.plan_text(2, str(folder / "binaries" / "linux64" / "VirtualHuman.so"),
                               (folder / "resources").as_uri(), md, {}, OUTPUTS, STEP, STEPS)


@pytest.fixture(scope="module")
def host_rows(loader, unpacked, tmp_path_factory):
    folder, md = unpacked
    work = tmp_path_factory.mktemp("host")
    return plan_runs.run_plan([str(loader), str(work / "plan.txt")], plan(folder, md), work,
                              STEPS, plan_runs.CLEAN_ENV)


def test_essential_root_has_glibc_and_no_cxx_runtime(essential_root):
    found = [str(Path(d) / f) for d, _, files in os.walk(essential_root) for f in files
             if CXX_RUNTIME.match(f)]
    assert not found, f"the root has a C++ runtime, so the test proves nothing: {found}"


def test_loader_passes_on_the_host(host_rows):
    values = dict(zip(OUTPUTS, host_rows[-1, 1:]))
    assert np.allclose(host_rows[:, 0], STEP * np.arange(1, STEPS + 1), rtol=0, atol=1e-12)
    assert 0.8 < values["com.z"] < 1.1, values
    assert 69.0 < values["model.mass"] < 71.0, values
    # standing: the soles carry the weight
    assert sum(values[f"contact.fn[{i}]"] for i in range(1, 9)) > 0.5 * values["model.mass"] * 9.81


def test_fmu_runs_in_the_essential_root(essential_root, loader, unpacked, host_rows):
    folder, md = unpacked
    rows = plan_runs.run_in_root(essential_root, folder, loader, lambda seen: plan(seen, md),
                                 STEPS)
    # The same binaries on the same inputs: the host's numbers, bit for bit.
    assert np.array_equal(rows, host_rows)

"""Runs of an FMU binary through the plan loader (tests/platforms/plan_loader.c, built per target
by each tree): the plan's text from a model description, a run's rows, and a run inside an
essential-only Debian root through chroot. Shared by the platform and portability tests and the
benchmarks that drive a binary from C."""
from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import pytest

# What a run in a Debian root sees of the environment: nothing of the host's (LD_LIBRARY_PATH,
# say) goes in.
CLEAN_ENV = {"PATH": "/usr/sbin:/usr/bin:/sbin:/bin", "LANG": "C"}
CONSTRAINT_INPUT = "constraint.enabled"


def plan_text(version: int, binary: str, resources: str, md, inputs: dict, outputs: list,
              step: float, steps: int) -> str:
    """The plan: load `binary`, set `inputs` (name -> Float64) in initialization mode (with the
    motion constraint on when there are any), print `outputs` after each of `steps` steps."""
    refs = {v.name: v.valueReference for v in md.modelVariables}
    token = md.guid if version == 2 else md.instantiationToken
    lines = [f"version {version}", f"binary {binary}", f"resources {resources}", f"token {token}"]
    lines += [f"real {refs[name]} {value!r}" for name, value in inputs.items()]
    if inputs:
        lines.append(f"boolean {refs[CONSTRAINT_INPUT]} 1")
    lines += [f"output {refs[name]}" for name in outputs]
    lines.append(f"step {step!r} {steps}")
    return "\n".join(lines) + "\n"


def run_plan(command: list, plan: str, work: Path, steps: int, env=None) -> np.ndarray:
    """Writes the plan to work/plan.txt, runs `command` (which reads it) and returns its rows
    (time, then the outputs), one per step; fails the test on a nonzero exit."""
    (work / "plan.txt").write_text(plan)
    done = subprocess.run(command, capture_output=True, text=True, timeout=600, env=env)
    assert done.returncode == 0, f"{command}: exit {done.returncode}\n{done.stderr[-3000:]}"
    rows = np.array([[float(x) for x in line.split(",")] for line in done.stdout.splitlines()])
    assert rows.shape[0] == steps, done.stdout[-500:]
    return rows


def tree_loader(tree: Path, platform: str) -> Path:
    """The plan loader a tree built for `platform`."""
    path = tree / "tests" / "platforms" / ("vh_plan_loader" + (".exe" if "windows" in platform
                                                             else ""))
    if not path.is_file():
        pytest.fail(f"{path} is missing: build the tree (scripts/test.sh, scripts/package.sh)")
    return path


def debian_root(repo: Path, name: str) -> Path:
    """.cache/<name> (debian11-essential, debian12-essential), built by scripts/setup.sh."""
    root = repo / ".cache" / name
    if not any((root / d / "x86_64-linux-gnu" / "libc.so.6").is_file()
               for d in ("lib", "usr/lib")):  # /usr is merged in 12, not in 11
        pytest.fail(f"{root} is not a Debian root: run scripts/setup.sh (it builds it)")
    return root


def run_in_root(root: Path, fmu_folder: Path, loader: Path, make_plan, steps: int) -> np.ndarray:
    """Copies the unpacked FMU and the loader into the root, writes the plan that
    make_plan(folder as seen inside) returns, and runs it through chroot with CLEAN_ENV."""
    inside = Path(tempfile.mkdtemp(prefix="plan-", dir=root / "tmp"))
    try:
        shutil.copytree(fmu_folder, inside / "fmu")
        shutil.copy2(loader, inside / "loader")
        seen = Path("/") / inside.relative_to(root)
        # chroot needs CAP_SYS_CHROOT: root has it, anyone else in a user namespace of their own
        prefix = [] if os.geteuid() == 0 else ["unshare", "--map-root-user"]
        return run_plan(prefix + ["chroot", str(root), str(seen / "loader"),
                                  str(seen / "plan.txt")], make_plan(seen / "fmu"), inside, steps,
                        CLEAN_ENV)
    finally:
        shutil.rmtree(inside)

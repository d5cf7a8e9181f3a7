"""Locating VirtualHuman.fmu (or VirtualHuman-fmi3.fmu), reading its model description, and the
URDF it simulates."""
from __future__ import annotations

import functools
import os
import zipfile
from pathlib import Path

import numpy as np

# This file is examples/vhfmu/fmu_file.py.
REPO = Path(__file__).resolve().parents[2]
DEFAULT_FMU = REPO / "build" / "fmu" / "VirtualHuman.fmu"
REPO_URDF = REPO / "model" / "urdf" / "virtual_human.urdf"


def fmu_path(path: str | os.PathLike | None = None) -> Path:
    """The FMU to use: the argument if given, else $VH_FMU, else build/fmu/VirtualHuman.fmu."""
    chosen = Path(path) if path else Path(os.environ.get("VH_FMU", DEFAULT_FMU))
    if not chosen.is_file():
        raise FileNotFoundError(
            f"FMU {chosen} not found: build it first (cmake --build build), or pass --fmu PATH "
            f"or set VH_FMU")
    return chosen.resolve()


@functools.lru_cache(maxsize=8)
def _read_model_description(path: str, mtime: float):
    import fmpy

    return fmpy.read_model_description(path)


def model_description(path: str | os.PathLike | None = None):
    """fmpy's ModelDescription of the FMU, read once per file version (the key holds the mtime,
    so a rebuilt FMU is read again)."""
    resolved = fmu_path(path)
    return _read_model_description(str(resolved), resolved.stat().st_mtime)


def variables(md) -> dict:
    """Name -> fmpy ModelVariable."""
    return {v.name: v for v in md.modelVariables}


def is_fmi3(md) -> bool:
    """VirtualHuman-fmi3.fmu (FMI 3.0: q, v, tau, contact.fn as arrays) rather than the FMI 2.0
    VirtualHuman.fmu."""
    return md.fmiVersion.startswith("3")


_FMI2_KINDS = {"Float64": "Real", "Int32": "Integer"}


def kind(variable) -> str:
    """The variable's type by FMI 2.0's name (Real, Integer, Boolean, String), for either FMU."""
    return _FMI2_KINDS.get(variable.type, variable.type)


def length(variable) -> int:
    """How many values the variable holds: an FMI 3.0 array's length, else 1."""
    return int(np.prod([int(d.start) for d in variable.dimensions])) if variable.dimensions else 1


# FMI 3.0 names the per-priority-level arrays "<base>_levels", because constraint.alpha and
# energy.bound are scalars there too; FMI 2.0 calls their elements "<base>[k]".
FMI3_ARRAY_BASES = {f"{base}_levels": base
                    for base in ("constraint.alpha", "energy.theta", "energy.bound")}


def fmi3_array_name(fmi2_base: str) -> str:
    """The FMI 3.0 array whose elements FMI 2.0 calls "<fmi2_base>[k]"."""
    return next((a for a, b in FMI3_ARRAY_BASES.items() if b == fmi2_base), fmi2_base)


def scalar_names(variable) -> list:
    """The FMI 2.0 names of the values a variable holds: "tau[1]".."tau[39]" for FMI 3.0's
    array tau ("constraint.alpha[1]".. for constraint.alpha_levels), [name] for a scalar.
    Results use these names for either FMU."""
    if not variable.dimensions:
        return [variable.name]
    base = FMI3_ARRAY_BASES.get(variable.name, variable.name)
    return [f"{base}[{k}]" for k in range(1, length(variable) + 1)]


def open_fmu(path: str | os.PathLike | None, program: str):
    """For a script's main(): (FMU path, model description). When the FMU is missing, the script
    exits with status 1 and `program: <why>` on stderr (SystemExit with that text)."""
    try:
        fmu = fmu_path(path)
        return fmu, model_description(fmu)
    except FileNotFoundError as e:
        raise SystemExit(f"{program}: {e}") from None


def urdf_source(fmu: str | os.PathLike | None = None) -> bytes:
    """The URDF the FMU simulates: the one in its resources/ folder if there is one, else the
    repository's model/urdf/virtual_human.urdf."""
    try:
        with zipfile.ZipFile(fmu_path(fmu)) as z:
            names = [n for n in z.namelist() if n.startswith("resources/") and n.endswith(".urdf")]
            if names:
                return z.read(sorted(names)[0])
    except FileNotFoundError:
        pass
    return REPO_URDF.read_bytes()

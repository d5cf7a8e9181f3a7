"""The FMU's parameters: listing them, and checking `name=value` overrides against them."""
from __future__ import annotations

import math
from typing import Iterable, Mapping

import numpy as np

from .fmu_file import kind


def parameter_variables(md) -> dict:
    """The variables a user may set before a run (causality parameter, fixed or tunable)."""
    return {v.name: v for v in md.modelVariables if v.causality == "parameter"}


def _bound(variable, which: str) -> float | None:
    text = getattr(variable, which, None)
    if text is None and variable.declaredType is not None:
        text = getattr(variable.declaredType, which, None)
    return None if text is None else float(text)


def describe_parameters(md) -> str:
    """One line per parameter: name, type, range, default and whether it is fixed."""
    lines = []
    for name, v in parameter_variables(md).items():
        lo, hi = _bound(v, "min"), _bound(v, "max")
        span = "" if lo is None and hi is None else (
            f" [{'-inf' if lo is None else f'{lo:g}'}, {'inf' if hi is None else f'{hi:g}'}]")
        default = repr(v.start) if v.type == "String" else v.start
        fixed = " (fixed)" if v.variability == "fixed" else ""
        lines.append(f"  {name}: {v.type}{span}, default {default}{fixed}")
    return "valid parameters:\n" + "\n".join(lines)


_TRUE, _FALSE = {"true", "1", "on", "yes"}, {"false", "0", "off", "no"}


def _convert(variable, value):
    """The value as the variable's Python type; ValueError if it does not parse."""
    if kind(variable) == "Real":
        converted = float(value)
        if not math.isfinite(converted):
            raise ValueError(f"{value!r} is not a finite number")
        return converted
    if kind(variable) in ("Integer", "Enumeration"):
        if isinstance(value, float) and not value.is_integer():
            raise ValueError(f"{value!r} is not an integer")
        return int(value)
    if variable.type == "Boolean":
        if isinstance(value, (bool, np.bool_)):
            return bool(value)
        text = str(value).strip().lower()
        if text in _TRUE:
            return True
        if text in _FALSE:
            return False
        raise ValueError(f"{value!r} is not a Boolean (true/false)")
    return str(value)


def validate_parameters(md, overrides: Mapping[str, object], check_range: bool = True) -> dict:
    """Checks `overrides` (name -> value, values as text or numbers) against the FMU's parameters
    and returns them converted to the variables' types.

    Raises ValueError naming the offending entry and listing the valid parameters when a name is
    not a parameter, a value does not parse, or (check_range) it lies outside the variable's
    declared min/max. The sweep passes check_range=False for its grid so that the FMU itself
    judges a value (and its error message lands in the results table).
    """
    params = parameter_variables(md)
    checked = {}
    for name, value in overrides.items():
        variable = params.get(name)
        if variable is None:
            raise ValueError(f"unknown parameter '{name}'\n{describe_parameters(md)}")
        try:
            converted = _convert(variable, value)
        except (TypeError, ValueError) as e:
            raise ValueError(f"bad value {value!r} for parameter '{name}' ({variable.type}): {e}\n"
                             f"{describe_parameters(md)}") from None
        if check_range and kind(variable) in ("Real", "Integer"):
            lo, hi = _bound(variable, "min"), _bound(variable, "max")
            if (lo is not None and converted < lo) or (hi is not None and converted > hi):
                raise ValueError(f"value {converted!r} for parameter '{name}' is outside "
                                 f"[{lo}, {hi}]\n{describe_parameters(md)}")
        checked[name] = converted
    return checked


def parse_assignments(items: Iterable[str]) -> dict:
    """['name=value', ...] -> {name: 'value'} (text; validate_parameters converts it)."""
    result = {}
    for item in items:
        name, sep, value = item.partition("=")
        if not sep or not name.strip():
            raise ValueError(f"expected name=value, got {item!r}")
        result[name.strip()] = value.strip()
    return result

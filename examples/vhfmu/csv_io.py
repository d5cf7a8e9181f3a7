"""A recorded series as CSV, written so that its doubles read back bit for bit, and read back."""
from __future__ import annotations

import csv
import os

import numpy as np


def _literal(value) -> str:
    if isinstance(value, (bool, np.bool_)):
        return "1" if value else "0"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    return repr(float(value))  # shortest text that reads back to the same double


def write_csv(path: str | os.PathLike, data: np.ndarray):
    """The series as CSV: one column per field (time first), Booleans as 0/1, doubles written
    so that they read back bit for bit."""
    names = data.dtype.names
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(names)
        columns = [data[n].tolist() for n in names]
        for row in zip(*columns):
            writer.writerow([_literal(v) for v in row])


def read_csv(path: str | os.PathLike) -> dict:
    """CSV -> {column: float64 array}."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = np.array([[float(x) for x in row] for row in reader], dtype=np.float64)
    rows = rows.reshape(-1, len(header))
    return {name: rows[:, i] for i, name in enumerate(header)}

"""What a run gives back: the recorded series (RunResult), the FMU's log messages (LogMessage),
or an error (FmuRunError); and the logger callback that captures the messages."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

# fmi2Status values (FMI 2.0 standard, section 2.1.3)
FMI2_OK, FMI2_WARNING, FMI2_DISCARD, FMI2_ERROR, FMI2_FATAL = range(5)
STATUS_LABELS = ("OK", "Warning", "Discard", "Error", "Fatal", "Pending")


@dataclass(frozen=True)
class LogMessage:
    status: int
    category: str
    message: str

    def __str__(self):
        label = STATUS_LABELS[self.status] if 0 <= self.status < len(STATUS_LABELS) else self.status
        return f"[{label}] {self.category}: {self.message}"


class FmuRunError(RuntimeError):
    """An FMI call failed (fmi2Error / fmi2Fatal); the message includes the FMU's log."""

    def __init__(self, what: str, messages: Sequence[LogMessage] = (), status: int = FMI2_ERROR):
        self.messages = list(messages)
        self.status = status
        # Errors and warnings are what explains a failure; the rest is noise in a results table.
        relevant = [str(m) for m in self.messages if m.status >= FMI2_WARNING] or [
            str(m) for m in self.messages]
        super().__init__(what + ("" if not relevant else " | FMU log: " + " | ".join(relevant)))


@dataclass
class RunResult:
    """One run: the recorded series (structured array, 'time' first, then recorded_names),
    whether the FMU stopped before the requested end (fmi2Discard with fmi2Terminated), the
    FMU's log messages, the wall time of the run, and whether the master stopped it at the fall
    (stop_at_fall: the first sample with status.fallen)."""

    data: np.ndarray
    duration: float
    stopped_early: bool
    messages: list = field(default_factory=list)
    wall_time: float = 0.0
    stopped_at_fall: bool = False

    @property
    def t_end(self) -> float:
        return float(self.data["time"][-1])

    def note(self) -> str:
        """A one-line explanation when the run ended early, else ''."""
        if self.stopped_at_fall:
            return f"stopped at the fall, declared at t = {self.t_end:.3f} s"
        if not self.stopped_early:
            return ""
        log = "; ".join(str(m) for m in self.messages if m.status >= FMI2_WARNING)
        return (f"the FMU stopped the run at t = {self.t_end:.3f} s of {self.duration:g} s"
                + (f" ({log})" if log else ""))


def _logger_recorder(messages: list):
    """A Python logger for fmpy's callback (component, instance, status, category, message)."""

    def log(_component, _instance, status, category, message):
        messages.append(LogMessage(int(status), (category or b"").decode("utf-8", "replace"),
                                   (message or b"").decode("utf-8", "replace")))

    return log


def _logger_recorder3(messages: list):
    """The same for FMI 3.0's callback (environment, status, category, message)."""

    def log(_environment, status, category, message):
        messages.append(LogMessage(int(status), (category or b"").decode("utf-8", "replace"),
                                   (message or b"").decode("utf-8", "replace")))

    return log

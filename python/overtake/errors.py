"""Exception types of the package. Error, InstanceError, SettingsError and SweepError come from
the C++ extension (their messages are the C++ ones, naming the field, key or file); the ones
here are about runs and child processes."""
from ._overtake import Error, InstanceError, SettingsError, SweepError


class NotARunError(Error, ValueError):
    """A folder that is not an `overtake simulate` run folder (no overtake-metrics/1 metrics.json)."""


class SimulationError(Error):
    """`overtake simulate` failed or was killed (a crash in SUMO included); the interpreter lives on.

    Attributes: returncode (negative: the signal that ended it), command, stderr (its last lines),
    out (the run folder)."""

    def __init__(self, message, returncode, command, stderr, out):
        super().__init__(message)
        self.returncode, self.command, self.stderr, self.out = returncode, command, stderr, out


class SweepFailedError(SimulationError):
    """`overtake sweep` ended with an error or with failed points; the other points' results are
    written and load_sweep(out) reads them."""


__all__ = ["Error", "InstanceError", "SettingsError", "SweepError", "NotARunError", "SimulationError",
           "SweepFailedError"]

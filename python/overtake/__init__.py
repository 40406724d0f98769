"""overtake: cooperative overtaking MI-MPC from Python, on the toolkit's own C++ code.

  Instance                 an overtake-miqp/1 instance (file, JSON text, dict or numpy arrays)
  backends(), Backend      the solver backends and their settings
  solve(instance, ...)     a Solution (status, objective, u, lanes, stats, times); releases the GIL
  check(instance, u, lanes)  the (C1)-(C4) feasibility checker; objective(), ego_positions()
  simulate(...), sweep(...), report(...)  `overtake simulate|sweep|report` as child processes
  load_run(dir), load_sweep(dir)          run and sweep folders as dicts and pandas DataFrames

Errors derive from overtake.Error; bad input raises InstanceError or SettingsError (ValueErrors)
with the C++ message naming the field or key. README, "From Python".
"""
from ._build import VERSION as __version__  # the project's version (CMakeLists.txt)
from ._overtake import (Backend, CheckReport, Instance, Solution, backends, check, default_backend,
                        ego_positions, objective, solve)
from .errors import (Error, InstanceError, NotARunError, SettingsError, SimulationError, SweepError,
                     SweepFailedError)
from .processes import binary, report, simulate, sweep
from .run_files import Run, load_run
from .sweep_files import Sweep, load_sweep

__all__ = ["Backend", "CheckReport", "Instance", "Solution", "backends", "check", "default_backend",
           "ego_positions", "objective", "solve", "Error", "InstanceError", "NotARunError", "SettingsError",
           "SimulationError", "SweepError", "SweepFailedError", "binary", "report", "simulate", "sweep", "Run",
           "load_run", "Sweep", "load_sweep"]

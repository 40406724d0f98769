"""The type of every column of a run folder's CSV files (written by sim/run_outputs.cc; meanings
in docs/simulation.md, "Outputs"). An empty cell is a missing value: NaN in a float column, a
missing category; "inf" in a float column is infinity. A listed column that a file lacks (an
older run) is simply absent. A column not listed here keeps the type pandas infers, and
tests/python/test_runs.py fails on it, so a new column gets its type here."""

FLOAT, INT, BOOL, CATEGORY = "float64", "int64", "bool", "category"

COLUMNS = {
    "events.csv": {
        "cav": CATEGORY, "direction": CATEGORY, "start_s": FLOAT, "end_s": FLOAT, "duration_s": FLOAT,
        "start_pos_m": FLOAT, "end_pos_m": FLOAT, "outcome": CATEGORY, "success": BOOL,
        "ahead_at_start": INT, "passed": INT, "min_gap_oncoming_m": FLOAT, "measured": BOOL,
        "ended_by": CATEGORY, "min_ttc_s": FLOAT, "conflicts": INT, "standoffs": INT,
    },
    "solves.csv": {
        "time_s": FLOAT, "vehicle": CATEGORY, "backend": CATEGORY, "status": CATEGORY, "ms": FLOAT,
        "nodes": INT, "objective": FLOAT, "fallback": INT, "fallback_status": CATEGORY,
        "fallback_ms": FLOAT, "lane": INT, "target_lane": INT, "speed": FLOAT, "target_speed": FLOAT,
        "vehicles": INT, "plan": CATEGORY, "shield": CATEGORY, "period_ms": FLOAT,
        "period_cpu_ms": FLOAT, "sight_m": FLOAT, "pass": CATEGORY, "sight_needed_m": FLOAT,
        "pass_blocked_by": CATEGORY,
    },
    "trajectories.csv": {
        "time_s": FLOAT, "vehicle": CATEGORY, "type": CATEGORY, "direction": CATEGORY,
        "position_m": FLOAT, "lane": INT, "speed_mps": FLOAT,
    },
}

"""Python values as the TOML text that `--set key=<text>` and sweep files take (config/config.h:
a value is read as TOML when it parses as one), and back."""
import json
import math
import numbers
import tomllib


def toml_value(value, key):
    """bool -> true/false, int, float (inf, nan as TOML has them), str -> a quoted string,
    list/tuple -> an array of those. Anything else is a TypeError naming `key`."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        x = float(value)
        if math.isnan(x):
            return "nan"
        if math.isinf(x):
            return "inf" if x > 0 else "-inf"
        return repr(x)
    if isinstance(value, str):
        return json.dumps(value)  # a JSON string is a TOML basic string (\", \\, \n, \uXXXX)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(toml_value(v, key) for v in value) + "]"
    raise TypeError(f"{key}: expected a boolean, number, string or list of them, got {type(value).__name__}")


def set_arguments(settings):
    """{"sim.duration": 60, "cav.mode": "single"} -> ["--set", "sim.duration=60", "--set", 'cav.mode="single"']."""
    args = []
    for key, value in (settings or {}).items():
        args += ["--set", f"{key}={toml_value(value, key)}"]
    return args


def from_toml_value(text):
    """The Python value of one TOML value text: '2' -> 2, '"single"' -> 'single', 'true' -> True."""
    return tomllib.loads(f"v = {text}")["v"]

#!/usr/bin/env python3
"""Figures of the scaling benchmark: one log-log plot per axis, the median over scenes of the
per-scene median solve time, one line per backend, against H (horizon axes) or n + 1 (vehicle
axis, ticks labelled n), the 500 ms control budget and the per-solve time limit marked; points
where at least half of the scenes hit the limit drawn open (lower bounds, not fitted). The
key gives each backend's fitted exponent. Writes DIR/scaling_<axis>.png and .svg with gnuplot
and prints their paths.

Usage: plot_scaling.py [DIR]   (default out/bench/scaling, as written by scaling_benchmark)
"""
import csv
import json
import os
import subprocess
import sys

COLOURS = {"bnb": "#0072B2", "enum": "#D55E00", "ipopt-round": "#009E73", "nlopt-round": "#CC79A7"}
OTHER_COLOURS = ["#E69F00", "#56B4E9", "#F0E442", "#000000"]
TITLES = {
    "horizon_fixed_seconds": "Solve time over the horizon H, H Ts = {T:g} s fixed (Ts = {T:g} s / H), {n} vehicles",
    "horizon_fixed_step": "Solve time over the horizon H, Ts = {dt:g} s fixed, {n} vehicles",
    "vehicles": "Solve time over the number of surrounding vehicles n, H = {H}, Ts = {dt:g} s",
}


def gp_string(text):
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def plot_axis(directory, axis):
    with open(os.path.join(directory, axis + ".json")) as f:
        doc = json.load(f)
    backends = doc["backends"]
    if not backends:
        return None
    vehicles = axis == "vehicles"
    data_path = os.path.join(directory, axis + ".dat")
    values = set()
    medians = []
    plots = []
    with open(data_path, "w") as out:
        for index, (backend, entry) in enumerate(backends.items()):
            out.write("# %s: x, median ms, limited (1 = at least half of the scenes hit the limit)\n" % backend)
            for p in entry["points"]:
                x = p["value"] + 1 if vehicles else p["value"]
                values.add(p["value"])
                medians.append(max(p["median_ms"], 1e-6))
                out.write("%s %s %d\n" % (x, repr(max(p["median_ms"], 1e-6)), 1 if p["limited"] else 0))
            out.write("\n\n")
            slope = entry["exponent_time"]["slope"]
            colour = COLOURS.get(backend, OTHER_COLOURS[index % len(OTHER_COLOURS)])
            label = "%s (exponent %s)" % (backend, "%.2f" % slope if slope is not None else "n/a")
            ds = gp_string(os.path.basename(data_path))
            plots.append("%s index %d using 1:2 with lines lw 2 lc rgb %s title %s" % (ds, index, gp_string(colour), gp_string(label)))
            plots.append("%s index %d using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 1.1 lc rgb %s notitle" % (ds, index, gp_string(colour)))
            plots.append("%s index %d using 1:($3 == 1 ? $2 : 1/0) with points pt 6 ps 1.4 lw 2 lc rgb %s notitle" % (ds, index, gp_string(colour)))
    first = next(iter(backends.values()))["points"][0]
    title = TITLES.get(axis, axis).format(T=first["horizon"] * first["dt"], dt=first["dt"], n=first["vehicles"], H=first["horizon"])
    title += ("\nmedian over %d seeded scenes of each scene's median solve time\n"
              "open markers: half of the scenes or more hit the %g ms limit (a lower bound, not fitted)") % (
        doc["scenes"], doc["time_limit_ms"])
    ticks = ", ".join("%s %d" % (gp_string(str(v)), v + 1 if vehicles else v) for v in sorted(values))
    budget, limit = doc["control_budget_ms"], doc["time_limit_ms"]
    xs = [v + 1 if vehicles else v for v in values]
    script = []
    for terminal, ext in (("pngcairo size 900,650", "png"), ("svg size 900,650", "svg")):
        script += [
            "set terminal %s noenhanced font \"sans,11\"" % terminal,
            "set output %s" % gp_string(os.path.join(directory, "scaling_" + axis + "." + ext)),
        ]
        if ext == "png":
            script += [
                "cd %s" % gp_string(directory),
                "set grid",
                "set key below",
                "set title %s" % gp_string(title),
                "set logscale xy",
                "set xrange [%g:%g]" % (min(xs) / 1.15, max(xs) * 1.15),
                "set xtics (%s)" % ticks,
                "set yrange [%g:%g]" % (min(medians) / 2.5, max(medians + [limit]) * 2.5),
                "set format y \"%g\"",
                "set xlabel %s" % gp_string("surrounding vehicles n (log scale of n + 1)" if vehicles else "horizon H (steps, log scale)"),
                "set ylabel \"solve time (ms, log scale)\"",
                "set arrow from graph 0, first %g to graph 1, first %g nohead lw 2 dt 3 lc rgb \"black\"" % (budget, budget),
                "set label %s at graph 0.01, first %g left offset 0,0.7" % (gp_string("control budget %g ms" % budget), budget),
                "set arrow from graph 0, first %g to graph 1, first %g nohead lw 1 dt 2 lc rgb \"gray40\"" % (limit, limit),
                "set label %s at graph 0.01, first %g left offset 0,0.7 tc rgb \"gray40\"" % (gp_string("time limit per solve %g ms" % limit), limit),
                "plot " + ", \\\n     ".join(plots),
            ]
        else:
            script.append("replot")
        script.append("unset output")
    subprocess.run(["gnuplot"], input="\n".join(script) + "\n", text=True, check=True)
    return [os.path.join(directory, "scaling_" + axis + "." + ext) for ext in ("png", "svg")]


def main():
    directory = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "out/bench/scaling")
    made = []
    for axis in ("horizon_fixed_seconds", "horizon_fixed_step", "vehicles"):
        if os.path.exists(os.path.join(directory, axis + ".json")):
            made += plot_axis(directory, axis) or []
    if not made:
        sys.exit("plot_scaling.py: no <axis>.json in %s (run scaling_benchmark first)" % directory)
    print("\n".join(made))


if __name__ == "__main__":
    main()

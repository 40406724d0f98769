"""Metrics table of `overtake simulate` run folders, one row per run, and a bar figure."""
import json
import os
import subprocess
import sys


def main(args):
    figure = None
    if "--figure" in args:
        i = args.index("--figure")
        figure = args[i + 1]
        args = args[:i] + args[i + 2:]
    cols = ["attempts", "success_ratio", "attempts_per_cav", "cav_collisions", "conflicts", "standoffs",
            "fallbacks", "mean_speed_cav", "mean_speed_hdv"]
    print(f"{'run':<24}" + "".join(f"{c:>17}" for c in cols) + f"{'solve p50 ms':>14}{'solve p99 ms':>14}{'RTF':>8}")
    table = []
    for run in args:
        m = json.load(open(os.path.join(run, "metrics.json")))
        t = json.load(open(os.path.join(run, "timing.json")))
        solve = next(iter(t.get("solve_ms", {}).values()), {})
        cells = []
        for c in cols:
            v = m.get(c, float("nan"))
            cells.append(f"{v:>17.3f}" if isinstance(v, float) else f"{v!s:>17}")
        print(f"{os.path.basename(run):<24}" + "".join(cells) + f"{solve.get('p50', float('nan')):>14.3f}"
              f"{solve.get('p99', float('nan')):>14.3f}{t.get('real_time_factor', float('nan')):>8.1f}")
        table.append((os.path.basename(run), m.get("attempts_per_cav", 0), m.get("success_ratio", 0) or 0))
    if figure:
        data = figure + ".dat"
        with open(data, "w") as f:
            for name, attempts, ratio in table:
                f.write(f"{name} {attempts} {ratio}\n")
        subprocess.run(["gnuplot"], input=f"""
set terminal pngcairo size 900,500 noenhanced
set output "{figure}"
set style data histogram; set style histogram cluster gap 1; set style fill solid 0.8
set ylabel "per CAV / ratio"; set yrange [0:*]; set key top left
# Run names are long (sim-cooperative-paper): slanted, each ends under its own cluster.
set xtics rotate by 30 right nomirror; set bmargin 8
plot "{data}" using 2:xtic(1) title "attempts per CAV", "" using 3 title "success ratio"
""", text=True, check=True)
        os.remove(data)


if __name__ == "__main__":
    main(sys.argv[1:])

#!/usr/bin/python3
"""Normalised lateral force Fy/Fz against camber, one line per slip angle.

Reads the CSV of `steadyturn tyre` and draws, as seed 001 Figure 5 does,
Fy/Fz against camber (deg) for the slip angles -1, -0.5, 0, 0.5 and 1 deg
that the CSV holds, in pure side slip (kappa = 0). With several loads in the
CSV there is one line per (load, slip angle).

    /usr/bin/python3 plots/plot_tyre.py tyre.csv -o tyre.png [--title TEXT]

Bad input (a missing, empty or malformed CSV, missing columns, none of the
slip angles) is reported in one line on stderr, with exit status 2.
"""

import argparse
import math
import sys

from plot_common import InputProblem, pyplot, read_numeric_rows, run, save_figure

SLIP_ANGLES_DEG = (-1.0, -0.5, 0.0, 0.5, 1.0)
# CSV values are printed to round-trip; this only absorbs a range's rounding.
SLIP_MATCH_TOLERANCE_DEG = 1e-9
REQUIRED_COLUMNS = ("load_N", "camber_deg", "slip_deg", "kappa", "Fy_over_Fz")
FIGURE_SIZE_IN = (7.0, 5.0)
DPI = 120


def curves(rows):
    """{(load, slip): [(camber, Fy/Fz), ...]} for the plotted slip angles, kappa = 0."""
    pure = [r for r in rows if r["kappa"] == 0.0]
    if not pure:
        raise InputProblem("no rows with kappa = 0 (pure side slip)")
    lines = {}
    for row in pure:
        for slip in SLIP_ANGLES_DEG:
            if abs(row["slip_deg"] - slip) <= SLIP_MATCH_TOLERANCE_DEG:
                lines.setdefault((row["load_N"], slip), []).append((row["camber_deg"], row["Fy_over_Fz"]))
    if not lines:
        listed = ", ".join(f"{s:g}" for s in SLIP_ANGLES_DEG)
        raise InputProblem(f"none of the slip angles {listed} deg is in the CSV")
    if any(not math.isfinite(v) for points in lines.values() for p in points for v in p):
        raise InputProblem("non-finite values among the plotted points")
    return {key: sorted(points) for key, points in sorted(lines.items())}


def plot(lines, output, title):
    plt = pyplot()
    loads = sorted({load for load, _ in lines})
    figure, axes = plt.subplots(figsize=FIGURE_SIZE_IN)
    for (load, slip), points in lines.items():
        label = f"λ = {slip:g}°" + (f", Fz = {load:g} N" if len(loads) > 1 else "")
        axes.plot([p[0] for p in points], [p[1] for p in points], label=label)
    axes.set_xlabel("camber γ (deg)")
    axes.set_ylabel("normalised lateral force Fy/Fz")
    axes.set_title(title or f"Lateral force vs camber, Fz = {', '.join(f'{l:g}' for l in loads)} N")
    axes.grid(True, alpha=0.3)
    axes.axhline(0.0, color="black", linewidth=0.5)
    axes.legend()
    figure.tight_layout()
    save_figure(plt, figure, output, DPI)


def main(argv):
    parser = argparse.ArgumentParser(description="Plot Fy/Fz against camber from `steadyturn tyre` CSV.")
    parser.add_argument("csv", help="CSV written by `steadyturn tyre`")
    parser.add_argument("-o", "--output", required=True, help="PNG file to write")
    parser.add_argument("--title", default="", help="plot title (default: the loads)")
    args = parser.parse_args(argv)
    return run("plot_tyre.py", lambda: plot(
        curves(read_numeric_rows(args.csv, REQUIRED_COLUMNS, "CSV of steadyturn tyre")), args.output, args.title))


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

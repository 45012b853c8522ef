#!/usr/bin/python3
"""Measured cornering segments over a handling map, as seed 001 Figure 15.

Reads a map CSV (`steadyturn map`, or rows of `steadyturn point --format csv`:
the columns roll_deg, steer_deg, speed_kmh, radius_m, status after any `#`
comment lines) and the segments CSV of `steadyturn compare`, and draws on the
roll-steer plane the map's iso-speed lines (solid) and iso-radius lines
(dotted), the measured (roll, steer) point of each segment, labelled with its
number and measured speed, and the model's prediction at the same roll and
speed (hollow), joined to it by the steer residual.

    /usr/bin/python3 plots/plot_compare.py map.csv segments.csv -o compare.png [--title TEXT]

Bad input (a missing, empty or malformed CSV, missing columns, too few
solved map points to draw lines) is reported in one line on stderr, with
exit status 2.
"""

import argparse
import math
import sys

from plot_common import InputProblem, cell_number, pyplot, read_commented_csv, require_columns, run, save_figure

MAP_COLUMNS = ("status", "roll_deg", "steer_deg", "speed_kmh", "radius_m")
SEGMENT_COLUMNS = ("segment", "roll_deg", "speed_kmh", "steer_meas_deg", "steer_pred_deg")
# Iso-lines as in seed 001 Figures 12, 15-18: speed every 10 km/h, and the
# radii the seed labels.
SPEED_LEVELS_KMH = tuple(range(10, 200, 10))
RADIUS_LEVELS_M = (10, 15, 20, 30, 40, 50, 60, 70, 80, 90, 100)
# A triangulation needs three points; fewer cannot carry a contour.
MIN_MAP_POINTS = 3
FIGURE_SIZE_IN = (8.0, 6.0)
DPI = 120


def read_csv(path, required, what):
    """(line number, row of text) after the '#' comment lines, checked for the
    required columns (the map's status is text, its unsolved cells empty)."""
    names, rows, _ = read_commented_csv(path, what)
    require_columns(path, names, required)
    return rows


def map_points(path):
    """(roll, steer, speed, radius) of the map's solved points."""
    points = []
    for line_number, row in read_csv(path, MAP_COLUMNS, "CSV of steadyturn map"):
        if row["status"] != "solved":
            continue
        point = tuple(cell_number(row[c], path, line_number, c) for c in MAP_COLUMNS[1:])
        if all(math.isfinite(v) for v in point):
            points.append(point)
    if len(points) < MIN_MAP_POINTS:
        raise InputProblem(f"{path}: {len(points)} solved points, too few for iso-lines (need {MIN_MAP_POINTS})")
    return points


def segments(path):
    """(label, roll, measured steer, predicted steer, speed) of each segment."""
    out = []
    for line_number, row in read_csv(path, SEGMENT_COLUMNS, "CSV of steadyturn compare segments"):
        roll = cell_number(row["roll_deg"], path, line_number, "roll_deg")
        measured = cell_number(row["steer_meas_deg"], path, line_number, "steer_meas_deg")
        if not (math.isfinite(roll) and math.isfinite(measured)):
            raise InputProblem(f"{path}: segment {row['segment']}: no measured roll or steer")
        out.append((row["segment"], roll, measured,
                    cell_number(row["steer_pred_deg"], path, line_number, "steer_pred_deg"),
                    cell_number(row["speed_kmh"], path, line_number, "speed_kmh")))
    if not out:
        raise InputProblem(f"{path}: no segments")
    return out


def plot(points, measured, output, title):
    plt = pyplot()
    import matplotlib.tri as mtri

    roll, steer, speed, radius = (list(c) for c in zip(*points))
    grid = mtri.Triangulation(roll, steer)
    figure, axes = plt.subplots(figsize=FIGURE_SIZE_IN)
    speeds = axes.tricontour(grid, speed, levels=SPEED_LEVELS_KMH, colors="tab:blue", linestyles="solid",
                             linewidths=0.8)
    axes.clabel(speeds, fmt="%g km/h", fontsize=7)
    radii = axes.tricontour(grid, radius, levels=RADIUS_LEVELS_M, colors="tab:gray", linestyles="dotted",
                            linewidths=0.9)
    axes.clabel(radii, fmt="%g m", fontsize=7)
    for label, r, steer_measured, steer_predicted, v in measured:
        axes.plot([r], [steer_measured], "o", color="tab:red")
        axes.annotate(f"{label}: {v:.1f} km/h", (r, steer_measured), textcoords="offset points", xytext=(5, 5),
                      fontsize=8, color="tab:red")
        if math.isfinite(steer_predicted):
            axes.plot([r], [steer_predicted], "o", markerfacecolor="none", color="tab:red")
            axes.plot([r, r], [steer_measured, steer_predicted], color="tab:red", linewidth=0.6)
    axes.plot([], [], "o", color="tab:red", label="measured segment")
    axes.plot([], [], "o", markerfacecolor="none", color="tab:red", label="model at measured roll and speed")
    axes.plot([], [], color="tab:blue", label="speed (km/h)")
    axes.plot([], [], color="tab:gray", linestyle="dotted", label="turn radius (m)")
    axes.set_xlabel("roll angle φ (deg)")
    axes.set_ylabel("steer angle δ (deg)")
    axes.set_title(title or "Logged segments on the handling map")
    axes.grid(True, alpha=0.3)
    axes.legend(fontsize=8, loc="upper left")
    figure.tight_layout()
    save_figure(plt, figure, output, DPI)


def main(argv):
    parser = argparse.ArgumentParser(description="Plot `steadyturn compare` segments over a handling map.")
    parser.add_argument("map", help="map CSV (steadyturn map, or point --format csv rows)")
    parser.add_argument("segments", help="segments CSV written by `steadyturn compare`")
    parser.add_argument("-o", "--output", required=True, help="PNG file to write")
    parser.add_argument("--title", default="", help="plot title")
    args = parser.parse_args(argv)
    return run("plot_compare.py", lambda: plot(map_points(args.map), segments(args.segments), args.output, args.title))


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

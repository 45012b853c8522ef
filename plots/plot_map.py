#!/usr/bin/python3
"""A handling map as seed 001 draws it (Figures 12, 15-18).

Reads the CSV of `steadyturn map` (docs/map.md) and draws, over roll angle
(x) and steer angle (y):

  - one column as a colour field, with a titled colour bar;
  - solid, labelled lines of constant speed (km/h, column speed_kmh);
  - dotted, labelled lines of constant turn radius (m, column radius_m);
  - the understeer region, slip_diff_deg = lambda_r - lambda_f < 0 in a right
    turn, hatched and outlined in red (seed 001 Figure 16);
  - points without a steady turn masked (grey).

A roll x speed map (`steadyturn map --speed`, first column target_speed_kmh)
is drawn over roll (x) and speed (y, km/h) as seed 004 Figures 20-24 are
parametrised: solid labelled lines of constant steer (deg), dotted lines of
constant radius, and the countersteer region (steer_deg < 0: steer against
the turn) hatched and outlined in blue instead of the understeer region.

    /usr/bin/python3 plots/plot_map.py map.csv --color slip_diff_deg -o map.png
    /usr/bin/python3 plots/plot_map.py stiffer.csv --diff map.csv --color slip_diff_deg -o diff.png

With --diff the colour is this map's column minus the other map's on the
same grid (seed 001 Figures 17-18: +-10 % front camber stiffness against the
standard tyre); the lines are this map's. Any numeric column can be the
colour. Bad input (a missing, empty or malformed CSV, an unknown or
non-numeric column, an incomplete grid, grids that differ) is reported in one
line on stderr, with exit status 2.
"""

import argparse
import math
import sys

from plot_common import InputProblem, cell_number, pyplot, read_commented_csv, require_columns, run, save_figure

FIGURE_SIZE_IN = (8.0, 6.0)
DPI = 120
# Columns every map must have: the grid, the status and the iso-lines.
SPEED_COLUMN, RADIUS_COLUMN, SLIP_DIFF_COLUMN = "speed_kmh", "radius_m", "slip_diff_deg"
STEER_COLUMN, TARGET_SPEED_COLUMN = "steer_deg", "target_speed_kmh"
# Per kind of map: the second grid axis and the columns of its lines and region.
STEER_MAP = {"axis": STEER_COLUMN, "lines": (SPEED_COLUMN, RADIUS_COLUMN, SLIP_DIFF_COLUMN),
             "y_label": "steer angle δ (°)"}
SPEED_MAP = {"axis": TARGET_SPEED_COLUMN, "lines": (STEER_COLUMN, RADIUS_COLUMN, SLIP_DIFF_COLUMN),
             "y_label": "speed (km/h)"}
COUNTERSTEER_COLOUR = "blue"
TEXT_COLUMNS = ("status", "reason")
# Two maps are on the same grid when their angles agree to this (the CSV
# prints 15 significant digits, so equal grids print equal angles).
GRID_MATCH_TOLERANCE_DEG = 1e-9
# Number of iso-lines aimed at per quantity: enough to read values off, few
# enough to leave the colour visible.
TARGET_LINE_COUNT = 8
# "Nice" line spacings, per decade (1-2-2.5-5 steps, as chart axes use).
NICE_STEPS = (1.0, 2.0, 2.5, 5.0)
UNDERSTEER_COLOUR = "red"
# `map --stability` (docs/stability.md): colouring by a mode column also
# hatches where the largest real part of the spectrum is positive.
STABILITY_COLUMN = "largest_real_per_s"
MODE_COLUMNS = ("weave_frequency_Hz", "weave_damping_ratio", "wobble_frequency_Hz", "wobble_damping_ratio",
                "capsize_rate_per_s", STABILITY_COLUMN)
UNSTABLE_COLOUR = "black"
MASK_COLOUR = "0.85"  # grey behind the masked (unsolved) points

# Readable names for the usual colour columns; others are labelled by their
# column name, whose suffix carries the unit (docs/map.md).
LABELS = {
    "slip_diff_deg": "slip difference λr − λf (°)",
    "slip_front_deg": "front slip angle λf (°)",
    "slip_rear_deg": "rear slip angle λr (°)",
    "kinematic_steer_deg": "kinematic steer angle Δ (°)",
    "pitch_deg": "pitch angle μ (°)",
    "camber_front_deg": "front camber γf (°)",
    "load_front_N": "front load Nf (N)",
    "load_rear_N": "rear load Nr (N)",
    "lat_force_front_N": "front lateral force Ff (N)",
    "lat_force_rear_N": "rear lateral force Fr (N)",
    "steer_torque_Nm": "steer torque τ (N m)",
    "drive_torque_Nm": "drive torque (N m)",
    "drive_power_W": "drive power (W)",
    "speed_kmh": "speed (km/h)",
    "radius_m": "turn radius (m)",
    "lat_acc_g": "lateral acceleration (g)",
    "weave_damping_ratio": "weave damping ratio ζ",
    "wobble_damping_ratio": "wobble damping ratio ζ",
    "weave_frequency_Hz": "weave frequency (Hz)",
    "wobble_frequency_Hz": "wobble frequency (Hz)",
    "capsize_rate_per_s": "capsize eigenvalue (1/s)",
    STABILITY_COLUMN: "largest real part of the spectrum (1/s)",
}
UNIT_SUFFIXES = (("_deg", "°"), ("_kmh", "km/h"), ("_mps", "m/s"), ("_radps", "rad/s"), ("_Nm", "N m"),
                 ("_N", "N"), ("_m", "m"), ("_W", "W"), ("_g", "g"), ("_rel", "relative"))


def file_name(path):
    """The last part of a path, without its extension."""
    return path.rsplit("/", 1)[-1].rsplit(".", 1)[0]


def label_of(column):
    if column in LABELS:
        return LABELS[column]
    for suffix, unit in UNIT_SUFFIXES:
        if column.endswith(suffix):
            return f"{column[: -len(suffix)].replace('_', ' ')} ({unit})"
    return column.replace("_", " ")


class Map:
    """A complete roll x steer (or roll x speed) grid of one column set, read from a map CSV."""

    def __init__(self, path, colour_column, extra=()):
        self.path = path
        rows, comments, self.kind = read_rows(path, (colour_column,) + tuple(extra))
        columns = tuple(dict.fromkeys(self.kind["lines"] + (colour_column,) + tuple(extra)))
        axis = self.kind["axis"]
        self.file_name = file_name(path)
        # The bike file's name from the '# bike: PATH fnv1a64 HASH' comment (docs/map.md).
        self.bike = next((file_name(c.split()[2]) for c in comments if c.startswith("# bike:") and len(c.split()) > 2),
                         "")
        self.roll = sorted({r["roll_deg"] for r in rows})
        self.steer = sorted({r[axis] for r in rows})  # the second axis: steer, or speed
        second = "steer angles" if axis == STEER_COLUMN else "speeds"
        if len(self.roll) < 2 or len(self.steer) < 2:
            raise InputProblem(f"{path}: a map needs at least 2 roll angles and 2 {second} "
                               f"(has {len(self.roll)} x {len(self.steer)})")
        if len(rows) != len(self.roll) * len(self.steer):
            raise InputProblem(f"{path}: {len(rows)} rows do not fill a {len(self.roll)} x {len(self.steer)} "
                               f"roll x {second[:-1].replace(' angle', '')} grid")
        roll_index = {v: i for i, v in enumerate(self.roll)}
        steer_index = {v: j for j, v in enumerate(self.steer)}
        self.values = {c: [[math.nan] * len(self.roll) for _ in self.steer] for c in columns}
        seen = set()
        for r in rows:
            i, j = roll_index[r["roll_deg"]], steer_index[r[axis]]
            if (i, j) in seen:
                raise InputProblem(f"{path}: roll {r['roll_deg']:g} deg, {axis} {r[axis]:g} appears twice")
            seen.add((i, j))
            for c in columns:
                # Unsolved points carry no numbers; mask them even where the
                # column is geometric (given without a steady turn).
                self.values[c][j][i] = r[c] if r["solved"] else math.nan
        self.solved_count = sum(r["solved"] for r in rows)

    def same_grid(self, other):
        def close(a, b):
            return len(a) == len(b) and all(abs(x - y) <= GRID_MATCH_TOLERANCE_DEG for x, y in zip(a, b))
        return close(self.roll, other.roll) and close(self.steer, other.steer)


def read_rows(path, drawn_columns):
    """The data rows (after the '#' comment lines) with the grid and the columns drawn as floats,
    the comment lines and the kind of map (STEER_MAP or SPEED_MAP)."""
    what = "CSV of steadyturn map"
    names, table, comments = read_commented_csv(path, what)
    kind = SPEED_MAP if TARGET_SPEED_COLUMN in names else STEER_MAP
    axis = kind["axis"]
    columns = tuple(dict.fromkeys(kind["lines"] + tuple(drawn_columns)))
    require_columns(path, names, tuple(dict.fromkeys(("status", "roll_deg", STEER_COLUMN, axis) + kind["lines"])), what)
    unknown = [c for c in columns if c not in names]
    if unknown:
        raise InputProblem(f"{path}: unknown column '{unknown[0]}'")
    text = [c for c in columns if c in TEXT_COLUMNS]
    if text:
        raise InputProblem(f"{path}: column '{text[0]}' is text, not a number")
    rows = []
    for line_number, row in table:
        parsed = {c: cell_number(row[c], path, line_number, c) for c in ("roll_deg", axis) + tuple(columns)}
        if not (math.isfinite(parsed["roll_deg"]) and math.isfinite(parsed[axis])):
            raise InputProblem(f"{path}:{line_number}: roll_deg and {axis} must be numbers")
        parsed["solved"] = row["status"] == "solved"
        rows.append(parsed)
    if not rows:
        raise InputProblem(f"{path}: no data rows")
    return rows, comments, kind


def nice_levels(values, count=TARGET_LINE_COUNT):
    """Round iso-line values across the finite range of `values`."""
    finite = [v for row in values for v in row if math.isfinite(v)]
    if not finite:
        return []
    low, high = min(finite), max(finite)
    if high <= low:
        return [low]
    raw = (high - low) / count
    decade = 10.0 ** math.floor(math.log10(raw))
    candidates = [s * decade for s in NICE_STEPS] + [10.0 * decade]
    step = min(candidates, key=lambda c: abs(math.log(c / raw)))
    first = math.ceil(low / step) * step
    return [first + k * step for k in range(int((high - first) / step) + 1)]


def plot(main, other, column, output, title):
    plt = pyplot()
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    import numpy as np

    roll, steer = np.array(main.roll), np.array(main.steer)
    field = np.array(main.values[column])
    label = label_of(column)
    if other is not None:
        field = field - np.array(other.values[column])
        label = f"Δ {label}"
    masked = np.ma.masked_invalid(field)
    if masked.count() == 0:
        raise InputProblem(f"column {column} has no number at any solved point")

    figure, axes = plt.subplots(figsize=FIGURE_SIZE_IN)
    axes.set_facecolor(MASK_COLOUR)
    low, high = float(masked.min()), float(masked.max())
    if low < 0.0 < high:  # a signed quantity: diverging colours centred on zero
        bound = max(-low, high)
        mesh = axes.pcolormesh(roll, steer, masked, cmap="RdBu_r", vmin=-bound, vmax=bound, shading="nearest")
    else:
        mesh = axes.pcolormesh(roll, steer, masked, cmap="viridis", shading="nearest")
    bar = figure.colorbar(mesh, ax=axes)
    bar.set_label(label)

    handles = []
    speed_map = main.kind is SPEED_MAP
    first_line = (STEER_COLUMN, "solid", "°", "steer") if speed_map else (SPEED_COLUMN, "solid", "km/h", "speed")
    for column, style, unit, name in (first_line, (RADIUS_COLUMN, "dotted", "m", "turn radius")):
        levels = nice_levels(main.values[column])
        if levels:
            lines = axes.contour(roll, steer, np.ma.masked_invalid(np.array(main.values[column])), levels=levels,
                                 colors="black", linestyles=style, linewidths=1.1)
            axes.clabel(lines, fmt=f"%g {unit}", fontsize=8)
            handles.append(Line2D([], [], color="black", linestyle=style, label=f"{name} ({unit})"))

    def hatch_negative(column, hatch, colour, present, absent):
        """Hatch where `column` < 0 and outline its zero line (countersteer, understeer)."""
        values = np.ma.masked_invalid(np.array(main.values[column]))
        if values.count() > 0 and float(values.min()) < 0.0:
            floor = float(values.min()) - 1.0
            axes.contourf(roll, steer, values, levels=[floor, 0.0], colors="none", hatches=[hatch])
            axes.contour(roll, steer, values, levels=[0.0], colors=colour, linewidths=2.0, linestyles="dashed")
            handles.append(Patch(facecolor="none", edgecolor=colour, hatch=hatch, linestyle="dashed", label=present))
        else:
            handles.append(Patch(facecolor="none", edgecolor="none", label=absent))

    if speed_map:
        # Countersteer: the steer against the turn (negative in a right turn).
        hatch_negative(STEER_COLUMN, "\\\\", COUNTERSTEER_COLOUR, "countersteer (δ < 0)",
                       "no countersteer (δ ≥ 0 throughout)")
    else:
        hatch_negative(SLIP_DIFF_COLUMN, "//", UNDERSTEER_COLOUR, "understeer (λr − λf < 0)",
                       "no understeer (λr − λf ≥ 0 throughout)")
    if STABILITY_COLUMN in main.values:
        largest = np.ma.masked_invalid(np.array(main.values[STABILITY_COLUMN]))
        if largest.count() > 0 and float(largest.max()) > 0.0:
            top = float(largest.max()) + 1.0
            axes.contourf(roll, steer, largest, levels=[0.0, top], colors="none", hatches=["xx"])
            axes.contour(roll, steer, largest, levels=[0.0], colors=UNSTABLE_COLOUR, linewidths=1.5)
            handles.append(Patch(facecolor="none", edgecolor=UNSTABLE_COLOUR, hatch="xx",
                                 label="unstable (largest Re s > 0)"))
        else:
            handles.append(Patch(facecolor="none", edgecolor="none", label="stable throughout"))
    if main.solved_count < len(main.roll) * len(main.steer) or (other is not None and bool(np.isnan(field).any())):
        handles.append(Patch(facecolor=MASK_COLOUR, edgecolor="0.5", label="no steady turn"))

    axes.set_xlabel("roll angle φ (°)")
    axes.set_ylabel(main.kind["y_label"])
    if other is None:
        default_title = f"{label}\n{main.bike or main.file_name} ({main.file_name})"
    else:
        default_title = f"{label}\n{main.file_name} − {other.file_name}"
    axes.set_title(title or default_title)
    axes.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=len(handles), fontsize=8,
                frameon=False)
    figure.tight_layout()
    save_figure(plt, figure, output, DPI)


def main(argv):
    parser = argparse.ArgumentParser(description="Plot a handling map from `steadyturn map` CSV.")
    parser.add_argument("csv", help="CSV written by `steadyturn map`")
    parser.add_argument("--color", default=SLIP_DIFF_COLUMN, help="column drawn as colour (default: %(default)s)")
    parser.add_argument("--diff", metavar="OTHER_CSV", help="colour this map's column minus OTHER_CSV's")
    parser.add_argument("-o", "--output", required=True, help="PNG file to write")
    parser.add_argument("--title", default="", help="plot title (default: the column and file names)")
    args = parser.parse_args(argv)

    def body():
        extra = (STABILITY_COLUMN,) if args.color in MODE_COLUMNS else ()
        main_map = Map(args.csv, args.color, extra)
        other = None
        if args.diff:
            other = Map(args.diff, args.color, extra)
            if main_map.kind is not other.kind or not main_map.same_grid(other):
                second = "steer" if main_map.kind is STEER_MAP else "speed"
                raise InputProblem(f"{args.diff}: its roll x {second} grid differs from {args.csv}'s")
        plot(main_map, other, args.color, args.output, args.title)

    return run("plot_map.py", body)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

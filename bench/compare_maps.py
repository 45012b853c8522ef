#!/usr/bin/env python3
"""Compares two map CSVs of the same grid, row by row (issue 12 item 3: a
speed-up may change numbers within 1e-13 relative, never a status or reason).

  bench/compare_maps.py before.csv after.csv [--tolerance 1e-13]

Prints the rows whose status or reason differ (there must be none), and per
numeric column the largest relative difference |a − b| / max(|a|, |b|) over
the rows where both have a number, with the row where it occurs. Columns
that are solver effort or round-off by nature are reported apart and not
judged: the iteration counters, the residual norm and the balance checks
(each a sum of round-off, whose value changes wholly when the last bits of
the solution do). A number that is present in one file and empty in the
other counts as a difference. Exit status 0 when no status or reason differs
and every judged column is within --tolerance, 1 otherwise, 2 on bad input.
"""

import argparse
import csv
import sys

# Effort and round-off columns: compared in absolute terms, not judged.
NOT_JUDGED = {"iterations", "residual_evaluations", "residual_norm", "check_force_rel",
              "check_moment_rel", "check_power_rel", "check_steer_torque_Nm",
              "check_relative_equilibrium"}
LABELS = {"status", "reason"}


def read(path):
    try:
        with open(path, newline="") as f:
            rows = [line for line in f if not line.startswith("#")]
    except OSError as e:
        sys.exit(f"compare_maps: {path}: {e.strerror}")
    table = list(csv.reader(rows))
    if not table:
        sys.exit(f"compare_maps: {path}: no header line")
    return table[0], table[1:]


def number(text):
    if text == "":
        return None
    try:
        return float(text)
    except ValueError:
        return text


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("before")
    parser.add_argument("after")
    parser.add_argument("--tolerance", type=float, default=1e-13)
    args = parser.parse_args()
    header_a, rows_a = read(args.before)
    header_b, rows_b = read(args.after)
    if header_a != header_b:
        print("compare_maps: the headers differ", file=sys.stderr)
        sys.exit(2)
    if len(rows_a) != len(rows_b):
        print(f"compare_maps: {len(rows_a)} rows against {len(rows_b)}", file=sys.stderr)
        sys.exit(2)
    status_col = header_a.index("status")
    reason_col = header_a.index("reason")
    label_diffs = 0
    worst = {name: (0.0, -1) for name in header_a if name not in LABELS}
    presence = {name: 0 for name in header_a}
    for k, (a, b) in enumerate(zip(rows_a, rows_b)):
        if a[status_col] != b[status_col] or a[reason_col] != b[reason_col]:
            label_diffs += 1
            if label_diffs <= 20:
                print(f"row {k + 1}: {a[status_col]}/{a[reason_col]} against {b[status_col]}/{b[reason_col]}"
                      f" (roll {a[header_a.index('roll_deg')]})")
        for j, name in enumerate(header_a):
            if name in LABELS:
                continue
            x, y = number(a[j]), number(b[j])
            if (x is None) != (y is None):
                presence[name] += 1
                continue
            if x is None or isinstance(x, str) or isinstance(y, str):
                continue
            if name in NOT_JUDGED:
                diff = abs(x - y)
            else:
                scale = max(abs(x), abs(y))
                diff = abs(x - y) / scale if scale > 0.0 else 0.0
            if diff > worst[name][0]:
                worst[name] = (diff, k + 1)
    print(f"rows: {len(rows_a)}; status or reason differ: {label_diffs}")
    failed = label_diffs > 0
    overall = (0.0, "", -1)
    for name, (diff, row) in worst.items():
        judged = name not in NOT_JUDGED
        mark = ""
        if judged and (diff > args.tolerance or presence[name] > 0):
            failed = True
            mark = "  <-- beyond tolerance"
        if judged and diff > overall[0]:
            overall = (diff, name, row)
        kind = "rel" if judged else "abs, not judged"
        extra = f", present in one file only: {presence[name]}" if presence[name] else ""
        if diff > 0.0 or presence[name]:
            print(f"  {name}: {diff:.3g} ({kind}) at row {row}{extra}{mark}")
    print(f"largest relative difference of a judged column: {overall[0]:.3g} ({overall[1]}, row {overall[2]})")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()

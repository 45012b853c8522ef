"""Shared pieces of the plot scripts: reading steadyturn CSV, writing the
figure, and reporting bad input in one line with exit status 2.

Import from a script in this folder (`import plot_common`); Python puts the
script's folder on sys.path.
"""

import csv
import math
import sys

EXIT_BAD_INPUT = 2


class InputProblem(Exception):
    """Bad input, reported in one line."""


def read_numeric_rows(path, columns, what="CSV"):
    """The rows of a CSV as dicts {column: float} for `columns`, which must all
    be present; a missing, empty or malformed file is an InputProblem."""
    try:
        with open(path, newline="", encoding="utf-8") as handle:
            reader = csv.DictReader(handle)
            if reader.fieldnames is None:
                raise InputProblem(f"{path}: empty file (expected a {what})")
            missing = [c for c in columns if c not in reader.fieldnames]
            if missing:
                raise InputProblem(f"{path}: missing column(s) {', '.join(missing)}")
            rows = []
            for line_number, row in enumerate(reader, start=2):
                try:
                    rows.append({c: float(row[c]) for c in columns})
                except (TypeError, ValueError):
                    raise InputProblem(f"{path}:{line_number}: malformed row (expected numbers in "
                                       f"{', '.join(columns)})") from None
    except OSError as error:
        raise InputProblem(f"{path}: {error.strerror}") from None
    except (csv.Error, UnicodeDecodeError) as error:
        raise InputProblem(f"{path}: malformed CSV ({error})") from None
    if not rows:
        raise InputProblem(f"{path}: no data rows")
    return rows


def read_commented_csv(path, what):
    """A steadyturn CSV whose header may follow '#' comment lines (maps,
    segments): (fieldnames, [(line_number, row of text)], comment lines).
    Rows with too few or too many cells are an InputProblem."""
    try:
        with open(path, newline="", encoding="utf-8") as handle:
            numbered = list(enumerate(handle, start=1))
    except OSError as error:
        raise InputProblem(f"{path}: {error.strerror}") from None
    except UnicodeDecodeError as error:
        raise InputProblem(f"{path}: malformed CSV ({error})") from None
    lines = [(n, line) for n, line in numbered if not line.startswith("#")]
    comments = [line for _, line in numbered if line.startswith("#")]
    if not lines or not lines[0][1].strip():
        raise InputProblem(f"{path}: empty file (expected a {what})")
    try:
        reader = csv.DictReader(line for _, line in lines)
        names = reader.fieldnames or []
        rows = []
        for (line_number, _), row in zip(lines[1:], reader):
            if None in row or any(v is None for v in row.values()):
                raise InputProblem(f"{path}:{line_number}: malformed row ({len(names)} columns expected)")
            rows.append((line_number, row))
    except csv.Error as error:
        raise InputProblem(f"{path}: malformed CSV ({error})") from None
    return names, rows, comments


def require_columns(path, names, columns, what=None):
    """An InputProblem naming the columns missing from `names`, if any."""
    missing = [c for c in columns if c not in names]
    if missing:
        expected = f" (expected a {what})" if what else ""
        raise InputProblem(f"{path}: missing column(s) {', '.join(missing)}{expected}")


def cell_number(text, path, line_number, column):
    """A CSV cell as a float; empty cells (no number for the point) are NaN."""
    if text is None or text == "":
        return math.nan
    try:
        return float(text)
    except ValueError:
        raise InputProblem(f"{path}:{line_number}: column {column}: expected a number, got '{text}'") from None


def pyplot():
    """matplotlib.pyplot on the file-only Agg backend."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def save_figure(plt, figure, output, dpi):
    """Writes the figure as PNG and closes it; a failure is an InputProblem."""
    try:
        figure.savefig(output, dpi=dpi)
    except OSError as error:
        raise InputProblem(f"{output}: cannot write ({error.strerror})") from None
    finally:
        plt.close(figure)


def run(program, body):
    """Calls body(); reports an InputProblem as `PROGRAM: error: ...` on stderr
    and returns the exit status."""
    try:
        body()
    except InputProblem as problem:
        print(f"{program}: error: {problem}", file=sys.stderr)
        return EXIT_BAD_INPUT
    return 0

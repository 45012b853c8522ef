"""Shared pieces of the plot scripts: reading steadyturn CSV, writing the
figure, and reporting bad input in one line with exit status 2.

Import from a script in this folder (`import plot_common`); Python puts the
script's folder on sys.path.
"""

import csv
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

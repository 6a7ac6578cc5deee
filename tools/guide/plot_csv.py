#!/usr/bin/python3
"""Draws columns of a `leme-cli run --record` CSV against time, for the user guide (docs/guide/).

    tools/guide/plot_csv.py RUN.csv OUT.png --columns 'Monitor.Mon_Y_SunDetError' \
        [--columns 'CSSAsbShadow.CSS_Y_Currents[0]' ...] [--title TEXT] [--ylabel TEXT] \
        [--scale FACTOR] [--from T0] [--to T1]

A column is a CSV header, or a prefix that selects every column starting with it (a whole array:
'CSSAsbShadow.CSS_Y_Currents'). --scale multiplies the values (for instance 57.2957795 for rad to
degrees). Uses Debian's python3-matplotlib, drawn without a display (Agg).
"""
import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    with open(path, newline="") as handle:
        rows = list(csv.reader(handle))
    if not rows:
        sys.exit(f"{path}: empty file")
    return rows[0], rows[1:]


def select(header, wanted, path):
    chosen = []
    for name in wanted:
        matches = [i for i, column in enumerate(header) if column == name or column.startswith(name + "[")]
        if not matches:
            sys.exit(f"{path}: no column {name!r} (the header has {', '.join(header[1:6])}, ...)")
        chosen += matches
    return chosen


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    parser.add_argument("csv")
    parser.add_argument("png")
    parser.add_argument("--columns", action="append", required=True)
    parser.add_argument("--title", default="")
    parser.add_argument("--ylabel", default="")
    parser.add_argument("--scale", type=float, default=1.0)
    parser.add_argument("--from", dest="start", type=float, default=None)
    parser.add_argument("--to", dest="end", type=float, default=None)
    args = parser.parse_args()

    header, rows = read_csv(args.csv)
    columns = select(header, args.columns, args.csv)
    times, series = [], {c: [] for c in columns}
    for line, row in enumerate(rows, start=2):
        try:
            t = float(row[0])
        except (ValueError, IndexError):
            sys.exit(f"{args.csv}:{line}: time: not a number")
        if (args.start is not None and t < args.start) or (args.end is not None and t > args.end):
            continue
        times.append(t)
        for c in columns:
            series[c].append(float(row[c]) * args.scale)

    figure, axes = plt.subplots(figsize=(8, 3.6), dpi=100)
    for c in columns:
        axes.plot(times, series[c], label=header[c], linewidth=1.2)
    axes.set_xlabel("time (s)")
    axes.set_ylabel(args.ylabel)
    axes.set_title(args.title)
    axes.grid(True, alpha=0.3)
    if len(columns) > 1:
        axes.legend(fontsize="small", ncol=2)
    figure.tight_layout()
    figure.savefig(args.png)


if __name__ == "__main__":
    main()

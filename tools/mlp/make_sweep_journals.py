#!/usr/bin/python3
"""Writes the sweeps of thesis Table 6.8 for scenarios/algorithm-experiment.

Each journal is a series of experiments. An experiment sets the elevation mask (0, 20 or 30
deg) and the injected albedo (none, or 300 W/m^2 from the Earth side, body +Z, where the nadir
pointing spacecraft sees the Earth), resets the worst-error monitor, then forces the true Sun
direction (Sun_J2BF's output, which the CSS and the monitor read) to one direction after another,
one per 0.1 s cycle. The worst error of the experiment is Worst.Worst_Y_MaxErrorDeg just before
the next reset (tests/python/test_algorithm_experiment.cpp reads it so).

least-squares.journal: the least squares (SunDet, and PySunDet beside it with the same mask),
200 directions spread over the sphere, masks x albedo. mlp.journal: the network, on 200 of the
day's directions it was not trained on (nadir-day-directions.txt) with and without albedo, and
on the 200 of the sphere.

    /usr/bin/python3 tools/mlp/make_sweep_journals.py
"""
import math
import os

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FOLDER = os.path.join(ROOT, "scenarios", "algorithm-experiment")
COUNT = 200
START_TENTHS = 300  # 30 s: the slew to nadir is over


def sphere(n):
    """n directions spread evenly over the sphere (a Fibonacci lattice)."""
    golden = math.pi * (3 - math.sqrt(5))
    points = []
    for i in range(n):
        z = 1 - 2 * (i + 0.5) / n
        r = math.sqrt(1 - z * z)
        points.append((r * math.cos(golden * i), r * math.sin(golden * i), z))
    return points


def nadir_day(n):
    with open(os.path.join(FOLDER, "nadir-day-directions.txt")) as f:
        rows = [tuple(float(v) for v in line.split()) for line in f if not line.startswith("#")]
    step = len(rows) / n
    return [rows[int(i * step)] for i in range(n)]


def seconds(tenths):
    return f"{tenths // 10}.{tenths % 10}"


def vector(v):
    return "[" + ",".join(repr(round(x, 12)) for x in v) + "]"


def journal(title, algorithm, experiments, mask_fields):
    lines = [f"# {title} (tools/mlp/make_sweep_journals.py writes this file)",
             "# time_s  command  path  value",
             f"0.0 set SunSelect.SunSel_P_Algorithm {algorithm}",
             "0.0 force SunIrradiance.SunIrr_Y_Irradiance 1361"]
    t = START_TENTHS
    for name, mask_deg, albedo, directions in experiments:
        lines.append(f"# experiment: {name}")
        for field in mask_fields:
            lines.append(f"{seconds(t)} set {field} {repr(math.radians(mask_deg))}")
        lines.append(f"{seconds(t)} force Albedo_J2BF.FrameRot_Y_Vector_B {vector(albedo)}")
        lines.append(f"{seconds(t)} trigger Worst.Reset")
        for d in directions:
            lines.append(f"{seconds(t)} force Sun_J2BF.FrameRot_Y_Vector_B {vector(d)}")
            t += 1
        t += 10  # a second between experiments
    return "\n".join(lines) + "\n"


def main():
    none, earth = (0.0, 0.0, 0.0), (0.0, 0.0, 300.0)
    grid = sphere(COUNT)
    least = [(f"mask {m} deg, {'albedo 300 W/m^2' if a is earth else 'no albedo'}", m, a, grid)
             for m in (0, 20, 30) for a in (none, earth)]
    with open(os.path.join(FOLDER, "least-squares.journal"), "w") as f:
        f.write(journal("Table 6.8, least squares: masks 0/20/30 deg x albedo off/on",
                        "LeastSquares", least,
                        ["SunDet.SunDet_P_MinElevation", "PySunDet.PySun_P_MinElevation"]))
    day = nadir_day(COUNT)
    mlp = [("inside the training region, no albedo", 0, none, day),
           ("inside the training region, albedo 300 W/m^2", 0, earth, day),
           ("the whole sphere, no albedo", 0, none, grid)]
    with open(os.path.join(FOLDER, "mlp.journal"), "w") as f:
        f.write(journal("Table 6.8, the MLP: inside and outside its training region", "MLP",
                        mlp, []))


if __name__ == "__main__":
    main()

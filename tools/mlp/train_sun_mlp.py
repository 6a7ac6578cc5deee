#!/usr/bin/python3
"""Trains the Sun determination MLP of thesis 6.10 and writes its weights to resources/mlp/.

The thesis: "a multi-layer perceptron network containing 50 units in a single hidden layer ...
trained with the backpropagation algorithm using a training set of 860 CSS currents, randomly
selected from a simulation of the spacecraft pointing to the Nadir from one day simulation".
So: one day of the baseline (nadir pointing after its first 20 s slew), the wings casting no
shadow and the Earth's albedo left out as in scenarios/algorithm-experiment, recorded every 10 s;
860 samples in full sunlight drawn at random (seed 8); an 8-50-3 network, tanh hidden units, trained by
backpropagation (full batch, Adam) on the true Sun direction in the body frame, inputs and
targets mapped onto [-1, 1] over the training set as MATLAB's toolbox does by default.

    /usr/bin/python3 tools/mlp/train_sun_mlp.py --leme-cli build/release/app/leme-cli

writes resources/mlp/sun_det_mlp.txt (the format is in resources/mlp/README.md) and
scenarios/algorithm-experiment/nadir-day-directions.txt, some 400 true Sun directions of the
day's samples in full sunlight that were not drawn for training (the sweeps' "inside the training region").
The recording takes about a minute; --csv reuses one.
"""
import argparse
import csv
import os
import subprocess
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SENSORS = 8
HIDDEN = 50
SAMPLES = 860


def record(leme_cli, path):
    fields = "CSSAsbShadow.CSS_Y_Currents,Sun_J2BF.FrameRot_Y_Vector_B"
    subprocess.run([leme_cli, "run", os.path.join(ROOT, "scenarios", "baseline"),
                    "--until", "86400", "--every", "10", "--record", path, "--fields", fields,
                    "--set", "CSSAsbShadow.CSS_P_PanelShadows=false",
                    "--force", "CSSAsbShadow.CSS_U_SensorAlbedo=[0,0,0,0,0,0,0,0]"],
                   check=True)


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    t = np.array([float(r["time"]) for r in rows])
    currents = np.array([[float(r[f"CSSAsbShadow.CSS_Y_Currents[{i}]"]) for i in range(SENSORS)]
                         for r in rows])
    sun = np.array([[float(r[f"Sun_J2BF.FrameRot_Y_Vector_B[{i}]"]) for i in range(3)]
                    for r in rows])
    return t, currents, sun / np.linalg.norm(sun, axis=1, keepdims=True)


def train(x, y, epochs, seed):
    """Backpropagation of the squared error, full batch, Adam steps."""
    rng = np.random.default_rng(seed)
    params = [rng.normal(0, 1 / np.sqrt(SENSORS), (HIDDEN, SENSORS)), np.zeros(HIDDEN),
              rng.normal(0, 1 / np.sqrt(HIDDEN), (3, HIDDEN)), np.zeros(3)]
    m = [np.zeros_like(p) for p in params]
    v = [np.zeros_like(p) for p in params]
    rate, beta1, beta2 = 3e-3, 0.9, 0.999
    for epoch in range(1, epochs + 1):
        w1, b1, w2, b2 = params
        h = np.tanh(x @ w1.T + b1)
        out = h @ w2.T + b2
        e = out - y                       # d(0.5 sum e^2)/d out
        gw2, gb2 = e.T @ h, e.sum(0)
        dh = (e @ w2) * (1 - h * h)
        gw1, gb1 = dh.T @ x, dh.sum(0)
        for k, g in enumerate((gw1, gb1, gw2, gb2)):
            m[k] = beta1 * m[k] + (1 - beta1) * g
            v[k] = beta2 * v[k] + (1 - beta2) * g * g
            params[k] -= rate * (m[k] / (1 - beta1 ** epoch)) / (
                np.sqrt(v[k] / (1 - beta2 ** epoch)) + 1e-8)
    return params


def minmax(values):
    """The map of each column onto [-1, 1] over the training set: scale, offset."""
    low, high = values.min(axis=0), values.max(axis=0)
    span = np.where(high > low, high - low, 1.0)
    return 2.0 / span, -2.0 * low / span - 1.0


def train_scaled(x, y, epochs, seed):
    """Trains on inputs and targets mapped onto [-1, 1] (MATLAB's mapminmax, the default of the
    toolbox the thesis used), then folds both maps into the weights, so the network reads the
    currents and gives the direction as they are. The Sun's body Y component barely moves over
    a day of nadir pointing, so its map is steep: outside that band the network's Y stays where
    it was trained, and the direction is far off (thesis: "almost 89 degrees")."""
    sx, cx = minmax(x)
    sy, cy = minmax(y)
    w1, b1, w2, b2 = train(x * sx + cx, y * sy + cy, epochs, seed)
    return [w1 * sx, w1 @ cx + b1, w2 / sy[:, None], (b2 - cy) / sy]


def evaluate(params, x):
    w1, b1, w2, b2 = params
    out = np.tanh(x @ w1.T + b1) @ w2.T + b2
    return out / np.linalg.norm(out, axis=1, keepdims=True)


def angles_deg(a, b):
    return np.degrees(np.arccos(np.clip(np.sum(a * b, axis=1), -1.0, 1.0)))


def write_weights(params, path, note):
    with open(path, "w") as f:
        f.write("# Sun determination MLP of thesis 6.10, written by tools/mlp/train_sun_mlp.py\n")
        f.write("# s = normalise(W2 tanh(W1 x + b1) + b2), x = CSS1..CSS8 currents / max current\n")
        for line in note:
            f.write(f"# {line}\n")
        for name, p in zip(("W1", "b1", "W2", "b2"), params):
            rows = p if p.ndim == 2 else p[None, :]
            f.write(f"{name} {rows.shape[0]} {rows.shape[1]}\n")
            for row in rows:
                f.write(" ".join(repr(float(v)) for v in row) + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--leme-cli", default=os.path.join(ROOT, "build", "release", "app",
                                                           "leme-cli"))
    parser.add_argument("--csv", help="a recording made before (skips the run)")
    parser.add_argument("--epochs", type=int, default=20000)
    parser.add_argument("--out", default=os.path.join(ROOT, "resources", "mlp",
                                                      "sun_det_mlp.txt"))
    args = parser.parse_args()
    path = args.csv or "/tmp/leme-mlp-day.csv"
    if not args.csv:
        record(args.leme_cli, path)
    t, currents, sun = read(path)
    # Nadir pointing (after the slew) and in full sunlight: the brightest sensor's current is
    # its cosine law's under the whole Sun (in the penumbra it is less, a scale the network
    # cannot know).
    brightest = currents.argmax(axis=1)
    k = 1.0 / np.sqrt(3.0)
    normals = np.array([[-k if i & 4 else k, -k if i & 2 else k, -k if i & 1 else k]
                        for i in range(SENSORS)])
    expected = np.sum(normals[brightest] * sun, axis=1)
    whole_sun = currents[np.arange(len(t)), brightest] > 0.999 * expected
    usable = np.flatnonzero((t >= 60) & (expected > 0.5) & whole_sun)
    rng = np.random.default_rng(8)
    chosen = np.sort(rng.choice(usable, SAMPLES, replace=False))
    rest = np.setdiff1d(usable, chosen)
    params = train_scaled(currents[chosen], sun[chosen], args.epochs, seed=50)
    fit = angles_deg(evaluate(params, currents[chosen]), sun[chosen])
    held = angles_deg(evaluate(params, currents[rest]), sun[rest])
    residual = evaluate(params, currents[chosen]) - sun[chosen]
    note = [f"trained on {SAMPLES} of {len(usable)} samples in full sunlight of one day of nadir pointing "
            f"(10 s apart), {args.epochs} epochs",
            f"sum of squared errors {np.sum(residual ** 2):.4g}; error on the training set: "
            f"mean {fit.mean():.3f} deg, worst {fit.max():.3f} deg; on the other "
            f"{len(rest)} samples: worst {held.max():.3f} deg"]
    write_weights(params, args.out, note)
    directions = os.path.join(ROOT, "scenarios", "algorithm-experiment",
                              "nadir-day-directions.txt")
    with open(directions, "w") as f:
        f.write("# True Sun directions (body frame) of a day of nadir pointing, full sunlight, not in the\n"
                "# MLP's training set (tools/mlp/train_sun_mlp.py); x y z a line\n")
        for s in sun[rest[::max(1, len(rest) // 400)]]:  # some 400, spread over the day
            f.write(" ".join(repr(float(v)) for v in s) + "\n")
    print("\n".join(note), file=sys.stderr)


if __name__ == "__main__":
    main()

"""Sun determination by the multilayer perceptron of thesis 6.10, in numpy.

The network of resources/mlp/sun_det_mlp.txt (tools/mlp/train_sun_mlp.py), evaluated as the
native SunDetMLP evaluates it: s = normalise(W2 tanh(W1 x + b1) + b2), x the currents over the
maximum current. The two agree to 1e-9 (tests/python/test_sun_det_mlp.cpp).
"""
import os

import numpy as np

WEIGHTS = os.path.join(os.path.dirname(__file__), "..", "..", "resources", "mlp",
                       "sun_det_mlp.txt")


def read_weights(path):
    """W1, b1, W2, b2 from the text format of resources/mlp/README.md."""
    lines = [line.split("#")[0].split() for line in open(path)]
    lines = [words for words in lines if words]
    matrices, i = {}, 0
    for name in ("W1", "b1", "W2", "b2"):
        head, rows, cols = lines[i][0], int(lines[i][1]), int(lines[i][2])
        if head != name:
            raise ValueError(f"{path}: expected {name}, got {head}")
        matrices[name] = np.array([[float(v) for v in lines[i + 1 + r]] for r in range(rows)])
        i += 1 + rows
    return matrices["W1"], matrices["b1"][0], matrices["W2"], matrices["b2"][0]


W1, B1, W2, B2 = read_weights(WEIGHTS)

FIELDS = {
    "PyMLP_U_Currents": {"type": "double[8]", "unit": "mA",
                         "description": "CSS1..CSS8 currents (CSSAsbShadow.CSS_Y_Currents)"},
    "PyMLP_P_MaxCurrent": {"type": "double", "unit": "mA", "min": 1e-6, "default": 1.0,
                           "description": "the currents are divided by it before the network"},
    "PyMLP_P_CurrentThreshold": {"type": "double", "unit": "mA", "min": 0.0, "default": 1e-3,
                                 "description": "with no current above it the vector is held"},
    "PyMLP_Y_SunVector_B": {"type": "vector3", "state": True, "default": [1.0, 0.0, 0.0],
                            "description": "unit vector to the Sun, body frame"},
    "PyMLP_Y_Valid": {"type": "bool", "description": "a sensor is lit: this cycle's vector"},
}
_ALL = ["PyMLP_U_Currents", "PyMLP_P_MaxCurrent", "PyMLP_P_CurrentThreshold"]
DEPENDS = {"PyMLP_Y_SunVector_B": _ALL, "PyMLP_Y_Valid": _ALL}


def step(f):
    """determine the Sun vector from the CSS currents"""
    f.PyMLP_Y_Valid = False
    if not np.any(f.PyMLP_U_Currents > f.PyMLP_P_CurrentThreshold):
        return
    x = f.PyMLP_U_Currents / f.PyMLP_P_MaxCurrent
    sun = W2 @ np.tanh(W1 @ x + B1) + B2
    norm = np.linalg.norm(sun)
    if norm > 0.0:
        f.PyMLP_Y_SunVector_B[:] = sun / norm
        f.PyMLP_Y_Valid = True


ENTRY_POINTS = {"Step": step}

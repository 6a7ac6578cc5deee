"""Sun determination by least squares over the lit coarse Sun sensors, in numpy.

The baseline's SunDet (models/obc/flight/sun_determination.c) as the script of thesis 6.10: the
same algorithm, here to be edited while the simulation runs. Save the file and the new code
comes in between two instants; PySun_P_MinElevation is the elevation mask (Table 6.8).
"""
import numpy as np

K = 1.0 / np.sqrt(3.0)
# CSS1..CSS8 at the platform cube's outward diagonals: +X+Y+Z, +X+Y-Z, +X-Y+Z, ... -X-Y-Z.
BORESIGHTS = np.array([[-K if i & 4 else K, -K if i & 2 else K, -K if i & 1 else K]
                       for i in range(8)])

FIELDS = {
    "PySun_U_Currents": {"type": "double[8]", "unit": "mA",
                         "description": "CSS1..CSS8 currents (CSSAsbShadow.CSS_Y_Currents)"},
    "PySun_P_MaxCurrent": {"type": "double", "unit": "mA", "min": 1e-6, "default": 1.0,
                           "description": "sensor current at normal incidence"},
    "PySun_P_CurrentThreshold": {"type": "double", "unit": "mA", "min": 0.0, "default": 1e-3,
                                 "description": "a sensor with no more current is dark"},
    "PySun_P_MinElevation": {"type": "double", "unit": "rad", "min": 0.0, "max": np.pi / 2,
                             "description": "elevation mask: sensors that see the Sun lower "
                                            "over their plane are left out"},
    "PySun_Y_SunVector_B": {"type": "vector3", "state": True, "default": [1.0, 0.0, 0.0],
                            "description": "unit vector to the Sun, body frame (held while dark)"},
    "PySun_Y_Valid": {"type": "bool", "description": "a lit sensor: the vector is this cycle's"},
    "PySun_Y_SensorsUsed": {"type": "int32", "min": 0, "max": 8,
                            "description": "lit sensors that entered the least squares"},
}
_LIT = ["PySun_U_Currents", "PySun_P_MaxCurrent", "PySun_P_CurrentThreshold",
        "PySun_P_MinElevation"]
DEPENDS = {"PySun_Y_SunVector_B": _LIT, "PySun_Y_Valid": _LIT, "PySun_Y_SensorsUsed": _LIT}


def solve3(a, b):
    """a s = b by Cramer's rule, as the flight code; None when a is near singular."""
    c0, c1, c2 = a[:, 0], a[:, 1], a[:, 2]
    det = c0 @ np.cross(c1, c2)
    if not abs(det) > 1e-6:
        return None
    return np.array([b @ np.cross(c1, c2), c0 @ np.cross(b, c2), c0 @ np.cross(c1, b)]) / det


def two_sensor_solution(n1, y1, n2, y2):
    g = n1 @ n2
    det = 1.0 - g * g
    if not det > 1e-6:
        return n1 * y1 + n2 * y2
    return n1 * ((y1 - g * y2) / det) + n2 * ((y2 - g * y1) / det)


def step(f):
    """determine the Sun vector from the CSS currents"""
    y = f.PySun_U_Currents / f.PySun_P_MaxCurrent
    lit = (f.PySun_U_Currents > f.PySun_P_CurrentThreshold) & \
          (y >= np.sin(f.PySun_P_MinElevation))
    normals, ratios = BORESIGHTS[lit], y[lit]
    sun = None
    if len(ratios) >= 3:
        sun = solve3(normals.T @ normals, normals.T @ ratios)
    if sun is None and len(ratios) >= 2:
        first, second = np.argsort(-ratios, kind="stable")[:2]
        sun = two_sensor_solution(normals[first], ratios[first], normals[second], ratios[second])
    if sun is None and len(ratios) == 1:
        sun = normals[0]
    f.PySun_Y_SensorsUsed = len(ratios)
    norm = np.linalg.norm(sun) if sun is not None else 0.0
    f.PySun_Y_Valid = bool(norm > 0.0)
    if f.PySun_Y_Valid:
        f.PySun_Y_SunVector_B[:] = sun / norm


ENTRY_POINTS = {"Step": step}

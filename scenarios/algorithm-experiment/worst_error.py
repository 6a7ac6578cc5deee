"""The worst Sun determination error seen: a running maximum of Monitor.Mon_Y_SunDetError.

Thesis 6.10 reads Table 6.8 off such a monitor. Trigger Worst.Reset between two experiments.
"""
import math

FIELDS = {
    "Worst_U_Error": {"type": "double", "unit": "rad",
                      "description": "the error to watch (Monitor.Mon_Y_SunDetError)"},
    "Worst_Y_MaxError": {"type": "double", "unit": "rad", "state": True,
                         "description": "the largest error since the last reset"},
    "Worst_Y_MaxErrorDeg": {"type": "double", "unit": "deg",
                            "description": "the same in degrees, as Table 6.8 gives it"},
    "Worst_Y_Samples": {"type": "int64", "state": True,
                        "description": "errors seen since the last reset"},
}
DEPENDS = {"Worst_Y_MaxError": ["Worst_U_Error"], "Worst_Y_MaxErrorDeg": ["Worst_U_Error"],
           "Worst_Y_Samples": ["Worst_U_Error"]}


def step(f):
    """take the error into the running maximum"""
    f.Worst_Y_MaxError = max(f.Worst_Y_MaxError, f.Worst_U_Error)
    f.Worst_Y_MaxErrorDeg = math.degrees(f.Worst_Y_MaxError)
    f.Worst_Y_Samples += 1


def reset(f):
    """start a new maximum"""
    f.Worst_Y_MaxError = 0.0
    f.Worst_Y_MaxErrorDeg = 0.0
    f.Worst_Y_Samples = 0


ENTRY_POINTS = {"Step": step, "Reset": reset}

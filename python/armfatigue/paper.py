"""The paper's printed numbers and the drilling case's settings.

Ma, Chablat, Bennis, Zhang, Guillaume (2010), Virtual and Physical Prototyping
5(3), Tables 5 and 6, with the misprints corrected that recomputing the paper's
own numbers shows (docs/model.md): Table 6's header is
-2σ, -σ, 0, +σ, +2σ (printed -2σ, -σ, 0, -2σ, +2σ) and its recovery rows are, in
order, 3.5 kg shoulder, 3.5 kg elbow, 2.5 kg shoulder, 2.5 kg elbow (printed
3.5 kg shoulder, 3.5 kg shoulder, 2.5 kg elbow, 2.5 kg elbow).
"""

from __future__ import annotations

import math

BODY_MASS = 70.0  # kg (Table 5)
BODY_HEIGHT = 1.70  # m (Table 5)
GRAVITY = 9.81  # m/s2
TOOL_OFFSET = 0.02  # m: tool centre of mass beyond the wrist on the forearm axis (reproduces Table 5's torques)
THRUST = 24.525  # N: 5 kg x 9.81 / 2, one arm (reproduces Table 5's torques)
K_PER_MIN = 1.0  # fatigue rate k (Table 1)
R_PER_MIN = 2.4  # recovery rate R (Table 1)
WORK = 30.0  # s per hole (Sec. 4.1)
RECOVERY_FRACTION = 0.99  # Table 6: recovery to 99 % of Γmax
LOADS = (2.5, 3.5)  # kg, one arm
Z_VALUES = (-2.0, -1.0, 0.0, 1.0, 2.0)
JOINTS = ("shoulder", "elbow")
Q1_DRILL = math.radians(-30.0)  # Table 5: Δq1 = -30° (shoulder flexed 30°)
Q4_DRILL = math.radians(-90.0)  # Table 5: Δq4 = -90° (elbow flexed 90°)

# Table 5
STRENGTH = {"shoulder": (75.620, 17.476), "elbow": (75.141, 18.470)}  # mean, SD [N.m]
TORQUE = {2.5: {"shoulder": 23.043, "elbow": 7.394}, 3.5: {"shoulder": 26.873, "elbow": 9.672}}  # |Γ1|, |Γ4|

# Table 6, by (load, joint), columns z = -2..+2
ENDURANCE = {
    (2.5, "shoulder"): (60.155, 140.125, 233.984, 338.456, 451.520),
    (2.5, "elbow"): (509.083, 936.582, 1413.831, 1928.300, 2472.535),
    (3.5, "shoulder"): (37.623, 100.198, 174.683, 258.268, 349.221),
    (3.5, "elbow"): (325.501, 621.517, 955.564, 1318.062, 1703.315),
}
U30 = {
    (2.5, "shoulder"): (0.283, 0.198, 0.152, 0.124, 0.104),
    (2.5, "elbow"): (0.097, 0.065, 0.049, 0.039, 0.033),
    (3.5, "shoulder"): (0.330, 0.231, 0.178, 0.144, 0.122),
    (3.5, "elbow"): (0.127, 0.085, 0.064, 0.052, 0.043),
}
HOLES = {2.5: (2, 5, 8, 11, 15), 3.5: (1, 3, 6, 9, 11)}
RECOVERY = {
    (3.5, "shoulder"): (83.542, 75.758, 69.815, 65.011, 60.981),
    (3.5, "elbow"): (61.945, 52.576, 45.774, 40.432, 36.033),
    (2.5, "shoulder"): (80.243, 72.301, 66.270, 61.412, 57.343),
    (2.5, "elbow"): (55.584, 46.101, 39.240, 33.863, 29.439),
}
# how the paper labels the recovery rows (misprinted), in the order above
RECOVERY_PRINTED_LABELS = {
    (3.5, "shoulder"): "3.5 kg Shoulder",
    (3.5, "elbow"): "3.5 kg Shoulder",
    (2.5, "shoulder"): "2.5 kg Elbow",
    (2.5, "elbow"): "2.5 kg Elbow",
}

# Sec. 5.1.3: the optimum posture of Fig. 12-14 (w1 = w2 = 1)
OPTIMUM_DISTANCE = 0.53  # m
OPTIMUM_SHOULDER_DEG = 22.0
OPTIMUM_ELBOW_DEG = 98.0

Z_LABELS = {-2.0: "−2σ", -1.0: "−σ", 0.0: "mean", 1.0: "+σ", 2.0: "+2σ"}


def z_label(z: float) -> str:
    if z in Z_LABELS:
        return Z_LABELS[z]
    return f"{z:+g}σ"


def z_index(z: float) -> int | None:
    """Column of Table 6 for population position z, or None."""
    for i, zz in enumerate(Z_VALUES):
        if abs(z - zz) < 1e-12:
            return i
    return None


def printed(table: dict, load: float, joint: str | None, z: float, applies: bool):
    """The printed value of `table` for (load, joint, z), or None when the paper
    has no such value or the study's settings differ from the paper's."""
    if not applies:
        return None
    i = z_index(z)
    if i is None:
        return None
    for k, row in table.items():
        k_load, k_joint = (k, None) if joint is None else k
        if abs(k_load - load) < 1e-9 and k_joint == joint:
            return row[i]
    return None

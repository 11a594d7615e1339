"""
anderson.py - maximum voluntary joint torque surfaces of Anderson, Madigan &
Nussbaum 2007 (J Biomech 40:3105-3113), written here from docs/model.md section 3
for the reference side of tests/test_derivation.py (independent of
src/muscle.c).

    T_max = s_F * C1 * m g h * f_l(theta) * f_v(omega)
    f_l = cos(C2 (theta - C3)) on its main lobe |C2 (theta - C3)| < pi/2, else 0
    concentric (omega >= 0), w = omega / s_v:
        f_c = (2 C4 C5 + w (C5 - 3 C4)) / (2 C4 C5 + w (2 C5 - 4 C4)),
        0 from the speed where the numerator reaches 0
    eccentric (omega < 0): f_c(|w|) * (1 + C6 |omega|)
    f_v clamped to [0, 1.5]; g = 9.81 (Anderson's normalisation).
theta in the joint convention (hip flexion +, knee flexion +, ankle
dorsiflexion +), omega positive in the exertion's own direction.
"""
import math

G_ANDERSON = 9.81
FV_MAX = 1.5
# exertion order = generator order within a side (joint * 2 + dir)
EXERTIONS = ("hip_ext", "hip_flex", "knee_ext", "knee_flex", "ankle_pf", "ankle_df")


def coefficients(table):
    """Coefficient rows (c1..c6) from the parameter table's anderson_* entries."""
    rows = []
    for ex in EXERTIONS:
        k = "anderson_" + ex + "_"
        rows.append((table[k + "c1"], table[k + "c2"], table[k + "c3_rad"],
                     table[k + "c4_rad_s"], table[k + "c5_rad_s"], table[k + "c6_s_rad"]))
    return rows


def fv(c, s_v, omega):
    _, _, _, c4, c5, c6 = c
    w = abs(omega) / s_v
    num = 2.0 * c4 * c5 + w * (c5 - 3.0 * c4)
    den = 2.0 * c4 * c5 + w * (2.0 * c5 - 4.0 * c4)
    f = 0.0 if num <= 0.0 else num / den
    if omega < 0.0:
        f *= 1.0 + c6 * abs(omega)
    return min(max(f, 0.0), FV_MAX)


def tmax(c, mgh, s_f, s_v, theta, omega):
    c1, c2, c3 = c[0], c[1], c[2]
    x = c2 * (theta - c3)
    fl = math.cos(x) if abs(x) < math.pi / 2 else 0.0
    return s_f * c1 * mgh * fl * fv(c, s_v, omega)


def net_active(table, act, angles, rates):
    """Net active torque per joint [side*3 + joint] (flexor - extensor,
    joint convention) for activations act[12] in generator order."""
    rows = coefficients(table)
    mgh = table["rider_mass_kg"] * G_ANDERSON * table["rider_stature_m"]
    s_f, s_v = table["strength_scale"], table["velocity_scale"]
    out = []
    for side in (0, 1):
        for joint in (0, 1, 2):
            j = side * 3 + joint
            ext, flex = rows[joint * 2], rows[joint * 2 + 1]
            a_ext, a_flex = act[side * 6 + joint * 2], act[side * 6 + joint * 2 + 1]
            t_ext = tmax(ext, mgh, s_f, s_v, angles[j], -rates[j])
            t_flex = tmax(flex, mgh, s_f, s_v, angles[j], rates[j])
            out.append(a_flex * t_flex - a_ext * t_ext)
    return out

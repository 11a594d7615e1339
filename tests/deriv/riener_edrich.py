"""
riener_edrich.py - passive joint moments of Riener & Edrich 1999 (J Biomech
32:539-544), written here from docs/model.md section 5 for the reference side of
tests/test_derivation.py (independent of src/passive.c).

Their variables: degrees, phi_H hip flexion +, phi_K knee flexion +,
phi_A ankle PLANTARflexion + (= -dorsiflexion); M_H, M_K positive in flexion,
M_A positive in plantarflexion. Returned in the joint convention of
docs/conventions.md (positive in the direction of increasing joint angle:
hip flexion, knee flexion, ankle dorsiflexion), so the ankle moment is -M_A.
"""
import math


def passive_moments(hip_rad, knee_rad, ankle_dorsi_rad):
    """(hip, knee, ankle) passive moments in N m, joint convention."""
    ph = math.degrees(hip_rad)
    pk = math.degrees(knee_rad)
    pa = -math.degrees(ankle_dorsi_rad)
    m_h = (math.exp(1.4655 - 0.0034 * pk - 0.0750 * ph)
           - math.exp(1.3403 - 0.0226 * pk + 0.0305 * ph) + 8.072)
    m_k = (math.exp(1.800 - 0.0460 * pa - 0.0352 * pk + 0.0217 * ph)
           - math.exp(-3.971 - 0.0004 * pa + 0.0495 * pk - 0.0128 * ph)
           - 4.820 + math.exp(2.220 - 0.150 * pk))
    m_a = (math.exp(2.1016 - 0.0843 * pa - 0.0176 * pk)
           - math.exp(-7.9763 + 0.1949 * pa + 0.0008 * pk) - 1.792)
    return m_h, m_k, -m_a


def passive_all(joint_angles):
    """Moments [side*3 + joint] for the 6 joint angles of both legs."""
    out = []
    for side in (0, 1):
        out += list(passive_moments(*joint_angles[side * 3:side * 3 + 3]))
    return out

"""
ergometer_lagrange.py - an independent derivation of the ergometer model's
equations of motion, used by tests/test_derivation.py to check the C model.

Method
  Formulation: Lagrange's equations of the second kind,
      d/dt(dL/dq') - dL/dq = Q,   L = T - V,
  written out by sympy, in MINIMAL coordinates q = (theta_c, alpha_R, alpha_L):
  the crank angle and the two absolute foot (sole) angles, 3 DOF, no
  constraint forces and no multipliers. The thigh and shank angles are
  eliminated with closed-form two-link inverse kinematics of each leg loop
  (hip pinned, ankle = pedal spindle minus the foot's spindle offset):
      d = ankle - hip, D = |d|, beta = atan2(d_z, d_x),
      alpha_thigh = beta + acos((L1^2 + D^2 - L2^2) / (2 L1 D)),
      alpha_shank = beta - acos((L2^2 + D^2 - L1^2) / (2 L2 D)),
  the knee-forward branch (thigh rotated counter-clockwise from the
  hip->ankle line, so the knee is ahead of it and knee flexion > 0); the
  mirrored branch (knee behind the line, hyperextended, knee flexion < 0) is
  available too (knee_branch -1 for a side) to check the C model past the straight
  knee, where it claims to stay valid.
  The derivation has two stages so that sympy stays fast: (1) the closed-form
  angles and their first and second partial derivatives with respect to
  (theta_c, alpha_foot) are differentiated exactly from the formulas above;
  (2) the leg Lagrangian is written with the segment angles as undefined
  functions of (theta_c, alpha_foot), Lagrange's equations are expanded with
  the chain rule, and the partial derivatives are substituted from stage 1.
  Both stages are exact (no finite differences), so the result is
      M(q) q'' = Q(q, tau, tau_c) - h(q, q'),
  with M 3x3 (crank row/column shared by both legs), solved by numpy.
  Generalised forces come from virtual work of the joint torques,
  Q_i = sum_j tau_j * d(joint_angle_j)/dq_i, with the joint angles defined
  as in docs/conventions.md (hip = alpha_thigh - alpha_trunk - pi,
  knee = alpha_thigh - alpha_shank, ankle = alpha_foot - alpha_shank - pi/2),
  so no sign of any torque is guessed segment by segment; a crank torque
  tau_c (pedalling direction +) is the generalised force on theta_c.
  Joint accelerations follow from the second-order chain rule of the joint
  angles.

Physics included (ergometer, docs/model.md section 7 and docs/conventions.md): crank
  at the origin, pedals at L_c (sin theta, cos theta) (left: theta + pi),
  crank inertia = crankset + ergometer flywheel-equivalent inertia; per leg a
  thigh, shank and foot (masses, COM distances, COM inertias from the
  parameter table), hip pinned, foot pinned to the pedal spindle, gravity g
  along -z. The HAT is fixed to the frame and does not move, so it adds
  nothing to the equations (its potential energy is a constant, excluded
  from energy() here). No passive moments, no friction, no activation: only
  the joint torques and the crank torque given.

Why it is independent of the C model
  The C model integrates redundant coordinates with Lagrange multipliers (a
  KKT solve of Newton-Euler equations plus loop constraints). This script
  shares nothing with it but the parameter values (read from
  `pedalsim params`) and the conventions document: different coordinates
  (minimal vs redundant), different mechanics (energy/Lagrange vs
  forces/multipliers), different language and code. Agreement of the
  accelerations at round-off level for random states is therefore evidence
  that both are right.

Self-checks: selfcheck.py (IK against a circle-circle intersection, exact
  partials against finite differences, RK4 work-energy balance at 4th order).
"""
import math

import numpy as np
import sympy as sp

G_DEFAULT = 9.81

# Parameters of the derivation (SI units), in the order the generated
# functions take them.
PARAM_KEYS = (
    "crank_length",      # L_c, m
    "crank_inertia",     # crankset + pedals + flywheel equivalent about the BB, kg m^2
    "hip_x", "hip_z",    # hip joint centre in frame coordinates, m
    "trunk_angle",       # alpha_trunk, rad (only defines the hip angle's zero)
    "thigh_length", "shank_length",  # m
    "thigh_com", "shank_com",        # COM distance from the proximal joint, m
    "spindle_x", "spindle_z",        # pedal spindle in the foot frame, m
    "foot_com_x", "foot_com_z",      # foot COM in the foot frame, m
    "thigh_mass", "shank_mass", "foot_mass",           # kg
    "thigh_inertia", "shank_inertia", "foot_inertia",  # about the COM, kg m^2
    "g",                 # m/s^2
)


def default_params():
    """The default rider and ergometer from docs/model.md section 7, computed
    here from the de Leva fractions (used by the self-checks; the test
    reads the C side's own table)."""
    stature, mass = 1.80, 86.2
    s = stature / 1.741
    l_th, l_sh, l_ft = 0.4222 * s, 0.4403 * s, 0.2581 * s
    m_th, m_sh, m_ft = 0.1416 * mass, 0.0433 * mass, 0.0137 * mass
    return {
        "crank_length": 0.1725,
        "crank_inertia": 0.02 + 37.16,
        "hip_x": -0.17, "hip_z": 0.76,
        "trunk_angle": math.radians(45.0),
        "thigh_length": l_th, "shank_length": l_sh,
        "thigh_com": 0.4095 * l_th, "shank_com": 0.4395 * l_sh,
        "spindle_x": 0.14, "spindle_z": -0.09,
        "foot_com_x": 0.068, "foot_com_z": -0.04,
        "thigh_mass": m_th, "shank_mass": m_sh, "foot_mass": m_ft,
        "thigh_inertia": m_th * (0.329 * l_th) ** 2,
        "shank_inertia": m_sh * (0.246 * l_sh) ** 2,
        "foot_inertia": m_ft * (0.245 * l_ft) ** 2,
        "g": G_DEFAULT,
    }


def wrap(a):
    """a wrapped to [-pi, pi) (NaN stays NaN)."""
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def _rot(a, v):
    return sp.Matrix([sp.cos(a) * v[0] - sp.sin(a) * v[1],
                      sp.sin(a) * v[0] + sp.cos(a) * v[1]])


def _unit(a):
    return sp.Matrix([sp.cos(a), sp.sin(a)])


def _derive():
    """Builds the numeric functions of one leg (side sign sg = +1 right,
    -1 left: the left pedal is at theta + pi, i.e. the negated position;
    knee branch br = +1 knee forward, -1 knee backward, i.e. hyperextended)."""
    th, ph, thd, phd, sg, br = sp.symbols("theta phi theta_d phi_d sg br", real=True)
    (lc, ic, hx, hz, at, l1, l2, c1, c2, sx, sz, fx, fz,
     m1, m2, m3, i1, i2, i3, g) = sp.symbols(" ".join(PARAM_KEYS), real=True)
    params = (lc, ic, hx, hz, at, l1, l2, c1, c2, sx, sz, fx, fz, m1, m2, m3, i1, i2, i3, g)
    q, qd = (th, ph), (thd, phd)

    # Stage 1: closed-form inverse kinematics and its exact partials.
    hip = sp.Matrix([hx, hz])
    pedal = sg * lc * sp.Matrix([sp.sin(th), sp.cos(th)])
    ankle = pedal - _rot(ph, (sx, sz))
    d = ankle - hip
    d2 = d[0] ** 2 + d[1] ** 2
    dn = sp.sqrt(d2)
    beta = sp.atan2(d[1], d[0])
    a_thigh = beta + br * sp.acos((l1 ** 2 + d2 - l2 ** 2) / (2 * l1 * dn))
    a_shank = beta - br * sp.acos((l2 ** 2 + d2 - l1 ** 2) / (2 * l2 * dn))
    ik_exprs = []
    for e in (a_thigh, a_shank):
        ik_exprs += [e, sp.diff(e, th), sp.diff(e, ph),
                     sp.diff(e, th, th), sp.diff(e, th, ph), sp.diff(e, ph, ph)]
    ik_fun = sp.lambdify((th, ph, sg, br) + params, ik_exprs, "numpy", cse=True)

    # Stage 2: the Lagrangian with the segment angles as functions of q.
    fa1 = sp.Function("A_thigh")(th, ph)
    fa2 = sp.Function("A_shank")(th, ph)
    knee = hip + l1 * _unit(fa1)
    g1 = hip + c1 * _unit(fa1)
    g2 = knee + c2 * _unit(fa2)
    g3 = ankle + _rot(ph, (fx, fz))

    def vel(r):
        return r.jacobian(list(q)) * sp.Matrix(list(qd))

    def rate(a):
        return sp.diff(a, th) * thd + sp.diff(a, ph) * phd

    v1, v2, v3 = vel(g1), vel(g2), vel(g3)
    kin = sp.Rational(1, 2) * (m1 * v1.dot(v1) + m2 * v2.dot(v2) + m3 * v3.dot(v3)
                               + i1 * rate(fa1) ** 2 + i2 * rate(fa2) ** 2 + i3 * phd ** 2)
    pot = g * (m1 * g1[1] + m2 * g2[1] + m3 * g3[1])
    lag = kin - pot
    mass = [[sp.diff(lag, qd[i], qd[j]) for j in range(2)] for i in range(2)]
    # d/dt(dL/dq'_i) = sum_j dL/dq'_i dq'_j q''_j + sum_j dL/dq'_i dq_j q'_j
    rest = [sum(sp.diff(lag, qd[i], q[j]) * qd[j] for j in range(2)) - sp.diff(lag, q[i])
            for i in range(2)]

    ik_syms, sub = ik_substitution(fa1, fa2, th, ph)

    eom_exprs = [sub(mass[0][0]), sub(mass[0][1]), sub(mass[1][1]), sub(rest[0]), sub(rest[1])]
    assert sp.simplify(sub(mass[1][0]) - eom_exprs[1]) == 0
    energy_exprs = [sub(kin), sub(pot)]
    args2 = (th, ph, thd, phd, sg) + tuple(ik_syms) + params
    eom_fun = sp.lambdify(args2, eom_exprs, "numpy", cse=True)
    energy_fun = sp.lambdify(args2, energy_exprs, "numpy", cse=True)
    return ik_fun, eom_fun, energy_fun


class ErgometerLagrange:
    """Numeric model of the 3-DOF ergometer from the derivation above.
    State: theta (crank angle, rad), foot = (alpha_R, alpha_L) absolute sole
    angles (rad), and their rates. Joint torques tau[side*3 + joint] in the
    joint convention (N m), crank torque tau_c (pedalling direction +)."""

    _funs = None

    def __init__(self, params, knee_branch=(1, 1)):
        """knee_branch per side (right, left): +1 knee forward (the model's
        branch), -1 knee backward (hyperextended leg, knee flexion < 0)."""
        missing = [k for k in PARAM_KEYS if k not in params]
        if missing:
            raise ValueError("missing parameters: " + ", ".join(missing))
        self.p = dict(params)
        if len(knee_branch) != 2 or any(b not in (1, -1) for b in knee_branch):
            raise ValueError("knee_branch must be a pair of +1 / -1")
        self.branch = tuple(float(b) for b in knee_branch)
        self._pv = tuple(float(params[k]) for k in PARAM_KEYS)
        if ErgometerLagrange._funs is None:
            ErgometerLagrange._funs = _derive()
        self._ik, self._eom, self._en = ErgometerLagrange._funs

    # --- kinematics -----------------------------------------------------
    def leg_ik(self, side, theta, foot):
        """12 values: thigh angle and its partials (t, p, tt, tp, pp) w.r.t.
        (theta_c, alpha_foot), then the same for the shank. NaN if the
        ankle is out of the leg's reach."""
        sg = 1.0 if side == 0 else -1.0
        with np.errstate(invalid="ignore"):
            return [float(x) for x in self._ik(theta, foot, sg, self.branch[side], *self._pv)]

    def points(self, side, theta, foot):
        """Hip, knee, ankle, pedal (frame coordinates) of one leg."""
        p = self.p
        sg = 1.0 if side == 0 else -1.0
        a1 = self.leg_ik(side, theta, foot)[0]
        hip = np.array([p["hip_x"], p["hip_z"]])
        pedal = sg * p["crank_length"] * np.array([math.sin(theta), math.cos(theta)])
        c, s = math.cos(foot), math.sin(foot)
        ankle = pedal - np.array([c * p["spindle_x"] - s * p["spindle_z"],
                                  s * p["spindle_x"] + c * p["spindle_z"]])
        knee = hip + p["thigh_length"] * np.array([math.cos(a1), math.sin(a1)])
        return hip, knee, ankle, pedal

    def leg_joint_angles(self, side, theta, foot):
        """Hip flexion, knee flexion, ankle dorsiflexion of one leg (foot =
        that leg's foot angle), rad, each wrapped to [-pi, pi)."""
        ik = self.leg_ik(side, theta, foot)
        a1, a2 = ik[0], ik[6]
        return [wrap(a1 - self.p["trunk_angle"] - math.pi), wrap(a1 - a2),
                wrap(foot - a2 - math.pi / 2)]

    def joint_angles(self, theta, foot):
        """Joint angles [side*3 + joint] of both legs (leg_joint_angles)."""
        return self.leg_joint_angles(0, theta, foot[0]) + self.leg_joint_angles(1, theta, foot[1])

    # --- dynamics ---------------------------------------------------------
    def mass_rhs(self, theta, foot, theta_d, foot_d, tau, tau_c):
        """M (3x3) and right-hand side Q - h (3) of M q'' = Q - h,
        plus the per-leg IK values (for joint accelerations) and per-leg
        crank-row terms (M_tt, M_tp, Q_t - h_t) of each leg."""
        m = np.zeros((3, 3))
        rhs = np.zeros(3)
        m[0, 0] = self.p["crank_inertia"]
        rhs[0] = tau_c
        iks = []
        legs = []
        for side in (0, 1):
            sg = 1.0 if side == 0 else -1.0
            ik = self.leg_ik(side, theta, foot[side])
            iks.append(ik)
            m00, m01, m11, h0, h1 = (float(x) for x in self._eom(
                theta, foot[side], theta_d, foot_d[side], sg, *ik, *self._pv))
            k = 1 + side
            m[0, 0] += m00
            m[0, k] += m01
            m[k, 0] += m01
            m[k, k] += m11
            th_h, th_k, th_a = tau[side * 3], tau[side * 3 + 1], tau[side * 3 + 2]
            a1_t, a1_p, a2_t, a2_p = ik[1], ik[2], ik[7], ik[8]
            # virtual work: dhip = da1, dknee = da1 - da2, dankle = dfoot - da2
            q_t = th_h * a1_t + th_k * (a1_t - a2_t) - th_a * a2_t
            q_p = th_h * a1_p + th_k * (a1_p - a2_p) + th_a * (1.0 - a2_p)
            rhs[0] += q_t - h0
            rhs[k] += q_p - h1
            legs.append((float(m00), float(m01), float(q_t - h0)))
        return m, rhs, iks, legs

    def crank_torques(self, theta, foot, theta_d, foot_d, tau, tau_c=0.0):
        """Torque each leg applies to the crank (pedalling direction +), N m:
        the leg's share of the crank row, (Q_t - h_t) - M_tt q_t'' - M_tp q_p'',
        so that crank_inertia * crank_accel = tau_c + sum of both."""
        m, rhs, _, legs = self.mass_rhs(theta, foot, theta_d, foot_d, tau, tau_c)
        qdd = np.linalg.solve(m, rhs)
        return [f - mtt * qdd[0] - mtp * qdd[1 + side]
                for side, (mtt, mtp, f) in enumerate(legs)]

    def accel(self, theta, foot, theta_d, foot_d, tau, tau_c=0.0):
        """(crank_accel, [foot_accel_R, foot_accel_L], joint_accel[6])."""
        m, rhs, iks, _ = self.mass_rhs(theta, foot, theta_d, foot_d, tau, tau_c)
        qdd = np.linalg.solve(m, rhs)
        jacc = []
        for side in (0, 1):
            ik = iks[side]
            fd, fdd = foot_d[side], qdd[1 + side]

            def second(b):
                return (ik[b + 1] * qdd[0] + ik[b + 2] * fdd + ik[b + 3] * theta_d ** 2
                        + 2.0 * ik[b + 4] * theta_d * fd + ik[b + 5] * fd ** 2)

            a1dd, a2dd = second(0), second(6)
            jacc += [a1dd, a1dd - a2dd, fdd - a2dd]
        return float(qdd[0]), [float(qdd[1]), float(qdd[2])], [float(x) for x in jacc]

    def joint_rates(self, theta, foot, theta_d, foot_d):
        out = []
        for side in (0, 1):
            ik = self.leg_ik(side, theta, foot[side])
            a1d = ik[1] * theta_d + ik[2] * foot_d[side]
            a2d = ik[7] * theta_d + ik[8] * foot_d[side]
            out += [a1d, a1d - a2d, foot_d[side] - a2d]
        return out

    def energy(self, theta, foot, theta_d, foot_d):
        """Kinetic + potential energy (J) of the crank and both legs,
        potential zero at the bottom-bracket height (HAT excluded)."""
        e = 0.5 * self.p["crank_inertia"] * theta_d ** 2
        for side in (0, 1):
            sg = 1.0 if side == 0 else -1.0
            ik = self.leg_ik(side, theta, foot[side])
            kin, pot = self._en(theta, foot[side], theta_d, foot_d[side], sg, *ik, *self._pv)
            e += float(kin) + float(pot)
        return e


if __name__ == "__main__":
    import selfcheck

    selfcheck.main()


def ik_substitution(fa1, fa2, th, ph):
    """The symbols standing for the two closed-form leg angles fa1, fa2 (undefined
    functions of the crank angle th and the foot angle ph) and their first and
    second partials (stage 1's values are passed in for them), and sub(e):
    e with every such function and derivative replaced by its symbol."""
    ik_syms = sp.symbols("a1 a1_t a1_p a1_tt a1_tp a1_pp a2 a2_t a2_p a2_tt a2_tp a2_pp",
                         real=True)
    rep = []
    for f, b in ((fa1, 0), (fa2, 6)):
        rep += [(sp.Derivative(f, th, th), ik_syms[b + 3]),
                (sp.Derivative(f, th, ph), ik_syms[b + 4]),
                (sp.Derivative(f, ph, th), ik_syms[b + 4]),
                (sp.Derivative(f, ph, ph), ik_syms[b + 5]),
                (sp.Derivative(f, th), ik_syms[b + 1]),
                (sp.Derivative(f, ph), ik_syms[b + 2]),
                (f, ik_syms[b])]

    def sub(e):
        e = e.doit()
        for k, v in rep:  # highest derivatives first
            e = e.subs(k, v)
        left = [a for a in e.atoms(sp.Function, sp.Derivative) if a.has(fa1) or a.has(fa2)]
        assert not left, left
        return e

    return ik_syms, sub

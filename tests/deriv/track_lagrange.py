"""
track_lagrange.py - an independent derivation of the TRACK model's equations
of motion (bicycle frame free in x, z, pitch + rider), used by
tests/test_derivation.py to check the C model.

Method
  Formulation: Lagrange's equations of the second kind,
      d/dt(dL/dq') - dL/dq = Q,   L = T - V,
  written out by sympy in MINIMAL coordinates, 7 DOF:
      q = (x, z, pitch, theta_c, front, alpha_R, alpha_L)
  x, z: bottom-bracket (BB) position in the world (m), pitch: frame rotation
  (+ nose up, counter-clockwise), theta_c: crank angle relative to the frame
  (pedalling +, clockwise), front: front wheel spin relative to the frame
  (clockwise +, forward rolling), alpha_R/L: absolute foot (sole) angles in
  FRAME coordinates (docs/conventions.md). World point = (x, z) + R(pitch) p_frame.
  The rear wheel's spin relative to the frame is G * theta_c (fixed gear,
  holonomic), so it is eliminated: no constraint force and no multiplier.
  The drive is ideal here (eta = 1): the C side is run with losses_enable = 0,
  which makes its drive efficiency 1 in every branch (model.h: "eta ... 1 if
  losses off"), so its non-symmetric gear row is the ideal one.

  Legs: thigh and shank angles (frame coordinates) from the same closed-form
  IK as the ergometer reference (ergometer_lagrange.py stage 1, its exact
  first and second partials w.r.t. (theta_c, alpha_foot)): the hip is fixed
  in the frame and the pedal moves with the frame, so the IK is unchanged
  in frame coordinates. Stage 2 is new: each leg's Lagrangian is written in
  WORLD coordinates, positions (x, z) + R(pitch) r_frame and absolute angles
  alpha + pitch, with the segment angles as undefined functions of
  (theta_c, alpha_foot); Lagrange's equations in the leg's five coordinates
  (x, z, pitch, theta_c, alpha_foot) are expanded with the chain rule and
  stage 1's partials substituted (exact, no finite differences).

  Hub (written directly, no IK): frame (mass, COM, inertia about its COM),
  HAT (rigid with the frame at the trunk angle: mass = rider - 2 legs, COM
  hat_com_dist along the trunk line from the hip, inertia about its COM; it
  pitches with the frame, so its mass and inertia matter), the two wheel
  masses at their axles, and three spin inertias with their ABSOLUTE rates:
  crank (theta_c' - pitch'), rear wheel (G theta_c' - pitch'), front wheel
  (front' - pitch') (clockwise rates; the frame's counter-clockwise rate is
  subtracted). The crankset has no mass (its inertia only). Gravity g along
  world -z. Result: M(q) q'' = Q - h(q, q'), M 7x7, solved by numpy.

  Generalised forces (virtual work): joint torques through the joint-angle
  derivatives (the joint angles are frame-relative: hip = alpha_thigh -
  alpha_trunk - pi, knee = alpha_thigh - alpha_shank, ankle = alpha_foot -
  alpha_shank - pi/2, so they act on theta_c and alpha only), a crank torque
  tau_c between frame and crank (pedalling +, reaction on the frame: power
  tau_c theta_c'), and per wheel an external force (F_x, F_z) (world axes)
  applied to the WHEEL's material point wheel_radius below the axle,
  straight down in the world (README): its velocity is v_axle + omega x
  (0, -r) with omega the wheel's absolute counter-clockwise rate, and
  Q_j = F . dv/dq'_j. The tyre MODEL is not part of this file: the test
  applies the contact forces the C model reports, so it checks where and
  how they act and the coupling of the whole system.

Why it is independent of the C model
  The C model integrates 12 redundant coordinates (x, z, pitch, crank, rear,
  front + 3 angles per leg) with Lagrange multipliers for the two pedal pins
  and the gear (KKT, Newton-Euler form, lumped rigid chassis). This file
  shares with it only the parameter values (`pedalsim params`) and the
  conventions document: minimal coordinates, energy/Lagrange mechanics,
  separate bodies (no lumped chassis), the gear eliminated, not constrained.

Self-check: the work-energy balance of RK4 integration of these equations
  (joint spring-dampers, a crank torque, constant forces at both contact
  points whose power is computed here from the rigid-body kinematics in
  numpy, not from the sympy Jacobian), 4th order (tests/test_derivation.py
  case track_work_energy_rk4).
"""
import math

import numpy as np
import sympy as sp

import ergometer_lagrange as el

# Hub parameters (SI units), in the order the generated functions take them.
HUB_KEYS = (
    "crank_inertia",     # crankset + pedals about the BB (no flywheel), kg m^2
    "gear_ratio",        # G: rear wheel spin / crank angle, 1
    "wheel_radius",      # effective rolling radius: force point below the axle, m
    "frame_mass", "frame_inertia", "frame_com_x", "frame_com_z",
    "hat_mass", "hat_inertia", "hat_com_dist", "trunk_angle",
    "hip_x", "hip_z",
    "rear_wheel_mass", "rear_wheel_inertia", "rear_axle_x", "rear_axle_z",
    "front_wheel_mass", "front_wheel_inertia", "front_axle_x", "front_axle_z",
    "g",
)
N = 7
IX, IZ, IP, ITH, IFR, IFOOT = 0, 1, 2, 3, 4, 5   # IFOOT + side


def _world(xz, pitch, r):
    return sp.Matrix([xz[0], xz[1]]) + el._rot(pitch, r)


def _derive_leg():
    """Stage 2 of one leg in the moving frame: mass entries (upper triangle
    of the 5x5 in local order x, z, pitch, theta, phi), the rest terms and the
    energy, as functions of the state, the stage-1 IK values and parameters."""
    X, Z, P, th, ph = sp.symbols("X Z P theta phi", real=True)
    Xd, Zd, Pd, thd, phd = sp.symbols("X_d Z_d P_d theta_d phi_d", real=True)
    sg = sp.Symbol("sg", real=True)
    params = sp.symbols(" ".join(el.PARAM_KEYS), real=True)
    (lc, _ic, hx, hz, _at, l1, l2, c1, c2, sx, sz, fx, fz,
     m1, m2, m3, i1, i2, i3, g) = params
    q, qd = (X, Z, P, th, ph), (Xd, Zd, Pd, thd, phd)

    fa1 = sp.Function("A_thigh")(th, ph)
    fa2 = sp.Function("A_shank")(th, ph)
    hip = sp.Matrix([hx, hz])
    pedal = sg * lc * sp.Matrix([sp.sin(th), sp.cos(th)])
    ankle = pedal - el._rot(ph, (sx, sz))
    knee = hip + l1 * el._unit(fa1)
    r1 = hip + c1 * el._unit(fa1)
    r2 = knee + c2 * el._unit(fa2)
    r3 = ankle + el._rot(ph, (fx, fz))
    g1, g2, g3 = (_world((X, Z), P, r) for r in (r1, r2, r3))

    def vel(r):
        return r.jacobian(list(q)) * sp.Matrix(list(qd))

    def rate(a):
        return sum(sp.diff(a, q[i]) * qd[i] for i in range(5))

    v1, v2, v3 = vel(g1), vel(g2), vel(g3)
    kin = sp.Rational(1, 2) * (m1 * v1.dot(v1) + m2 * v2.dot(v2) + m3 * v3.dot(v3)
                               + i1 * rate(fa1 + P) ** 2 + i2 * rate(fa2 + P) ** 2
                               + i3 * rate(ph + P) ** 2)
    pot = g * (m1 * g1[1] + m2 * g2[1] + m3 * g3[1])
    lag = kin - pot
    mass = [sp.diff(lag, qd[i], qd[j]) for i in range(5) for j in range(i, 5)]
    rest = [sum(sp.diff(lag, qd[i], q[j]) * qd[j] for j in range(5)) - sp.diff(lag, q[i])
            for i in range(5)]

    ik_syms, sub = el.ik_substitution(fa1, fa2, th, ph)

    args = q + qd + (sg,) + tuple(ik_syms) + params
    eom = sp.lambdify(args, [sub(e) for e in mass + rest], "numpy", cse=True)
    energy = sp.lambdify(args, [sub(kin), sub(pot)], "numpy", cse=True)
    return eom, energy


def _derive_hub():
    """The rigid part (frame, HAT, wheel masses) and the three spin
    inertias; the contact-point velocity Jacobians of both wheels."""
    X, Z, P, th, fr = sp.symbols("X Z P theta front", real=True)
    Xd, Zd, Pd, thd, frd = sp.symbols("X_d Z_d P_d theta_d front_d", real=True)
    params = sp.symbols(" ".join(HUB_KEYS), real=True)
    (ic, gr, rw, mf, jf, fcx, fcz, mh, jh, hd, at, hx, hz,
     mr, jr, rax, raz, mfw, jfw, fax, faz, g) = params
    q, qd = (X, Z, P, th, fr), (Xd, Zd, Pd, thd, frd)

    def vel(r):
        return r.jacobian(list(q)) * sp.Matrix(list(qd))

    bodies = [(mf, _world((X, Z), P, (fcx, fcz))),
              (mh, _world((X, Z), P, (hx + hd * sp.cos(at), hz + hd * sp.sin(at)))),
              (mr, _world((X, Z), P, (rax, raz))),
              (mfw, _world((X, Z), P, (fax, faz)))]
    kin = sp.Rational(1, 2) * ((jf + jh) * Pd ** 2 + ic * (thd - Pd) ** 2
                               + jr * (gr * thd - Pd) ** 2 + jfw * (frd - Pd) ** 2)
    pot = 0
    for m, r in bodies:
        v = vel(r)
        kin += sp.Rational(1, 2) * m * v.dot(v)
        pot += g * m * r[1]
    lag = kin - pot
    mass = [sp.diff(lag, qd[i], qd[j]) for i in range(5) for j in range(i, 5)]
    rest = [sum(sp.diff(lag, qd[i], q[j]) * qd[j] for j in range(5)) - sp.diff(lag, q[i])
            for i in range(5)]
    # velocity of each wheel's material point r below its axle (straight
    # down in the world); absolute counter-clockwise wheel rate = pitch' - spin'
    jac = []
    for (ax, az), spin_d in (((rax, raz), gr * thd), ((fax, faz), frd)):
        axle = _world((X, Z), P, (ax, az))
        v = vel(axle) + (Pd - spin_d) * sp.Matrix([rw, 0])  # omega x (0, -r)
        jac += [sp.diff(v[k], qd[j]) for k in range(2) for j in range(5)]
    args = q + qd + params
    eom = sp.lambdify(args, mass + rest, "numpy", cse=True)
    energy = sp.lambdify(args, [kin, pot], "numpy", cse=True)
    contact = sp.lambdify(args, jac, "numpy", cse=True)
    return eom, energy, contact


def _unpack_sym(vals, n):
    """Upper-triangle list -> symmetric n x n array."""
    m = np.zeros((n, n))
    k = 0
    for i in range(n):
        for j in range(i, n):
            m[i, j] = m[j, i] = float(vals[k])
            k += 1
    return m, k


class TrackLagrange:
    """Numeric 7-DOF track model from the derivation above.
    State q = (x, z, pitch, theta_c, front, alpha_R, alpha_L) and rates qd.
    Joint torques tau[side*3 + joint] (joint convention), crank torque tau_c
    (frame -> crank, pedalling +), wheel forces forces = ((Fx_rear, Fz_rear),
    (Fx_front, Fz_front)) in world axes (N) or None."""

    _funs = None

    def __init__(self, params):
        missing = [k for k in el.PARAM_KEYS + HUB_KEYS if k not in params]
        if missing:
            raise ValueError("missing parameters: " + ", ".join(missing))
        self.p = dict(params)
        self.legs = el.ErgometerLagrange(params)  # stage 1 (IK) and joint read-outs
        self._pl = tuple(float(params[k]) for k in el.PARAM_KEYS)
        self._ph = tuple(float(params[k]) for k in HUB_KEYS)
        if TrackLagrange._funs is None:
            TrackLagrange._funs = (_derive_leg(), _derive_hub())
        (self._leg_eom, self._leg_en), (self._hub_eom, self._hub_en, self._contact) = \
            TrackLagrange._funs

    @staticmethod
    def _leg_index(side):
        return (IX, IZ, IP, ITH, IFOOT + side)

    def _leg_args(self, side, q, qd, ik):
        idx = self._leg_index(side)
        sg = 1.0 if side == 0 else -1.0
        return [q[i] for i in idx] + [qd[i] for i in idx] + [sg] + list(ik) + list(self._pl)

    def _hub_args(self, q, qd, radius=None):
        ph = list(self._ph)
        if radius is not None:
            ph[HUB_KEYS.index("wheel_radius")] = float(radius)
        return list(q[:5]) + list(qd[:5]) + ph

    def contact_jacobians(self, q, qd, radius=None):
        """Per wheel (rear, front) the 2x5 Jacobian of the force point's
        velocity w.r.t. (x', z', pitch', theta_c', front'); radius: the
        point's distance below the axle (default wheel_radius; the test
        uses 0, the axle, to show that the comparison tells them apart)."""
        v = [float(a) for a in self._contact(*self._hub_args(q, qd, radius))]
        return [np.array(v[0:10]).reshape(2, 5), np.array(v[10:20]).reshape(2, 5)]

    def mass_rhs(self, q, qd, tau, tau_c, forces=None, force_radius=None):
        """M (7x7), Q - h (7) and the per-leg IK values."""
        vals = self._hub_eom(*self._hub_args(q, qd))
        m5, k = _unpack_sym(vals, 5)
        m = np.zeros((N, N))
        rhs = np.zeros(N)
        m[:5, :5] = m5
        rhs[:5] = -np.array([float(v) for v in vals[k:k + 5]])
        rhs[ITH] += tau_c
        if forces is not None:
            for jw, f in zip(self.contact_jacobians(q, qd, force_radius), forces):
                rhs[:5] += jw.T @ np.asarray(f, float)
        iks = []
        for side in (0, 1):
            ik = self.legs.leg_ik(side, q[ITH], q[IFOOT + side])
            iks.append(ik)
            vals = self._leg_eom(*self._leg_args(side, q, qd, ik))
            ml, k = _unpack_sym(vals, 5)
            idx = self._leg_index(side)
            for a in range(5):
                rhs[idx[a]] -= float(vals[k + a])
                for b in range(5):
                    m[idx[a], idx[b]] += ml[a, b]
            th_h, th_k, th_a = tau[side * 3], tau[side * 3 + 1], tau[side * 3 + 2]
            a1_t, a1_p, a2_t, a2_p = ik[1], ik[2], ik[7], ik[8]
            # virtual work: dhip = da1, dknee = da1 - da2, dankle = dfoot - da2
            rhs[ITH] += th_h * a1_t + th_k * (a1_t - a2_t) - th_a * a2_t
            rhs[IFOOT + side] += th_h * a1_p + th_k * (a1_p - a2_p) + th_a * (1.0 - a2_p)
        return m, rhs, iks

    def accel(self, q, qd, tau, tau_c=0.0, forces=None, force_radius=None):
        """(qdd[7], joint_accel[6]); force_radius as contact_jacobians."""
        m, rhs, iks = self.mass_rhs(q, qd, tau, tau_c, forces, force_radius)
        qdd = np.linalg.solve(m, rhs)
        jacc = []
        for side in (0, 1):
            ik = iks[side]
            td, fd = qd[ITH], qd[IFOOT + side]
            tdd, fdd = qdd[ITH], qdd[IFOOT + side]

            def second(b):
                return (ik[b + 1] * tdd + ik[b + 2] * fdd + ik[b + 3] * td ** 2
                        + 2.0 * ik[b + 4] * td * fd + ik[b + 5] * fd ** 2)

            a1dd, a2dd = second(0), second(6)
            jacc += [a1dd, a1dd - a2dd, fdd - a2dd]
        return [float(v) for v in qdd], [float(v) for v in jacc]

    def joint_angles(self, q):
        return self.legs.joint_angles(q[ITH], (q[IFOOT], q[IFOOT + 1]))

    def joint_rates(self, q, qd):
        return self.legs.joint_rates(q[ITH], (q[IFOOT], q[IFOOT + 1]), qd[ITH],
                                     (qd[IFOOT], qd[IFOOT + 1]))

    def energy(self, q, qd):
        """Kinetic + gravity potential (zero at world z = 0) of everything, J."""
        kin, pot = self._hub_en(*self._hub_args(q, qd))
        e = float(kin) + float(pot)
        for side in (0, 1):
            ik = self.legs.leg_ik(side, q[ITH], q[IFOOT + side])
            kin, pot = self._leg_en(*self._leg_args(side, q, qd, ik))
            e += float(kin) + float(pot)
        return e

    def contact_point_velocity(self, q, qd, wheel):
        """Velocity (world) of wheel `wheel`'s material point wheel_radius
        below its axle, from rigid-body kinematics in numpy (independent of
        the sympy Jacobian): v_BB + w_frame x R a + w_wheel x (0, -r)."""
        p = self.p
        ax, az = ((p["rear_axle_x"], p["rear_axle_z"]), (p["front_axle_x"], p["front_axle_z"]))[
            wheel]
        c, s = math.cos(q[IP]), math.sin(q[IP])
        ra = np.array([c * ax - s * az, s * ax + c * az])
        spin_d = p["gear_ratio"] * qd[ITH] if wheel == 0 else qd[IFR]
        w_wheel = qd[IP] - spin_d
        r = p["wheel_radius"]
        return (np.array([qd[IX], qd[IZ]]) + qd[IP] * np.array([-ra[1], ra[0]])
                + w_wheel * np.array([r, 0.0]))

"""
track_cases.py - the track model's cases of tests/test_derivation.py: the
reference track_lagrange.py against the C model through the probe's `track`
command (hil/deriv/probe.c), and the reference's own work-energy check.

Each case function takes the test's info(msg) and check(cond, msg) and
returns True when it passes.
"""
import math

import numpy as np

import selfcheck
import track_lagrange as tl
from c_probe import probe_params, probe_run, set_lines, track_reference_params
from states import sample_states

N_STATES = 240
REL_TOL = 1e-9
# Only the commanded torques act; the drive is ideal (losses off: eta = 1,
# no tyre damping); the state is on the constraint manifold, so the
# Baumgarte terms are switched off as ps_model_ergometer_accel does.
TRACK_SWITCHES = [("passive_enable", 0.0), ("losses_enable", 0.0), ("muscles_enable", 0.0),
                  ("baumgarte_alpha_1_s", 0.0), ("baumgarte_beta_1_s", 0.0)]
NAMES = ("x", "z", "pitch", "crank", "front", "foot_R", "foot_L")

_model = None
_table = None


def model():
    """The reference at the C side's default parameters (built once: ~16 s)."""
    global _model, _table
    if _model is None:
        _table, _ = probe_params(TRACK_SWITCHES)
        _model = tl.TrackLagrange(track_reference_params(_table))
    return _model


def axle_heights(p, pitch):
    """World z of the rear and front axle relative to the BB at pitch."""
    s, c = math.sin(pitch), math.cos(pitch)
    return [s * p[k + "_axle_x"] + c * p[k + "_axle_z"] for k in ("rear", "front")]


def sample_track_states(m, n, seed, contact):
    """Random states: legs, crank and torques from states.sample_states
    (knee 10..150 deg, ankle within +-40 deg, random rates and torques);
    frame pitch, heights and rates random. Airborne: both tyres at least
    1 cm off the ground, pitch +-0.3 rad. Contact: 2 in 3 states with
    both tyres compressed 0.5..6 mm at the less-compressed one (pitch
    +-0.02 rad), the rest pitch +-0.3 rad with the lower tyre alone
    compressed 0.5..6 mm; tyre deflection states u random in +-0.15 m."""
    r0 = _table["tyre_free_radius_m"]
    rng = np.random.default_rng(seed + 500)
    out = []
    for k, s in enumerate(sample_states(m.legs, n, seed)):
        both = contact and k % 3 != 2
        pitch = float(rng.uniform(-0.02, 0.02) if both else rng.uniform(-0.3, 0.3))
        az = axle_heights(m.p, pitch)
        if not contact:
            z = r0 - min(az) + float(rng.uniform(0.01, 0.5))
        elif both:
            z = r0 - max(az) - float(rng.uniform(0.0005, 0.006))
        else:
            z = r0 - min(az) - float(rng.uniform(0.0005, 0.006))
        q = [float(rng.uniform(-10.0, 100.0)), z, pitch, s["theta"],
             float(rng.uniform(0.0, 2.0 * math.pi)), s["foot"][0], s["foot"][1]]
        qd = [float(rng.uniform(-2.0, 20.0)), float(rng.uniform(-1.0, 1.0)),
              float(rng.uniform(-2.0, 2.0)), s["theta_d"], float(rng.uniform(-10.0, 70.0)),
              s["foot_d"][0], s["foot_d"][1]]
        u = [float(v) for v in rng.uniform(-0.15, 0.15, 2)] if contact else [0.0, 0.0]
        out.append({"q": q, "qd": qd, "u": u, "tau": s["tau"], "tau_c": s["tau_c"]})
    return out


def fmt(s):
    return ("q=[%s] qd=[%s] u=[%s] tau=[%s] tau_c=%.17g"
            % (tuple(", ".join("%.17g" % v for v in s[k]) for k in ("q", "qd", "u", "tau"))
               + (s["tau_c"],)))


def run_probe(states):
    lines = set_lines(TRACK_SWITCHES)
    for s in states:
        lines.append("track " + " ".join("%.17g" % v for v in (
            s["q"] + s["qd"] + s["u"] + s["tau"] + [s["tau_c"]])))
    return [ln for ln in probe_run(lines) if ln != "ok"]


def case_accel(info, check, contact, seed):
    """>= 200 random states: the 7 minimal accelerations and the 6 joint
    accelerations of the C model (ps_model_deriv_ext) vs the reference.
    Airborne: the C tyre forces must be exactly zero, the energy is compared
    too. Contact: the C model's tyre forces (rear, front; fz up, fx forward,
    world axes) are applied in the reference at the wheel's point
    wheel_radius below the axle."""
    m = model()
    label = "track contact" if contact else "track airborne"
    states = sample_track_states(m, N_STATES, seed, contact)
    out = run_probe(states)
    if not check(len(out) == len(states), "%d answers for %d states" % (len(out), len(states))):
        return False
    groups = {"frame x/z/pitch": (0, 3), "crank/front": (3, 5), "feet": (5, 7)}
    worst = {k: (0.0, None) for k in list(groups) + ["joint", "rear = G crank"]}
    w_energy = w_pos = w_vel = 0.0
    n_force = [0, 0]
    f_max = [0.0, 0.0]   # max |fz|, |fx|
    w_axle = 0.0         # error if the forces acted at the axle instead
    errors = 0
    ok = True
    for s, ln in zip(states, out):
        f = ln.split()
        if f[0] != "track":
            errors += 1
            if errors <= 3:
                print("  FAIL %s: C answered '%s' at %s" % (label, ln, fmt(s)))
            continue
        c = [float(v) for v in f[1:-1]]
        qdd_c, rear_c, jacc_c = c[0:7], c[7], c[8:14]
        fz, fx = c[14:16], c[16:18]
        energy_c, pos, vel = c[18], c[19], c[20]
        forces = None
        if contact:
            forces = [(fx[0], fz[0]), (fx[1], fz[1])]
            for w in (0, 1):
                n_force[w] += fz[w] > 0.0
                f_max = [max(f_max[0], abs(fz[w])), max(f_max[1], abs(fx[w]))]
        else:
            if fz != [0.0, 0.0] or fx != [0.0, 0.0]:
                ok = check(False, "%s: C tyre forces fz %s fx %s not zero at %s"
                           % (label, fz, fx, fmt(s)))
        qdd, jacc = m.accel(s["q"], s["qd"], s["tau"], s["tau_c"], forces)
        scale = max(max(abs(v) for v in qdd + jacc), 1.0)
        if contact:
            alt, _ = m.accel(s["q"], s["qd"], s["tau"], s["tau_c"], forces, force_radius=0.0)
            w_axle = max(w_axle, max(abs(a - b) for a, b in zip(alt, qdd_c)) / scale)
        for key, (a, b) in groups.items():
            e = max(abs(qdd_c[i] - qdd[i]) for i in range(a, b)) / scale
            if e > worst[key][0]:
                worst[key] = (e, (s, qdd, qdd_c))
        e = max(abs(jacc_c[i] - jacc[i]) for i in range(6)) / scale
        if e > worst["joint"][0]:
            worst["joint"] = (e, (s, jacc, jacc_c))
        e = abs(rear_c - m.p["gear_ratio"] * qdd[3]) / scale
        if e > worst["rear = G crank"][0]:
            worst["rear = G crank"] = (e, (s, [m.p["gear_ratio"] * qdd[3]], [rear_c]))
        if not contact:
            e_ref = m.energy(s["q"], s["qd"])
            w_energy = max(w_energy, abs(energy_c - e_ref) / max(abs(e_ref), 1.0))
        w_pos, w_vel = max(w_pos, pos), max(w_vel, vel)
    for key, (e, _) in worst.items():
        info("%s: %s accel max relative error %.3g over %d states" % (label, key, e, len(states)))
    info("%s: C loop error of the built states max %.3g m, %.3g m/s%s"
         % (label, w_pos, w_vel, "" if contact else
            "; energy C vs reference max relative difference %.3g" % w_energy))
    if contact:
        info("%s: rear tyre in contact in %d states, front in %d (of %d); C forces up to "
             "|fz| %.1f N, |fx| %.1f N; the same forces applied at the axle instead would "
             "differ by %.3g (relative)" % (label, n_force[0], n_force[1], len(states),
                                            f_max[0], f_max[1], w_axle))
        ok &= check(min(n_force) >= len(states) // 2,
                    "tyres in contact in %s states only" % n_force)
        ok &= check(w_axle > 1e3 * REL_TOL, "force point not resolved: %.3g" % w_axle)
    else:
        ok &= check(w_energy <= 1e-12, "energy relative difference %.3g" % w_energy)
    ok &= check(errors == 0, "%s: %d states rejected by the C side" % (label, errors))
    ok &= check(w_pos <= 1e-12 and w_vel <= 1e-11, "loop errors %.3g m, %.3g m/s" % (w_pos, w_vel))
    for key, (e, w) in worst.items():
        if e > REL_TOL:
            s, r, g = w
            print("  FAIL %s: %s accel rel error %.3g at %s\n       reference %s\n       C         %s"
                  % (label, key, e, fmt(s), r, g))
            ok = False
    return ok


# --- reference self-check: work-energy balance ---------------------------------------
WE_FORCES = ((40.0, 300.0), (-25.0, 200.0))   # N, world (x, z), rear and front
WE_TAU_C = 25.0


def _we_deriv(m, y):
    q, qd = list(y[:7]), list(y[7:14])
    y6 = (q[3], q[5], q[6], qd[3], qd[5], qd[6])
    tau, rates, _ = selfcheck._pd_torques(m.legs, y6)  # joint spring-dampers
    qdd, _ = m.accel(q, qd, tau, WE_TAU_C, WE_FORCES)
    power = sum(t * r for t, r in zip(tau, rates)) + WE_TAU_C * qd[3]
    for w in (0, 1):
        power += float(np.dot(WE_FORCES[w], m.contact_point_velocity(q, qd, w)))
    return np.concatenate([qd, qdd, [power]])


def work_energy_residual(m, y0, t_end, h):
    y = np.concatenate([np.asarray(y0, float), [0.0]])
    e0 = m.energy(y[:7], y[7:14])
    knee_min = math.inf
    for _ in range(int(round(t_end / h))):
        k1 = _we_deriv(m, y)
        k2 = _we_deriv(m, y + 0.5 * h * k1)
        k3 = _we_deriv(m, y + 0.5 * h * k2)
        k4 = _we_deriv(m, y + h * k3)
        y = y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        ang = m.joint_angles(y[:7])
        knee_min = min(knee_min, ang[1], ang[4])
    e1 = m.energy(y[:7], y[7:14])
    return abs(e1 - e0 - y[14]), float(y[14]), knee_min, y


def case_work_energy(info, check):
    """RK4 of the reference's 7-DOF equations with joint spring-dampers, a
    crank torque and constant forces at both wheels' contact points (power
    from numpy rigid-body kinematics): |E - E0 - W| at truncation level,
    4th order in h."""
    m = model()
    theta0 = math.radians(75.0)
    legs = m.legs
    y0 = [0.0, 1.0, 0.1, theta0, 0.0, selfcheck.foot_for_ankle(legs, 0, theta0, 0.0),
          selfcheck.foot_for_ankle(legs, 1, theta0, 0.0),
          5.0, 0.3, -0.8, 6.0, 15.0, 0.0, 0.0]
    r1, w, kmin, _ = work_energy_residual(m, y0, 0.25, 5e-4)
    r2, _, _, y = work_energy_residual(m, y0, 0.25, 2.5e-4)
    info("track reference RK4 work-energy over 0.25 s: W = %.4f J, |E-E0-W| = %.3g J "
         "(h=5e-4), %.3g J (h=2.5e-4), ratio %.1f, min knee %.1f deg, end pitch %.3f rad"
         % (w, r1, r2, r1 / r2, math.degrees(kmin), y[2]))
    return (check(r2 < 1e-8 * max(abs(w), 1.0), "residual %.3g J" % r2)
            & check(r1 / r2 > 10.0, "convergence ratio %.1f (4th order: ~16)" % (r1 / r2))
            & check(kmin > math.radians(10.0), "knee down to %.1f deg" % math.degrees(kmin)))

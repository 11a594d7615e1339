"""
test_derivation.py - the model's equations of motion (ergometer, trainer,
track) checked against independent derivations (model issue: "verified
against an independent derivation, not only self-consistency").

The references are Lagrange's equations in minimal coordinates, derived by
sympy (method statements at the top of each file):
  tests/deriv/ergometer_lagrange.py  crank angle + two absolute foot angles,
      thigh and shank from closed-form inverse kinematics (3 DOF);
  tests/deriv/track_lagrange.py  frame x, z, pitch, crank angle, front wheel
      spin + the two foot angles (7 DOF; the rear wheel eliminated through
      the gear, the drive ideal), the same IK in the moving, pitching frame,
      the HAT rigid with the frame, external forces at the wheels' contact
      points by virtual work.
The C side is asked through $BUILD/hil/deriv/probe (hil/deriv/probe.c):
ps_model_ergometer_accel (the validation entry point), ps_model_deriv /
ps_model_energy / ps_model_joints at the same states in the model's own
redundant coordinates (the code path the simulator steps), and for the
track the probe's track command (the model's own IK builds the redundant
state; ps_model_deriv_ext with a crank torque).

Cases
  ik_closed_form      the reference's IK closes the loop, knee-forward branch,
                      and its exact partials match finite differences
  work_energy_rk4     the reference's equations conserve energy (RK4, order 4)
  params_derived      segment data computed here from the primary table vs
                      the C side's ps_params_derive
  accel_default       >= 200 random states, default rider: crank, foot and
                      joint accelerations, max relative error <= 1e-9
  accel_other_rider   the same with a non-default rider and ergometer
  model_deriv         ps_model_deriv (passive moments and losses switched
                      off, torques as commands) at the same states, with
                      each leg's crank torque and the work integrands
                      (command + active, passive, constraint)
  model_deriv_passive the same with the Riener & Edrich passive moments on
                      (the reference's own implementation, deriv/riener_edrich.py)
  model_deriv_muscles the same with random activations (Anderson 2007
                      surfaces written here, deriv/anderson.py)
  model_deriv_trainer the trainer model (flywheel through the gear row of the
                      KKT system, drive loss off), muscles and passive on
  model_deriv_hyperextended  one knee at -30..-2 deg (the mirrored IK
                      branch), passive moments on: the C model claims
                      validity past the straight knee
  energy              ps_model_energy vs the reference (up to the fixed
                      HAT's constant potential, which is checked too)
  sim_trajectory      ps_sim (RK4 + projection) end state after 0.4 s vs RK4
                      of the reference equations: 4th-order convergence
  track_work_energy_rk4  the track reference conserves energy: RK4 with joint
                      spring-dampers, a crank torque and constant forces at
                      both contact points (power from numpy kinematics), order 4
  track_accel_airborne  >= 200 random states, both tyres off the ground (the C
                      tyre forces checked to be exactly 0), pitch +-0.3 rad,
                      random rates, joint and crank torques, passive moments
                      and losses off: 7 minimal + 6 joint accelerations, max
                      relative error <= 1e-9; rear = G crank; energy
  track_accel_contact the same with tyres compressed (one or both); the C
                      model's contact forces (fz, fx per wheel) applied in the
                      reference wheel_radius below the axle; the case also
                      shows that the same forces at the axle would not match
The C cases FAIL (never skip) when the probe is missing.
Prints `derivation: N passed, M failed`; exit status 1 on any failure.
"""
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "deriv"))
import anderson  # noqa: E402
import ergometer_lagrange as el  # noqa: E402
import riener_edrich as rie  # noqa: E402
import selfcheck  # noqa: E402
import track_cases  # noqa: E402
from c_probe import (probe_params, probe_run, reference_params, hat_potential,  # noqa: E402
                     set_lines, trainer_crank_inertia)
from states import (NEAR_STRAIGHT_TOL_FACTOR, fmt_state, redundant_state,  # noqa: E402
                    rel_err, sample_states, segment_accels)


N_STATES = 240
REL_TOL = 1e-9

# A non-default rider and ergometer (every parameter the equations use).
OTHER_RIDER = [
    ("rider_mass_kg", 61.5), ("rider_stature_m", 1.64), ("hip_x_m", -0.21),
    ("hip_z_m", 0.70), ("crank_length_m", 0.165), ("crank_inertia_kgm2", 0.035),
    ("ergo_inertia_kgm2", 4.5), ("foot_pedal_x_m", 0.125), ("foot_pedal_z_m", -0.075),
    ("foot_com_x_m", 0.05), ("foot_com_z_m", -0.03), ("trunk_angle_rad", 0.70),
    ("gravity_m_s2", 9.80665),
]
# Switches for the ps_model_deriv path: only the commanded torques act.
DERIV_SWITCHES = [("passive_enable", 0.0), ("losses_enable", 0.0), ("muscles_enable", 0.0)]
# ... and with the passive moments (the reference adds its own Riener & Edrich).
PASSIVE_SWITCHES = [("passive_enable", 1.0), ("losses_enable", 0.0), ("muscles_enable", 0.0)]
# ... and with the muscles too (random activations as states).
MUSCLE_SWITCHES = [("passive_enable", 1.0), ("losses_enable", 0.0), ("muscles_enable", 1.0)]
# Trajectory: ps_sim from the default initial posture at 60 rpm, passive moments
# on, a constant 5 N m knee-flexion command on both legs, 0.4 s (the knees
# stay above 20 deg, inside the reference's minimal coordinates).
SIM_SWITCHES = PASSIVE_SWITCHES + [("init_cadence_rpm", 60.0)]
SIM_TORQUES = [0.0, 5.0, 0.0, 0.0, 5.0, 0.0]
SIM_T_S = 0.4
SIM_REF_STEPS = 1600
SIM_DTS = (1e-3, 5e-4)

passed = 0
failed = 0


def info(msg):
    print("  info " + msg)


def case(name, fn):
    global passed, failed
    try:
        ok = fn()
    except Exception as e:  # a crash of a case is its failure, with the reason
        print("  FAIL %s: %s: %s" % (name, type(e).__name__, e))
        ok = False
    if ok:
        passed += 1
        print("  ok   " + name)
    else:
        failed += 1
        print("  FAIL " + name)


def check(cond, msg):
    if not cond:
        print("  FAIL " + msg)
    return bool(cond)


# --- reference-only cases ----------------------------------------------------------------
def case_ik(model):
    states = [(s["theta"], s["foot"]) for s in sample_states(model, 300, 7)]
    close, knee, fwd = selfcheck.check_ik(model, states)
    # central differences at h = 3e-5: truncation O(h^2) ~ 1e-6 near the
    # 10-degree knee; a misplaced partial would be off by O(0.1..1)
    d1, d2 = selfcheck.check_partials(model, states[:60], h=3e-5)
    info("IK loop closure max %.3g m, knee vs circle intersection max %.3g m; "
         "IK partials vs central differences: first %.3g, second %.3g" % (close, knee, d1, d2))
    return (check(close < 1e-12, "loop closure %.3g m" % close)
            & check(d1 < 1e-5 and d2 < 1e-3, "IK partials %.3g, %.3g" % (d1, d2))
            & check(knee < 1e-12, "knee position %.3g m" % knee)
            & check(fwd, "knee-forward branch"))


def case_work_energy(model):
    theta0 = math.radians(75.0)
    y0 = [theta0, selfcheck.foot_for_ankle(model, 0, theta0, 0.0),
          selfcheck.foot_for_ankle(model, 1, theta0, 0.0), 6.0, 0.0, 0.0]
    r1, w, kmin = selfcheck.work_energy_residual(model, y0, 0.25, 5e-4)
    r2, _, _ = selfcheck.work_energy_residual(model, y0, 0.25, 2.5e-4)
    info("reference RK4 work-energy over 0.25 s: W = %.4f J, |E-E0-W| = %.3g J (h=5e-4), "
         "%.3g J (h=2.5e-4), ratio %.1f, min knee %.1f deg"
         % (w, r1, r2, r1 / r2, math.degrees(kmin)))
    return (check(r2 < 1e-8 * max(abs(w), 1.0), "residual %.3g J" % r2)
            & check(r1 / r2 > 10.0, "convergence ratio %.1f (4th order: ~16)" % (r1 / r2)))


# --- C cases -----------------------------------------------------------------------------
def case_params(table, derived, ref):
    pairs = [("thigh_length", "thigh_length_m"), ("thigh_mass", "thigh_mass_kg"),
             ("thigh_com", "thigh_com_m"), ("thigh_inertia", "thigh_inertia_kgm2"),
             ("shank_length", "shank_length_m"), ("shank_mass", "shank_mass_kg"),
             ("shank_com", "shank_com_m"), ("shank_inertia", "shank_inertia_kgm2"),
             ("foot_mass", "foot_mass_kg"), ("foot_inertia", "foot_inertia_kgm2")]
    ok = True
    worst = 0.0
    for mine, theirs in pairs:
        if theirs not in derived:
            ok &= check(False, "derived %s not listed by the probe" % theirs)
            continue
        e = abs(derived[theirs] - ref[mine]) / abs(ref[mine])
        worst = max(worst, e)
        ok &= check(e < 1e-14, "%s: C %.17g vs %.17g" % (theirs, derived[theirs], ref[mine]))
    info("derived segment data: max relative difference %.3g (%d quantities)"
         % (worst, len(pairs)))
    return ok


def accel_compare(label, overrides, seed):
    table, _ = probe_params(overrides)
    model = el.ErgometerLagrange(reference_params(table))
    states = sample_states(model, N_STATES, seed)
    lines = set_lines(overrides)
    for s in states:
        lines.append("accel " + " ".join("%.17g" % v for v in (
            [s["theta"], s["theta_d"], s["foot"][0], s["foot"][1], s["foot_d"][0],
             s["foot_d"][1]] + s["tau"] + [s["tau_c"]])))
    out = [ln for ln in probe_run(lines) if ln != "ok"]
    if not check(len(out) == len(states), "%d answers for %d states" % (len(out), len(states))):
        return False
    worst = {"crank": (0.0, None), "foot": (0.0, None), "joint": (0.0, None)}
    errors = 0
    for s, ln in zip(states, out):
        f = ln.split()
        if f[0] != "accel":
            errors += 1
            if errors <= 3:
                print("  FAIL %s: C answered '%s' at %s" % (label, ln, fmt_state(s)))
            continue
        c = [float(x) for x in f[1:]]
        tdd, fdd, jdd = model.accel(s["theta"], s["foot"], s["theta_d"], s["foot_d"],
                                    s["tau"], s["tau_c"])
        ref_all = [tdd] + fdd + jdd
        for key, r, g in (("crank", [tdd], c[0:1]), ("foot", fdd, c[1:3]),
                          ("joint", jdd, c[3:9])):
            # error relative to the state's largest acceleration (a component
            # near zero is not divided by itself)
            e = float(np.max(np.abs(np.asarray(g) - np.asarray(r)))) / max(
                float(np.max(np.abs(ref_all))), 1.0)
            if e > worst[key][0]:
                worst[key] = (e, (s, r, g))
    for key, (e, w) in worst.items():
        info("%s: %s accel max relative error %.3g over %d states"
             % (label, key, e, len(states)))
    ok = check(errors == 0, "%s: %d states rejected by the C side" % (label, errors))
    for key, (e, w) in worst.items():
        if e > REL_TOL:
            s, r, g = w
            print("  FAIL %s: %s accel rel error %.3g at %s\n       reference %s\n       C         %s"
                  % (label, key, e, fmt_state(s), r, g))
            ok = False
    return ok


def model_path(overrides, seed, switches=DERIV_SWITCHES, branch=(1, 1), muscles=False,
               kind="ergometer"):
    """Runs the `model` command at the sampled states (crank torque 0: the
    step path has no external crank torque input besides the brake);
    branch -1 for a side samples that knee hyperextended, (-30, -2) deg;
    muscles: random activations in [0, 1] (state["act"]) are sent too;
    kind trainer: the trainer model, its flywheel geared to the crank."""
    table, _ = probe_params(overrides + switches)
    p = reference_params(table)
    if kind == "trainer":
        p["crank_inertia"] = trainer_crank_inertia(table)
    model = el.ErgometerLagrange(p, knee_branch=branch)
    states = sample_states(model, N_STATES, seed)
    rng = np.random.default_rng(seed + 1000)
    for s in states:
        s["tau_c"] = 0.0
        s["act"] = [float(a) for a in rng.uniform(0.0, 1.0, 12)] if muscles else None
    lines = ["kind " + kind] + set_lines(overrides + switches)
    for s in states:
        q, qd = redundant_state(model, s)
        lines.append("model " + " ".join("%.17g" % v for v in q + qd + s["tau"]
                                         + (s["act"] or [])))
    out = [ln for ln in probe_run(lines) if ln != "ok"]
    return table, p, model, states, out


def case_model_deriv(overrides, seed, passive=False, branch=(1, 1), muscles=False,
                     kind="ergometer"):
    """ps_model_deriv at the states: segment and joint accelerations, joint
    angles and rates, loop errors, each leg's torque on the crank, and the
    power integrands of the active/command work, passive work and
    constraint work (PS_QUAD_*). muscles implies passive."""
    switches = (MUSCLE_SWITCHES if muscles else PASSIVE_SWITCHES if passive
                else DERIV_SWITCHES)
    passive = passive or muscles
    table, _, model, states, out = model_path(overrides, seed, switches, branch, muscles, kind)
    if not check(len(out) == len(states), "%d answers for %d states" % (len(out), len(states))):
        return False
    w_acc = w_jacc = w_ang = w_rate = w_pos = w_vel = 0.0
    w_ct = w_pa = w_pp = w_pc = 0.0
    where = None
    errors = 0
    for s, ln in zip(states, out):
        f = ln.split()
        if f[0] != "model":
            errors += 1
            if errors <= 3:
                print("  FAIL model_deriv: C answered '%s' at %s" % (ln, fmt_state(s)))
            continue
        v = [float(x) for x in f[1:]]
        pos, vel, qdd, jacc, jang, jrate = v[1], v[2], v[3:10], v[10:16], v[16:22], v[22:28]
        crank_t, power = v[28:30], v[30:37]
        rates = model.joint_rates(s["theta"], s["foot"], s["theta_d"], s["foot_d"])
        ang = model.joint_angles(s["theta"], s["foot"])
        cmd = s["tau"]
        if muscles:  # active torques count with the commands (PS_QUAD_W_ACTIVE)
            act = anderson.net_active(table, s["act"], ang, rates)
            cmd = [a + b for a, b in zip(cmd, act)]
        pas = rie.passive_all(ang) if passive else [0.0] * 6
        tau = [a + b for a, b in zip(cmd, pas)]
        tdd, fdd, jdd = model.accel(s["theta"], s["foot"], s["theta_d"], s["foot_d"], tau, 0.0)
        w_ct = max(w_ct, rel_err(model.crank_torques(s["theta"], s["foot"], s["theta_d"],
                                                     s["foot_d"], tau, 0.0), crank_t))
        p_cmd = sum(t * r for t, r in zip(cmd, rates))
        p_pas = sum(t * r for t, r in zip(pas, rates))
        w_pa = max(w_pa, abs(power[0] - p_cmd) / max(abs(p_cmd), 1.0))
        w_pp = max(w_pp, abs(power[1] - p_pas) / max(abs(p_pas), 1.0))
        w_pc = max(w_pc, abs(power[6]))
        ref_q = segment_accels(model, s, tdd, fdd)
        e = rel_err(ref_q, qdd)
        if e > w_acc:
            w_acc, where = e, (s, ref_q, qdd)
        w_jacc = max(w_jacc, rel_err(jdd, jacc))
        w_ang = max(w_ang, float(np.max(np.abs(np.asarray(jang) - np.asarray(
            model.joint_angles(s["theta"], s["foot"]))))))
        w_rate = max(w_rate, rel_err(model.joint_rates(s["theta"], s["foot"], s["theta_d"],
                                                       s["foot_d"]), jrate))
        w_pos, w_vel = max(w_pos, pos), max(w_vel, vel)
    label = ((" trainer" if kind == "trainer" else "")
             + (" (muscles, passive on)" if muscles else " (passive on)" if passive else "")) + (
        "".join(" %s knee hyperextended" % ("right", "left")[k] for k in (0, 1)
                if branch[k] < 0))
    info("ps_model_deriv%s: segment accel max rel error %.3g, joint accel %.3g, joint angle "
         "max abs error %.3g rad, joint rate rel %.3g, loop error %.3g m, %.3g m/s"
         % (label, w_acc, w_jacc, w_ang, w_rate, w_pos, w_vel))
    info("ps_model_deriv%s: leg torque on the crank max rel error %.3g; power of commands "
         "rel %.3g, of passive moments rel %.3g; constraint power max |P| %.3g W"
         % (label, w_ct, w_pa, w_pp, w_pc))
    k = NEAR_STRAIGHT_TOL_FACTOR if min(branch) < 0 else 1.0
    ok = check(errors == 0, "model_deriv: %d states rejected by the C side" % errors)
    ok &= check(w_jacc <= REL_TOL, "joint accel rel error %.3g" % w_jacc)
    ok &= check(w_ang <= 1e-12, "joint angle error %.3g rad" % w_ang)
    ok &= check(w_rate <= 1e-12 * k, "joint rate error %.3g" % w_rate)
    ok &= check(w_pos <= 1e-12 and w_vel <= 1e-11 * k,
                "loop errors %.3g m, %.3g m/s" % (w_pos, w_vel))
    ok &= check(w_ct <= REL_TOL * k, "crank torque rel error %.3g" % w_ct)
    ok &= check(w_pa <= 1e-12 * k and w_pp <= 1e-12 * k,
                "power integrands %.3g, %.3g" % (w_pa, w_pp))
    ok &= check(w_pc <= 1e-6 * k, "constraint power %.3g W" % w_pc)
    if w_acc > REL_TOL:
        s, r, g = where
        print("  FAIL model_deriv: accel rel error %.3g at %s\n       reference %s\n       C         %s"
              % (w_acc, fmt_state(s), r, g))
        ok = False
    return ok


def case_energy(overrides, seed):
    table, p, model, states, out = model_path(overrides, seed)
    if not check(len(out) == len(states), "%d answers for %d states" % (len(out), len(states))):
        return False
    offsets, scale = [], 0.0
    for s, ln in zip(states, out):
        f = ln.split()
        if f[0] != "model":
            return check(False, "energy: C answered '%s' at %s" % (ln, fmt_state(s)))
        e_ref = model.energy(s["theta"], s["foot"], s["theta_d"], s["foot_d"])
        offsets.append(float(f[1]) - e_ref)
        scale = max(scale, abs(e_ref))
    offsets = np.asarray(offsets)
    spread = float(np.max(offsets) - np.min(offsets))
    hat = hat_potential(table, p)
    info("energy: C - reference = %.12g J (spread %.3g J over %d states, |E| up to %.1f J); "
         "fixed HAT potential m g z = %.12g J" % (float(np.mean(offsets)), spread, len(states),
                                                  scale, hat))
    off = float(np.mean(offsets))
    return (check(spread <= 1e-11 * scale, "energy spread %.3g J" % spread)
            & check(abs(off) <= 1e-11 * scale or abs(off - hat) <= 1e-11 * scale,
                    "energy offset %.12g J is neither 0 nor the HAT potential %.12g J"
                    % (off, hat)))


def case_sim():
    """ps_sim (RK4, projection) against RK4 of the reference equations at a
    4x finer step: the end state must converge at 4th order."""
    table, _ = probe_params(SIM_SWITCHES)
    model = el.ErgometerLagrange(reference_params(table))

    def f(y):
        tau = [a + b for a, b in zip(SIM_TORQUES, rie.passive_all(
            model.joint_angles(y[0], (y[1], y[2]))))]
        tdd, fdd, _ = model.accel(y[0], (y[1], y[2]), y[3], (y[4], y[5]), tau, 0.0)
        return np.array([y[3], y[4], y[5], tdd, fdd[0], fdd[1]])

    y = np.array([table["init_crank_angle_rad"], table["init_foot_angle_r_rad"],
                  table["init_foot_angle_l_rad"], table["init_cadence_rpm"] * math.pi / 30.0,
                  0.0, 0.0])
    h = SIM_T_S / SIM_REF_STEPS
    knee_min = math.inf
    for _ in range(SIM_REF_STEPS):
        k1 = f(y)
        k2 = f(y + 0.5 * h * k1)
        k3 = f(y + 0.5 * h * k2)
        k4 = f(y + h * k3)
        y = y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        ang = model.joint_angles(y[0], (y[1], y[2]))
        knee_min = min(knee_min, ang[1], ang[4])
    e_ref = model.energy(y[0], (y[1], y[2]), y[3], (y[4], y[5]))
    ok = check(knee_min > math.radians(15.0), "reference knee down to %.1f deg"
               % math.degrees(knee_min))
    lines = set_lines(SIM_SWITCHES)
    for dt in SIM_DTS:
        lines.append("sim %.17g %d 3 %s" % (dt, int(round(SIM_T_S / dt)),
                                             " ".join("%.17g" % t for t in SIM_TORQUES)))
    out = [ln for ln in probe_run(lines) if ln != "ok"]
    errs = []
    for dt, ln in zip(SIM_DTS, out):
        if not ln.startswith("sim "):
            return check(False, "sim dt=%g: C answered '%s'" % (dt, ln))
        v = [float(x) for x in ln.split()[1:]]
        e = float(np.max(np.abs(np.asarray(v[:6]) - y)))
        errs.append(e)
        info("ps_sim RK4 dt=%g over %.1f s: end state max error %.3g (rad, rad/s) vs the "
             "reference at dt=%g; energy C %.10f J vs reference %.10f J; C energy residual "
             "%.3g J; loop error %.3g m" % (dt, SIM_T_S, e, h, v[6], e_ref, v[7], v[9]))
    ratio = errs[0] / errs[1] if len(errs) == 2 and errs[1] > 0 else 0.0
    info("ps_sim convergence ratio (halving dt) %.1f (4th order: 16); reference min knee "
         "%.1f deg" % (ratio, math.degrees(knee_min)))
    ok &= check(len(errs) == 2 and errs[1] < 1e-8, "end state error %s" % errs)
    ok &= check(12.0 < ratio < 20.0, "convergence ratio %.1f" % ratio)
    return ok


def main():
    print("reference: Lagrange, minimal coordinates (tests/deriv/ergometer_lagrange.py)")
    model = el.ErgometerLagrange(el.default_params())
    case("ik_closed_form", lambda: case_ik(model))
    case("work_energy_rk4", lambda: case_work_energy(model))

    def params_case():
        table, derived = probe_params([])
        return case_params(table, derived, reference_params(table))

    case("params_derived", params_case)
    case("accel_default", lambda: accel_compare("default", [], 11))
    case("accel_other_rider", lambda: accel_compare("other rider", OTHER_RIDER, 12))
    case("model_deriv", lambda: case_model_deriv([], 13))
    case("model_deriv_other_rider", lambda: case_model_deriv(OTHER_RIDER, 14))
    case("model_deriv_passive", lambda: case_model_deriv([], 16, passive=True))
    case("model_deriv_muscles", lambda: case_model_deriv([], 19, muscles=True))
    case("model_deriv_trainer", lambda: case_model_deriv([], 20, muscles=True, kind="trainer"))
    case("model_deriv_hyperextended",
         lambda: (case_model_deriv([], 17, passive=True, branch=(-1, 1))
                  & case_model_deriv([], 18, passive=True, branch=(1, -1))))
    case("energy", lambda: case_energy([], 15))
    case("sim_trajectory", case_sim)
    print("reference: Lagrange, minimal coordinates, track (tests/deriv/track_lagrange.py)")
    case("track_work_energy_rk4", lambda: track_cases.case_work_energy(info, check))
    case("track_accel_airborne", lambda: track_cases.case_accel(info, check, False, 31))
    case("track_accel_contact", lambda: track_cases.case_accel(info, check, True, 32))
    print("derivation: %d passed, %d failed" % (passed, failed))
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())

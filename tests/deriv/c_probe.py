"""
c_probe.py - the C side for tests/test_derivation.py: runs $BUILD/hil/deriv/probe
(hil/deriv/probe.c, line protocol described there) and turns the C model's
primary parameter table into the reference's parameters.
"""
import math
import os
import subprocess

BUILD = os.environ.get("BUILD", "build")
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PROBE = os.path.join(ROOT, BUILD, "hil", "deriv", "probe")


class ProbeError(RuntimeError):
    pass


def probe_run(lines):
    """Sends the command lines to the probe, returns its answer lines."""
    if not os.path.isfile(PROBE) or not os.access(PROBE, os.X_OK):
        raise ProbeError("probe %s missing (built by `make test`, hil/deriv/module.mk)" % PROBE)
    res = subprocess.run([PROBE], input="\n".join(lines) + "\n", capture_output=True,
                         text=True, timeout=120)
    if res.returncode != 0:
        raise ProbeError("probe exit %d: %s" % (res.returncode, res.stderr.strip()))
    return res.stdout.splitlines()


def set_lines(overrides):
    return ["set %s %.17g" % (k, v) for k, v in overrides]


def probe_params(overrides):
    out = probe_run(set_lines(overrides) + ["params"])
    table, derived = {}, {}
    for ln in out:
        if ln == "ok" or ln == "end":
            continue
        if ln.startswith("error"):
            raise ProbeError("probe: " + ln)
        dst = table
        if ln.startswith("derived "):
            dst, ln = derived, ln[len("derived "):]
        name, rest = ln.split(" = ", 1)
        dst[name] = float(rest.split()[0])
    return table, derived


def reference_params(t):
    """The reference's parameters computed from the C side's PRIMARY table
    (de Leva fractions scaled here, docs/model.md section 6 and 7)."""
    s = t["rider_stature_m"] / t["deleva_stature_m"]
    mass = t["rider_mass_kg"]
    l_th, l_sh, l_ft = (t["thigh_length_ref_m"] * s, t["shank_length_ref_m"] * s,
                        t["foot_length_ref_m"] * s)
    m_th, m_sh, m_ft = (t["thigh_mass_frac"] * mass, t["shank_mass_frac"] * mass,
                        t["foot_mass_frac"] * mass)
    return {
        "crank_length": t["crank_length_m"],
        "crank_inertia": t["crank_inertia_kgm2"] + t["ergo_inertia_kgm2"],
        "hip_x": t["hip_x_m"], "hip_z": t["hip_z_m"],
        "trunk_angle": t["trunk_angle_rad"],
        "thigh_length": l_th, "shank_length": l_sh,
        "thigh_com": t["thigh_com_frac"] * l_th, "shank_com": t["shank_com_frac"] * l_sh,
        "spindle_x": t["foot_pedal_x_m"], "spindle_z": t["foot_pedal_z_m"],
        "foot_com_x": t["foot_com_x_m"], "foot_com_z": t["foot_com_z_m"],
        "thigh_mass": m_th, "shank_mass": m_sh, "foot_mass": m_ft,
        "thigh_inertia": m_th * (t["thigh_gyr_frac"] * l_th) ** 2,
        "shank_inertia": m_sh * (t["shank_gyr_frac"] * l_sh) ** 2,
        "foot_inertia": m_ft * (t["foot_gyr_frac"] * l_ft) ** 2,
        "g": t["gravity_m_s2"],
    }


def hat_potential(t, p):
    """Constant potential of the fixed HAT: m_hat g z_com."""
    frac = t["thigh_mass_frac"] + t["shank_mass_frac"] + t["foot_mass_frac"]
    m_hat = t["rider_mass_kg"] * (1.0 - 2.0 * frac)
    z = p["hip_z"] + t["hat_com_dist_m"] * math.sin(p["trunk_angle"])
    return m_hat * p["g"] * z


def trainer_crank_inertia(t):
    """Crank-equivalent inertia of the trainer model with the drive loss off:
    crankset + G^2 * trainer axle inertia (direct-drive trainer: the rear
    wheel is off the bike, model.h)."""
    return t["crank_inertia_kgm2"] + t["gear_ratio"] ** 2 * t["trainer_inertia_kgm2"]


def track_reference_params(t):
    """Parameters of the track reference (track_lagrange.py) from the C
    side's PRIMARY table: the leg data as reference_params (but the crank
    inertia is the crankset's alone: no flywheel), the HAT mass as rider
    minus both legs, and the bicycle as listed."""
    p = reference_params(t)
    leg_frac = t["thigh_mass_frac"] + t["shank_mass_frac"] + t["foot_mass_frac"]
    p.update({
        "crank_inertia": t["crank_inertia_kgm2"],
        "gear_ratio": t["gear_ratio"],
        "wheel_radius": t["wheel_radius_m"],
        "frame_mass": t["frame_mass_kg"], "frame_inertia": t["frame_inertia_kgm2"],
        "frame_com_x": t["frame_com_x_m"], "frame_com_z": t["frame_com_z_m"],
        "hat_mass": t["rider_mass_kg"] * (1.0 - 2.0 * leg_frac),
        "hat_inertia": t["hat_inertia_kgm2"], "hat_com_dist": t["hat_com_dist_m"],
        "rear_wheel_mass": t["rear_wheel_mass_kg"],
        "rear_wheel_inertia": t["rear_wheel_inertia_kgm2"],
        "rear_axle_x": t["rear_axle_x_m"], "rear_axle_z": t["rear_axle_z_m"],
        "front_wheel_mass": t["front_wheel_mass_kg"],
        "front_wheel_inertia": t["front_wheel_inertia_kgm2"],
        "front_axle_x": t["front_axle_x_m"], "front_axle_z": t["front_axle_z_m"],
    })
    return p

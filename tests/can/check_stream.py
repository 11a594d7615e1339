"""check_stream.py - checks of a recorded pedalsim frame stream against the
DBC and the runner's CSV log, shared by tests/test-run-cli.sh (log: backend,
--fast) and tests/test-can-vm.sh (SocketCAN on vcan, real candump).

Every frame the simulator sends is tied to the loop tick that produced it:
  - with the log: backend in --fast mode by its timestamp, which is
    (tick + 1) * period exactly (targets/linux/run.h);
  - on a bus, by its place in the sequence of its message: the i-th frame of
    message m after a start at tick0 comes from tick k_i, the i-th tick with
    k mod P(m) == Q(m) mod P(m) (P, Q from GenMsgCycleTime and
    GenMsgStartDelayTime, pedalsim/can_stream.h); the AliveCounter
    (+1 mod 16 per frame) shows that no frame is missing in between.
The CSV row of that tick holds the values the frame must carry, each rounded
to its signal's resolution and saturated to its range.
"""
import math

import pslog

# signal -> (CSV column, transform) per message; transforms map the CSV value
# to the signal's physical unit.
RAD2DEG = 180.0 / math.pi


def _wrap_deg(rad):
    d = rad * RAD2DEG
    d = d - 360.0 * math.floor(d / 360.0)
    return 0.0 if d >= 359.995 else d


DIRECT = {
    "CrankTorque": {"TorqueTotal": ("crank_torque_Nm", None),
                    "TorqueRight": ("crank_torque_right_Nm", None),
                    "TorqueLeft": ("crank_torque_left_Nm", None)},
    "CrankMotion": {"Cadence": ("cadence_rpm", None),
                    "CrankPower": ("crank_power_W", None),
                    "CrankAngle": ("crank_angle_rad", _wrap_deg)},
    "Speed": {"BikeSpeed": ("speed_m_s", None)},
    "Status": {"SimTime": ("t_s", None), "State": ("state", None), "Model": ("model", None)},
    "RunInfo": {"StepCounter": ("step", None), "EffortLevel": ("effort_pct", None),
                "Table": ("table", None), "TargetCadence": ("target_cadence_rpm", None)},
    "Counters": {"OverrunCount": ("overruns", None), "TxDropCount": ("tx_drops", None),
                 "RxRejectCount": ("rx_rejects", None)},
}
JOINTS = ["HipRight", "KneeRight", "AnkleRight", "HipLeft", "KneeLeft", "AnkleLeft"]
JOINT_COLS = ["hip_right", "knee_right", "ankle_right", "hip_left", "knee_left", "ankle_left"]


def due_ticks(cycle_ms, delay_ms, period_us, ticks, first=0):
    p = cycle_ms * 1000 // period_us
    q = (delay_ms * 1000 // period_us) % p
    k0 = first + ((q - first) % p)
    return list(range(k0, ticks, p)), p, q


def accumulators(head, rows):
    """tick -> {signal: value} of the accumulators a stream started at the
    first CSV row must carry (pedalsim/can_stream.h "Accumulators"): crank
    work (trapezoidal rule over each step, floor), distance since the first
    row, completed forward revolutions. Valid for a run that steps once per
    tick from the first row on (no stop, no reset)."""
    col = {h: i for i, h in enumerate(head)}
    out = {}
    energy = 0.0
    r0 = rows[0]
    two_pi = 2.0 * math.pi
    base_rev = math.floor(r0[col["crank_angle_rad"]] / two_pi)
    amax = r0[col["crank_angle_rad"]]
    prev = r0
    for r in rows:
        if r is not r0:
            dt = r[col["t_s"]] - prev[col["t_s"]]
            energy += 0.5 * (prev[col["crank_power_W"]] + r[col["crank_power_W"]]) * dt
        amax = max(amax, r[col["crank_angle_rad"]])
        out[int(r[col["tick"]])] = {
            "AccumEnergy": math.floor(energy) % 2 ** 24,
            "Distance": r[col["distance_m"]] - r0[col["distance_m"]],
            "CrankRevolutions": (math.floor(amax / two_pi) - base_rev) % 65536,
        }
        prev = r
    return out


def compare(db, sched, frames_by_msg, ticks_by_msg, head, rows, suite, tag="", accum=False):
    """Decodes every frame and compares it with the CSV row of its tick (and,
    with accum, the accumulators with their independent recomputation).
    Returns the number of values compared."""
    col = {h: i for i, h in enumerate(head)}
    by_tick = {int(r[col["tick"]]): r for r in rows}
    acc = accumulators(head, rows) if accum else {}
    n = 0
    worst = {}
    bad = []
    for name in sorted(frames_by_msg):
        frames = frames_by_msg[name]
        ticks = ticks_by_msg[name]
        sig = pslog.signal_info(db, name)
        for fr, k in zip(frames, ticks):
            row = by_tick.get(k)
            if row is None:
                continue
            got = pslog.decode(db, fr)
            want = {}
            if name in DIRECT:
                for s, (c, fn) in DIRECT[name].items():
                    v = row[col[c]]
                    want[s] = fn(v) if fn else v
                if name == "Counters":
                    want = {s: v % 65536 for s, v in want.items()}
                if name == "RunInfo":
                    want["StepCounter"] = want["StepCounter"] % 2 ** 32
            if accum and name == "PowerAccum":
                want["AccumEnergy"] = acc[k]["AccumEnergy"]
            if accum and name == "Speed":
                want["Distance"] = acc[k]["Distance"]
            if accum and name == "CrankEvent":
                want["CrankRevolutions"] = acc[k]["CrankRevolutions"]
            elif name == "Joints":
                j = int(got["JointIndex"])
                want[JOINTS[j] + "Angle"] = row[col[JOINT_COLS[j] + "_rad"]]
                want[JOINTS[j] + "ActiveTorque"] = row[col[JOINT_COLS[j] + "_active_Nm"]]
            for s, v in want.items():
                factor, lo, hi = sig[s]
                e = pslog.expected_value(v, factor, lo, hi)
                if s == "AccumEnergy":
                    e = v  # already floored: integer joules
                err = abs(got[s] - e)
                worst[(name, s)] = max(worst.get((name, s), 0.0), err / factor)
                n += 1
                # one resolution step of slack: the encoder rounds the exact
                # double, the CSV holds it with 17 digits
                if err > factor * 1.0001:
                    bad.append("%s.%s tick %d: frame %.6g, CSV %.9g -> %.6g" % (name, s, k, got[s], v, e))
            if name == "Status":
                ff = int(got["FaultFlags"]) & ~256  # SATURATED: below
                cf = int(row[col["fault_flags"]]) & ~256
                n += 1
                if ff != cf:
                    bad.append("Status.FaultFlags tick %d: frame %d, CSV %d" % (k, ff, cf))
    # SATURATED (256): the CSV marks the periods in which a value saturated,
    # a Status frame every one since the Status before (when the CSV has a
    # row for each of those ticks)
    st_ticks = ticks_by_msg.get("Status", [])
    sat_n = 0
    for i, (fr, k) in enumerate(zip(frames_by_msg.get("Status", []), st_ticks)):
        k0 = st_ticks[i - 1] + 1 if i > 0 else 0
        span = [by_tick.get(t) for t in range(k0, k + 1)]
        if any(r is None for r in span):
            continue
        want_sat = any(int(r[col["fault_flags"]]) & 256 for r in span)
        got_sat = bool(int(pslog.decode(db, fr)["FaultFlags"]) & 256)
        sat_n += want_sat
        n += 1
        if want_sat != got_sat:
            bad.append("Status.FaultFlags SATURATED tick %d: frame %d, CSV rows %d..%d %d"
                       % (k, got_sat, k0, k, want_sat))
    if sat_n:
        suite.info("%s%d Status frames carry SATURATED, as the CSV's periods say" % (tag, sat_n))
    suite.check(not bad and n > 0, "%sdecoded values (canmatrix) match the CSV log: %d values" % (tag, n),
                "; ".join(bad[:5]) + (" ... (%d mismatches)" % len(bad) if len(bad) > 5 else ""))
    if worst:
        w = max(worst.items(), key=lambda kv: kv[1])
        suite.info("%slargest difference %.3f resolution steps (%s.%s)" % (tag, w[1], w[0][0], w[0][1]))
    return n


def split_final_status(db, sched, frames, suite, t_us=None, sim_time_s=None):
    """The runner's last frame is an out-of-schedule Status with State STOPPED
    (targets/linux/run.h). Checks it (and its timestamp t_us and SimTime
    when given) and returns (the frames before it, that frame or None)."""
    status_id = sched["Status"][0]
    last = frames[-1] if frames else None
    ok = last is not None and last.id == status_id
    d = pslog.decode(db, last) if ok else {}
    ok = ok and int(d["State"]) == 3
    if ok and t_us is not None:
        ok = last.t_us == t_us
    if ok and sim_time_s is not None:
        ok = abs(d["SimTime"] - sim_time_s) < 5e-4
    suite.check(ok, "the last frame is a final Status, State STOPPED%s%s" % (
        "" if t_us is None else ", one period after the last tick",
        "" if sim_time_s is None else ", SimTime of the last step"),
        "last frame %s" % ("none" if last is None else "%03X at %d us %s" % (last.id, last.t_us, d)))
    return (frames[:-1], last) if ok else (frames, None)


def protection(frames_by_msg, suite, tag=""):
    """Crc of every frame (J1850 over id + data[0..6]) and AliveCounter +1 mod 16."""
    bad_crc = bad_alive = total = 0
    for name, frames in frames_by_msg.items():
        prev = None
        for fr in frames:
            total += 1
            if name != "Joints" and pslog.frame_crc(fr.id, fr.data) != fr.data[7]:
                bad_crc += 1
            a = pslog.alive(fr.data)
            if prev is not None and a != (prev + 1) % 16:
                bad_alive += 1
            prev = a
    suite.check(bad_crc == 0, "%sCRC-8 J1850 of %d frames correct" % (tag, total), "%d bad" % bad_crc)
    suite.check(bad_alive == 0, "%salive counters step by 1 (mod 16) per message" % tag,
                "%d jumps" % bad_alive)

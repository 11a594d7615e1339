"""check_trainer.py OUT - checks the closed-loop sessions recorded by
tests/trainer/vm-session.sh (pedalsim run + ps-trainer on vcan) on the host.

Everything is taken from the simulator's own candump record (its frames and
the controller's, time-stamped with the simulation time in --fast mode) and
decoded with the DBC by python3-canmatrix (tests/can/pslog.py): per-revolution
power and cadence from the CrankEvent accumulators (2 pi dAccumTorque / dt,
60 dRevolutions / dt), the brake from Flywheel, faults from Status, the
controller's flags from TrainerStatus. The SIM expectation is computed here
from the road formula with the parameter values `pedalsim params` prints.

Prints the measured figures (settle time, overshoot, fallback latency ...)
and "check_trainer: N passed, M failed". Run with /usr/bin/python3.
"""
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "can"))
import pslog  # noqa: E402

BASE = 0x100
ID = {"BrakeCommand": 0x101, "CrankMotion": 0x111, "Flywheel": 0x112, "CrankEvent": 0x113,
      "Status": 0x118, "TrainerStatus": 0x120}
S = pslog.Suite("check_trainer")


def params():
    """Model parameters as `pedalsim params` prints them (name = value unit)."""
    build = os.environ.get("BUILD", "build")
    txt = subprocess.run([os.path.join(build, "pedalsim"), "params"], capture_output=True,
                         text=True, check=True).stdout
    out = {}
    for line in txt.splitlines():
        parts = line.split()
        if len(parts) >= 3 and parts[1] == "=":
            try:
                out[parts[0]] = float(parts[2])
            except ValueError:
                pass
    return out


class Session:
    def __init__(self, db, out, name):
        self.name = name
        self.frames = pslog.parse_candump(os.path.join(out, name + ".bus.log"))
        self.by = {k: [] for k in ID}
        for f in self.frames:
            for k, i in ID.items():
                if f.id == i:
                    self.by[k].append((f.t_us * 1e-6, pslog.decode(db, f)))
        self.revs = self._revolutions()

    def _revolutions(self):
        """(time, power W, cadence rpm) of each group of revolutions between two
        consecutive crank events; the first event (end of the partial first
        revolution) is the starting point."""
        out, prev = [], None
        for t, v in self.by["CrankEvent"]:
            r = int(round(v["CrankRevolutions"]))
            tm = int(round(v["LastCrankEventTime"] * 1024))
            q = int(round(v["AccumTorque"] * 32))
            if prev is None:
                if r != 0:
                    prev = (r, tm, q)
                continue
            if r != prev[0]:
                dr = (r - prev[0]) % 65536
                dt = ((tm - prev[1]) % 65536) / 1024.0
                dq = ((q - prev[2]) % 65536) / 32.0
                if dt > 0:
                    out.append((t, 2 * math.pi * dq / dt, 60.0 * dr / dt))
                prev = (r, tm, q)
        return out

    def window(self, t0, t1, col):
        return [x[col] for x in self.revs if t0 <= x[0] <= t1]


def stats(xs):
    if not xs:
        return float("nan"), float("nan"), float("nan"), float("nan")
    m = sum(xs) / len(xs)
    sd = math.sqrt(max(0.0, sum((x - m) ** 2 for x in xs) / len(xs)))
    return m, sd, min(xs), max(xs)


def erg(db, out, name):
    s = Session(db, out, name)
    S.info("%s: %d frames, %d revolution groups" % (name, len(s.frames), len(s.revs)))
    p200, _, _, _ = stats(s.window(6.0, 8.0, 1))
    S.info("%s: ERG 200 W before the step: %.1f W per revolution (6..8 s)" % (name, p200))
    # step 200 -> 400 W at 8 s
    after = [x for x in s.revs if 8.0 < x[0] <= 18.0]
    last_out = 8.0
    for t, p, _ in after:
        if abs(p - 400.0) > 20.0:
            last_out = t
    settle = last_out - 8.0
    over = (max(p for _, p, _ in after) - 400.0) / 4.0 if after else float("nan")
    m, sd, lo, hi = stats(s.window(13.0, 18.0, 1))
    cm, _, _, _ = stats(s.window(13.0, 18.0, 2))
    S.check(abs(m - 400.0) <= 20.0 and lo >= 380.0 and hi <= 420.0,
            "%s: ERG 400 W at %.1f rpm: %.1f W per revolution (range %.1f..%.1f) within +-5 %%"
            % (name, cm, m, lo, hi))
    S.check(sd <= 8.0, "%s: no sustained oscillation: sd %.2f W over 13..18 s" % (name, sd))
    S.check(abs(cm - 90.0) <= 3.0, "%s: the rider holds %.1f rpm (target 90)" % (name, cm))
    S.check(settle <= 6.0, "%s: settles within +-5 %% %.2f s after the step (limit 6 s)"
            % (name, settle))
    S.info("%s: ERG step 200 -> 400 W: settle time %.2f s, overshoot %.1f %% "
           "(per-revolution crank power)" % (name, settle, over))
    # cadence 90 -> 50 at 18 s, ERG 400 W: the guard (60 rpm) engages
    cm50, _, clo, _ = stats(s.window(34.0, 44.0, 2))
    pm50, _, _, _ = stats(s.window(34.0, 44.0, 1))
    want = 400.0 * cm50 / 60.0
    guard = [v["SpiralGuard"] for t, v in s.by["TrainerStatus"] if t >= 26.0]
    fail = [v["FailSafe"] for t, v in s.by["TrainerStatus"]]
    low = min((c for t, _, c in s.revs if t > 18.0), default=float("nan"))
    S.check(abs(cm50 - 50.0) <= 3.0, "%s: cadence drop: %.1f rpm (target 50)" % (name, cm50))
    S.check(guard and all(g == 1 for g in guard),
            "%s: TrainerStatus.SpiralGuard = 1 below 60 rpm (%d frames)" % (name, len(guard)))
    S.check(abs(pm50 - want) <= 0.05 * want,
            "%s: guarded power %.1f W = 400 W x %.1f / 60 rpm = %.1f W within 5 %%"
            % (name, pm50, cm50, want))
    S.check(low > 30.0, "%s: no stall: lowest revolution cadence %.1f rpm" % (name, low))
    S.check(not any(fail), "%s: the controller never failed safe" % name)
    return s, settle, over


def sim_grade(db, out, prm):
    s = Session(db, out, "sim")
    G = 2.0  # hil/scenarios/sim-grade.scn: param gear_ratio 2
    r = prm["wheel_radius_m"]
    g = prm["gravity_m_s2"]
    eta = prm["drive_efficiency"]
    c0, c1 = prm["trainer_coulomb_Nm"], prm["trainer_viscous_Nms"]
    m = 86.2 + 6.8  # the scenario's `user 86.2 6.8`

    def expected(grade, cad):
        v = cad / 60.0 * 2 * math.pi * G * r
        beta = math.atan(grade)
        road = v * (0.5 * 0.51 * v * v + m * g * (0.004 * math.cos(beta) + math.sin(beta)))
        w = v / r
        return v, (road + c0 * w + c1 * w * w) / eta

    p0, _, _, _ = stats(s.window(16.0, 20.0, 1))
    ca0, _, _, _ = stats(s.window(16.0, 20.0, 2))
    p8, sd8, _, _ = stats(s.window(45.0, 50.0, 1))
    ca8, _, _, _ = stats(s.window(45.0, 50.0, 2))
    v0, e0 = expected(0.0, ca0)
    v8, e8 = expected(0.08, ca8)
    S.check(v8 < v0 and ca8 < ca0 and p8 > p0,
            "SIM 0 -> 8 %%: speed %.2f -> %.2f m/s, cadence %.1f -> %.1f rpm fall, power %.1f -> "
            "%.1f W rises" % (v0, v8, ca0, ca8, p0, p8))
    S.check(abs(p0 - e0) <= 0.03 * e0,
            "SIM 0 %%: %.1f W vs the road formula %.1f W (within 3 %%)"
            % (p0, e0))
    S.check(abs(p8 - e8) <= 0.03 * e8,
            "SIM 8 %%: %.1f W (sd %.1f) vs the road formula %.1f W at %.2f m/s (within 3 %%)"
            % (p8, sd8, e8, v8))
    fl = [v for t, v in s.by["Flywheel"] if 45.0 <= t <= 50.0]
    if fl:
        pb = sum(v["BrakeTorqueActual"] * v["FlywheelSpeed"] * 2 * math.pi / 60 for v in fl) / len(fl)
        S.info("SIM 8 %%: brake power %.1f W (Flywheel frames), road formula alone %.1f W"
               % (pb, expected(0.08, ca8)[1] * eta - c0 * v8 / r - c1 * (v8 / r) ** 2))


def kill(db, out):
    s = Session(db, out, "kill")
    cmds = [t for t, _ in s.by["BrakeCommand"]]
    gaps = [(a, b) for a, b in zip(cmds, cmds[1:]) if b - a > 0.05]
    if not S.check(len(gaps) == 1, "kill: one gap in the controller's BrakeCommand frames "
                                   "(%d found)" % len(gaps)):
        return
    t_last, t_back = gaps[0]
    fb = [t for t, v in s.by["Flywheel"] if t > t_last and v["BrakeMode"] == 5]
    flag = [t for t, v in s.by["Status"] if t > t_last and int(v["FaultFlags"]) & 1]
    S.check(fb and fb[0] - t_last <= 0.100,
            "kill: fallback applied %.0f ms after the last BrakeCommand (Flywheel.BrakeMode "
            "FALLBACK; limit 100 ms)" % ((fb[0] - t_last) * 1e3 if fb else -1))
    S.check(flag and flag[0] - t_last <= 0.200,
            "kill: Status.FaultFlags BRAKE_FALLBACK %.0f ms after it (next 100-ms heartbeat)"
            % ((flag[0] - t_last) * 1e3 if flag else -1))
    back = [t for t, v in s.by["Flywheel"] if t > t_back and v["BrakeMode"] == 1]
    unflag = [t for t, v in s.by["Status"] if t > t_back and not int(v["FaultFlags"]) & 1]
    S.check(back and back[0] - t_back <= 0.020 and unflag,
            "kill: restarted controller in control %.0f ms after its first frame, flag cleared"
            % ((back[0] - t_back) * 1e3 if back else -1))
    S.info("kill: controller silent from %.3f s to %.3f s of simulation time" % (t_last, t_back))
    end = max(x[0] for x in s.revs)
    pm, _, lo, hi = stats(s.window(end - 5.0, end, 1))
    S.check(abs(pm - 300.0) <= 15.0 and end - t_back >= 8.0,
            "kill: ERG resumed: %.1f W (range %.1f..%.1f) over the last 5 s, %.1f s after the "
            "restart" % (pm, lo, hi, end - t_back))


def main():
    out = sys.argv[1]
    db = pslog.load_db()
    prm = params()
    status = {}
    with open(os.path.join(out, "status.txt")) as fh:
        for line in fh:
            p = line.split()
            if len(p) >= 2:
                status[(p[0], p[1])] = p[2] if len(p) > 2 else ""
    for n in ("erg1", "erg2", "sim", "kill"):
        S.check(status.get((n, "sim_exit")) == "0", "%s: pedalsim run exit 0" % n)
    for n in ("erg1", "erg2", "sim"):
        with open(os.path.join(out, n + ".sim.err")) as fh:
            txt = fh.read()
        S.check(" 0 timeouts" in txt and " 0 fallbacks" in txt,
                "%s: lock-step without timeouts, no fallback" % n)
    erg(db, out, "erg1")
    with open(os.path.join(out, "erg1.sim.csv"), "rb") as a, \
            open(os.path.join(out, "erg2.sim.csv"), "rb") as b:
        da, dbb = a.read(), b.read()
    S.check(da == dbb and len(da) > 0, "erg-step twice: the two CSV files are bit identical "
                                      "(%d bytes)" % len(da))
    sim_grade(db, out, prm)
    kill(db, out)
    with open(os.path.join(out, "kill2.ctl.err")) as fh:
        txt = fh.read()
    S.check("(in fail-safe)" in txt, "the controller failed safe when the simulator's frames "
                                    "stopped: " + txt.strip().replace("ps-trainer: ", ""))
    for n in ("erg1", "sim"):
        S.info("%s: %s ms of wall time for the session" % (n, status.get((n, "wall_ms"), "?")))
    return S.summary()


if __name__ == "__main__":
    sys.exit(main())

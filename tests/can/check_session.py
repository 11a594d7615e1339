"""check_session.py OUT_DIR - the host-side checks of tests/test-can-vm.sh
on what tests/can/vm-session.sh recorded on a real vcan:

 (1) stream: every message's frame count is exactly the DBC schedule over
     the run's ticks, then one final Status (STOPPED), CRC and alive
     counters hold, the wall-clock rate per
     message (real candump timestamps) matches the cycle time, the values
     decoded with python3-canmatrix match the runner's CSV log;
 (2) control: START / STOP / RESET sent with cansend show up in the Status
     and RunInfo frames (state, step counter, effort level);
 (3) malformed frames (wrong DLC, bad CRC, repeated and skipped counters,
     out-of-range value, unknown identifier, remote frame, two floods) are
     rejected and counted exactly (runner statistics, Counters frame, Status
     fault bits), frames outside the block never reach the runner, and the
     loop keeps its rate during the floods;
 (4) canplayer: the replayed slice arrives unchanged at a second consumer.
Prints "check_session: N passed, M failed"; exit 1 on a failure.
"""
import json
import os
import re
import sys

import check_stream
import pslog

STATE = {0: "INIT", 1: "IDLE", 2: "RUNNING", 3: "STOPPED", 4: "FAULT"}
FAULT_RX_REJECT = 8
FAULT_CONTROL_STALE = 16
FAULT_BUS_ERROR = 512


def read_session(path):
    sess = {"send": [], "flood": []}
    with open(path) as f:
        for line in f:
            w = line.split()
            if not w:
                continue
            if w[0] == "send":
                sess["send"].append((float(w[1]), w[2], w[3]))
            elif w[0] == "flood_start":
                sess["flood"].append([float(w[1]), None, w[2]])
            elif w[0] == "flood_end":
                sess["flood"][-1][1] = float(w[1])
            elif w[0] in ("burst_start", "burst_end"):
                sess[w[0]] = float(w[1])
            else:
                sess[w[0]] = w[1] if len(w) > 1 else ""
    return sess


def stat(err, pattern, cast=int):
    m = re.search(pattern, err, re.M)
    return cast(m.group(1)) if m else None


def main():
    out = sys.argv[1]
    s = pslog.Suite("check_session")
    db = pslog.load_db()
    sched = pslog.schedule(db)
    plan = json.load(open(os.path.join(out, "plan.json")))
    sess = read_session(os.path.join(out, "session.txt"))
    err = open(os.path.join(out, "run.err")).read()
    rate = int(sess.get("rate", "1000"))
    period_us = 1000000 // rate

    s.check(sess.get("runner_exit") == "0" and "stopped by SIGINT" in err,
            "runner on vcan0 stopped by SIGINT, exit 0", "exit %s" % sess.get("runner_exit"))
    for line in err.splitlines():
        if line.startswith("  ") and any(k in line for k in ("periods", "latency", "compute", "overruns",
                                                              "tx frames", "rx frames", "kernel", "control")):
            s.info("runner:%s" % line[1:])
    bus = pslog.parse_candump(os.path.join(out, "bus.log"), strict=False)
    raw = open(os.path.join(out, "bus.log")).read()
    s.check("DROPCOUNT" not in raw and len(bus) > 0,
            "candump -L recorded %d frames on vcan0 without a receive drop" % len(bus))

    # ---- (1) the stream ------------------------------------------------------------------
    ticks = stat(err, r"^  periods: (\d+) of")
    if not ticks or not s.check(os.path.exists(os.path.join(out, "run.csv")), "runner wrote its CSV log"):
        s.check(False, "runner statistics (periods) on stderr", err[-300:])
        return s.summary()
    skipped = stat(err, r"deadlines skipped: (\d+)") or 0
    overruns = stat(err, r"^  overruns: (\d+)") or 0
    tx_ids = {v[0]: k for k, v in sched.items()}
    frames_by_msg = {k: [] for k in sched}
    body, final = check_stream.split_final_status(db, sched, [f for f in bus if f.id in tx_ids], s)
    for f in body:
        frames_by_msg[tx_ids[f.id]].append(f)
    ticks_by_msg = {}
    bad = []
    for name, (cid, cyc, dly) in sorted(sched.items(), key=lambda kv: kv[1][0]):
        want, p, q = check_stream.due_ticks(cyc, dly, period_us, ticks or 0)
        got = frames_by_msg[name]
        ticks_by_msg[name] = want[:len(got)]
        if len(got) != len(want):
            bad.append("%s %d frames, schedule %d" % (name, len(got), len(want)))
    s.check(ticks and not bad, "every message sent exactly per its cycle time over %s ticks" % ticks,
            "; ".join(bad))
    check_stream.protection(dict(frames_by_msg, Status=frames_by_msg["Status"] + ([final] if final else [])), s)

    # wall-clock rate: a stall longer than 100 periods drops deadlines
    # (targets/linux/rt_loop.h), which lowers the rate by ticks/(ticks+skipped)
    scale = (ticks / float(ticks + skipped)) if ticks else 1.0
    worst = 0.0
    lines = []
    for name, (cid, cyc, dly) in sorted(sched.items(), key=lambda kv: kv[1][0]):
        fr = frames_by_msg[name]
        if len(fr) < 3:
            continue
        span = (fr[-1].t_us - fr[0].t_us) * 1e-6
        hz = (len(fr) - 1) / span
        nominal = 1000.0 / cyc * scale
        dev = abs(hz / nominal - 1.0)
        worst = max(worst, dev)
        lines.append("%s %.2f Hz (DBC %.2f)" % (name, hz, 1000.0 / cyc))
    s.info("wall-clock rates on vcan0 (candump timestamps): " + ", ".join(lines))
    s.info("loop: %s ticks at %d Hz, %d overruns, %d deadlines skipped" % (ticks, rate, overruns, skipped))
    s.check(len(lines) == len(sched) and worst <= 0.02, "wall-clock rate of every message within 2 %% of its DBC cycle time "
                           "(worst %.2f %%)" % (100 * worst))
    # Timing frames: the real-time figures of each 100 ms window
    tim = [pslog.decode(db, f) for f in frames_by_msg["Timing"]]
    comp_mean = stat(err, r"^  step compute: min [0-9.]+ mean ([0-9.]+)", float)
    comp_max = stat(err, r"^  step compute: .* max ([0-9.]+) us", float)
    lat_max = stat(err, r"^  wake-up latency: .* max ([0-9.]+) us", float)
    sane = [d for d in tim[1:] if 0 < d["StepComputeMean"] <= d["StepComputeMax"] and
            d["WakeLatencyMean"] <= d["WakeLatencyMax"]]
    avg = sum(d["StepComputeMean"] for d in tim[1:]) / max(1, len(tim) - 1)
    s.info("Timing frames: mean of StepComputeMean %.0f us (runner's overall mean %.1f us), largest "
           "StepComputeMax %.0f us, WakeLatencyMax %.0f us" % (
               avg, comp_mean or 0, max(d["StepComputeMax"] for d in tim), max(d["WakeLatencyMax"] for d in tim)))
    s.check(len(tim) > 10 and len(sane) == len(tim) - 1 and
            max(d["StepComputeMax"] for d in tim) <= min(8191, comp_max + 1) and
            max(d["WakeLatencyMax"] for d in tim) <= min(8191, lat_max + 1),
            "Timing frames carry the loop's compute and latency figures (0 < mean <= max, max within "
            "the run's maxima)")
    head, rows = pslog.load_csv(os.path.join(out, "run.csv"))
    s.check(len(rows) == ticks, "CSV log: one row per tick (%d)" % len(rows))
    check_stream.compare(db, sched, frames_by_msg, ticks_by_msg, head, rows, s, tag="vcan0: ")

    # ---- (2) control ----------------------------------------------------------------------
    status = [(f.t_us * 1e-6, pslog.decode(db, f)) for f in frames_by_msg["Status"]]
    ctrl_frames = [f for f in bus if f.id == 0x100 and len(f.data) == 8]
    sends = sess["send"]
    want_state = {"START": 2, "STOP": 3, "RESET": 1}
    problems = []
    for i, (t_send, label, arg) in enumerate(sends):
        if label not in want_state:
            continue
        data = bytes.fromhex(arg.split("#")[1])
        t_bus = next((f.t_us * 1e-6 for f in ctrl_frames if f.data == data and f.t_us * 1e-6 >= t_send - 0.05), None)
        if t_bus is None:
            problems.append("%s not on the bus" % label)
            continue
        t_next = next((t for (t, l, a) in sends[i + 1:] if l in want_state), 1e30)
        after = [(t, d) for (t, d) in status if t > t_bus and t < t_next]
        reached = next((t for (t, d) in after if int(d["State"]) == want_state[label]), None)
        if reached is None or reached - t_bus > 0.5:
            problems.append("%s at %.3f: state %s not shown within 0.5 s (%s)" % (
                label, t_bus, STATE[want_state[label]], [STATE[int(d["State"])] for t, d in after[:3]]))
            continue
        held = [int(d["State"]) for (t, d) in after if t >= reached]
        if any(x != want_state[label] for x in held):
            problems.append("%s: state left %s before the next command" % (label, STATE[want_state[label]]))
        s.info("%-5s on the bus at %.3f s: Status shows %s after %.0f ms" % (
            label, t_bus - bus[0].t_us * 1e-6, STATE[want_state[label]], 1e3 * (reached - t_bus)))
    s.check(not problems, "START / STOP / RESET (cansend) change the state seen in Status frames",
            "; ".join(problems))

    # step counter: +1 per tick while RUNNING, frozen while STOPPED, 0 while
    # IDLE - over every tick of the CSV, and in the RunInfo frames
    col = {h: i for i, h in enumerate(head)}
    bad_ticks = []
    prev_step = None
    for r in rows:
        st, step = int(r[col["state"]]), int(r[col["step"]])
        if st == 2:
            ok_ = prev_step is not None and step == prev_step + 1
        elif st == 3:
            ok_ = prev_step is not None and step == prev_step
        elif st == 1:
            ok_ = step == 0
        else:
            ok_ = False
        if not ok_:
            bad_ticks.append("tick %d: %s at step %d (before: %s)" % (int(r[0]), STATE.get(st), step, prev_step))
        prev_step = step
    per_block = 100000 // period_us
    states = [int(r[col["state"]]) for r in rows]
    for (fa, ka), (fb, kb) in zip(zip(frames_by_msg["RunInfo"], ticks_by_msg["RunInfo"]),
                                  zip(frames_by_msg["RunInfo"][1:], ticks_by_msg["RunInfo"][1:])):
        if all(x == 2 for x in states[ka:kb + 1]):
            d = pslog.decode(db, fb)["StepCounter"] - pslog.decode(db, fa)["StepCounter"]
            if d != per_block:
                bad_ticks.append("RunInfo at tick %d: +%d steps while running" % (kb, d))
    s.check(not bad_ticks, "step counter +1 per tick while RUNNING (+%d per RunInfo), frozen while STOPPED, "
                           "0 while IDLE" % per_block, "; ".join(bad_ticks[:4]))
    efforts = [r[col["effort_pct"]] for r in rows]
    seq = [e for i, e in enumerate(efforts) if i == 0 or e != efforts[i - 1]]
    s.check(seq == plan["expect"]["efforts"], "EffortLevel of every accepted Control frame applied at once "
                                              "(effort in use: %s)" % seq)
    cl = stat(err, r"^  control: (.*)$", str)
    s.check(cl == "3 start, 2 stop, 1 reset, %d applied, 0 refused" % plan["expect"]["accepted_control"],
            "runner applied every valid Control frame once (%s)" % cl)

    # ---- (3) rejections ------------------------------------------------------------------------
    rx = re.search(r"^  rx frames: (\d+), accepted (\d+), rejected (\d+) \((.*)\)$", err, re.M)
    kernel = stat(err, r"^  rx kernel drops: (\d+)")
    counts = {}
    if rx:
        for part in rx.group(4).split(", "):
            k, v = part.rsplit(" ", 1)
            counts[k] = int(v)
    total = int(rx.group(3)) if rx else -1
    s.info("rejected %d: %s; kernel drops (SO_RXQ_OVFL) %s" % (total, counts, kernel))
    exp = plan["expect"]
    exact = {k: v for k, v in exp["reject"].items() if k not in ("unknown id", "bad dlc")}
    s.check(all(counts.get(k) == v for k, v in exact.items()),
            "bad CRC, repeated and skipped counter, out-of-range value, remote frame: each rejected and "
            "counted once", str({k: counts.get(k) for k in exact}))
    want_ud = exp["reject"]["unknown id"] + exp["reject"]["bad dlc"]
    got_ud = counts.get("unknown id", 0) + counts.get("bad dlc", 0)
    flood_ok = (kernel is not None and counts.get("unknown id", 0) >= 1 and counts.get("bad dlc", 0) >= 1 and
                got_ud + kernel == want_ud)
    s.check(flood_ok, "every unknown-id and wrong-DLC frame (%d, %d of them in floods) counted: rejected "
                      "%d + %d + kernel drops %s; frames outside the block / 29-bit never reach the runner"
            % (want_ud, exp["flood"], counts.get("unknown id", 0), counts.get("bad dlc", 0), kernel))
    s.check(rx is not None and total == sum(counts.values()), "rejected total = sum of the reasons (%d)" % total)
    last_cnt = pslog.decode(db, frames_by_msg["Counters"][-1]) if frames_by_msg["Counters"] else None
    s.check(last_cnt is not None and int(last_cnt["RxRejectCount"]) == total % 65536,
            "last Counters frame: RxRejectCount %s = runner's total" % (last_cnt and int(last_cnt["RxRejectCount"])))
    flagged = any(int(d["FaultFlags"]) & FAULT_RX_REJECT for (t, d) in status
                  if sess["burst_start"] < t < sess["burst_end"] + 0.5)
    s.check(flagged, "Status raises RX_REJECT after the malformed frames")
    t_sig = float(sess["sigint"])
    stale = [int(d["FaultFlags"]) & FAULT_CONTROL_STALE for (t, d) in status if t_sig - 0.4 < t < t_sig]
    s.check(stale and all(stale), "Status raises CONTROL_STALE once Control is silent > 1 s")

    # error frames: enabled with CAN_RAW_ERR_FILTER, counted by class
    el = stat(err, r"^  error frames: (.*)$", str) or ""
    want_el = exp["error_frames"]
    s.check(el == want_el, "error frames counted by class: %s" % el, "want %s" % want_el)
    t_err, t_err_end = float(sess["errframes"]), float(sess["errframes_end"])
    flagged = any(int(d["FaultFlags"]) & FAULT_BUS_ERROR for (t, d) in status if t_err < t < t_err_end + 0.5)
    s.check(flagged, "Status raises BUS_ERROR after the error frames")

    # the loop's rate during the floods
    for fs, fe, label in sess["flood"]:
        fr = [f for f in frames_by_msg["CrankTorque"] if fs <= f.t_us * 1e-6 <= fe]
        span = fe - fs
        gaps = [(b.t_us - a.t_us) * 1e-3 for a, b in zip(fr, fr[1:])]
        hz = len(fr) / span if span > 0 else 0
        s.info("%s: %.3f s, CrankTorque %d frames = %.1f Hz, largest gap %.1f ms" % (
            label, span, len(fr), hz, max(gaps) if gaps else 0))
        s.check(len(fr) >= 3 and abs(hz / 100.0 - 1.0) <= 0.15 and max(gaps) < 100.0,
                "%s: the stream keeps its rate (100 Hz within 15 %%, no gap of 100 ms)" % label)

    # the runner's own record (--candump): what it sent is what candump saw;
    # what it received is every data frame it read
    tee = pslog.parse_candump(os.path.join(out, "tee.log"))
    tee_tx = [(f.id, f.data) for f in tee if f.id in tx_ids]
    bus_tx = [(f.id, f.data) for f in bus if f.id in tx_ids]
    rx_n = stat(err, r"^  rx frames: (\d+),")
    s.check(tee_tx == bus_tx and len(tee) - len(tee_tx) == rx_n,
            "--candump record: the %d frames sent equal candump's, plus the %s frames read" % (len(tee_tx), rx_n),
            "%d/%d sent, %d read" % (len(tee_tx), len(bus_tx), len(tee) - len(tee_tx)))

    # ---- (4) canplayer ----------------------------------------------------------------------------
    sl = pslog.parse_candump(os.path.join(out, "slice.log"))
    rp = pslog.parse_candump(os.path.join(out, "replay.log"), strict=False)
    same = [(f.id, f.data) for f in sl] == [(f.id, f.data) for f in rp]
    s.check(sess.get("replay_exit") == "0" and len(sl) > 500 and same,
            "canplayer replayed %d recorded frames onto vcan1; the consumer received the same %d frames "
            "in order" % (len(sl), len(rp)))
    vals_same = all(pslog.decode(db, a) == pslog.decode(db, b) for a, b in zip(sl, rp))
    s.check(same and vals_same, "the consumer decodes the same values (canmatrix)")
    if len(sl) > 1 and len(rp) > 1:
        d0 = (sl[-1].t_us - sl[0].t_us) * 1e-6
        d1 = (rp[-1].t_us - rp[0].t_us) * 1e-6
        s.info("replay: recorded span %.3f s, replayed span %.3f s" % (d0, d1))
        s.check(abs(d1 - d0) <= 0.1 * d0 + 0.05, "canplayer kept the recorded timing (within 10 %)")
    return s.summary()


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""test_dbc_canmatrix.py - an independent decoder agrees with pedalsim's
encoder.

build/tests/test_can_stream --candump LOG --csv CSV runs the frame scheduler
on a synthetic rider for a few seconds and writes every frame as a
candump -L log, plus the physical value it handed to the encoder for every
signal of every frame. This test reads the log with python-can's
CanutilsLogReader, decodes it with Debian's python3-canmatrix (neither
written here) using hil/pedalsim.dbc, and checks:
  * every signal of every frame within its resolution of the encoder's
    input (half a step for rounded signals, one step for the floored
    accumulators, modulo 360 deg for the crank angle);
  * every decoded signal has an expected value (nothing silently skipped);
  * Crc (a CRC-8 SAE J1850 written here) and alive counters;
  * frame rates per message against the DBC's GenMsgCycleTime as canmatrix
    reads it, and value tables (VAL_) as canmatrix names them;
  * every message and signal attribute (cycle, start delay, timeout, sender,
    position, sign, factor, offset, range, unit, receivers, comments, start
    values, value tables) read by hil/tools/dbcgen.py, the codec's source,
    as canmatrix reads it.
Ends with "dbc_canmatrix: N passed, M failed".
"""

import csv
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BUILD = os.environ.get("BUILD", "build")
DBC = os.path.join(ROOT, "hil", "pedalsim.dbc")
BIN = os.path.join(ROOT, BUILD, "tests", "test_can_stream")

passed = 0
failed = 0


def case(name, ok, detail=""):
    global passed, failed
    if ok:
        passed += 1
        print("  ok   %s%s" % (name, (": " + detail) if detail else ""))
    else:
        failed += 1
        print("  FAIL %s%s" % (name, (": " + detail) if detail else ""))


def info(name, text):
    print("  info %s: %s" % (name, text))


def crc8_j1850(data):
    crc = 0xFF
    for b in data:
        crc ^= b
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1D) & 0xFF if crc & 0x80 else (crc << 1) & 0xFF
    return crc ^ 0xFF


def main():
    import logging
    logging.basicConfig(level=logging.ERROR)  # canmatrix notes its optional formats
    try:
        import canmatrix.formats
        import can
    except ImportError as e:
        print("  FAIL import: %s (Debian python3-canmatrix and python3-can, "
              "tests/install-deps.sh)" % e)
        print("dbc_canmatrix: 0 passed, 1 failed")
        return 1
    if not os.access(BIN, os.X_OK):
        print("  FAIL %s not built (make)" % BIN)
        print("dbc_canmatrix: 0 passed, 1 failed")
        return 1

    case("crc8 check value 0x4B", crc8_j1850(b"123456789") == 0x4B)

    # canmatrix prints notes about unsupported formats on import; the DBC is what matters
    db = canmatrix.formats.loadp_flat(DBC)
    frames = {f.arbitration_id.id: f for f in db.frames}
    case("canmatrix loads hil/pedalsim.dbc", len(frames) == 18, "%d messages" % len(frames))

    with tempfile.TemporaryDirectory() as tmp:
        log = os.path.join(tmp, "stream.log")
        exp = os.path.join(tmp, "expected.csv")
        r = subprocess.run([BIN, "--candump", log, "--csv", exp, "--seconds", "4"],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        case("encoder writes the candump log", r.returncode == 0, r.stdout.strip())
        if r.returncode != 0:
            print("dbc_canmatrix: %d passed, %d failed" % (passed, failed + 1))
            return 1
        msgs = list(can.CanutilsLogReader(log))
        expected = {}
        with open(exp) as f:
            for row in csv.DictReader(f):
                expected.setdefault(int(row["frame"]), {})[row["signal"]] = (
                    row["message"], float(row["value"]), row["kind"])

    case("python-can reads every frame", len(msgs) == len(expected),
         "%d frames, %d with expected values" % (len(msgs), len(expected)))

    worst = {}
    bad = []
    uncovered = []
    crc_bad = 0
    crc_checked = 0
    alive_bad = 0
    last_alive = {}
    times = {}
    named = {}
    for n, m in enumerate(msgs):
        fr = frames.get(m.arbitration_id)
        if fr is None:
            bad.append("frame %d: identifier 0x%X not in the DBC" % (n, m.arbitration_id))
            continue
        data = bytes(m.data)
        times.setdefault(fr.name, []).append(m.timestamp)
        decoded = fr.decode(bytearray(data))
        want = expected.get(n, {})
        for name, ds in decoded.items():
            sig = ds.signal
            if name in ("AliveCounter", "Crc"):
                continue
            if name not in want:
                uncovered.append("%s.%s (frame %d)" % (fr.name, name, n))
                continue
            msg_name, value, kind = want[name]
            if msg_name != fr.name:
                bad.append("frame %d: expected message %s, canmatrix says %s" %
                           (n, msg_name, fr.name))
            got = float(ds.phys_value)
            step = float(sig.factor)
            if kind == "round":
                err = abs(got - value)
                tol = step / 2 + 1e-9 * max(1.0, abs(value))
            elif kind == "angle":
                err = abs((got - value + 180.0) % 360.0 - 180.0)
                tol = step / 2 + 1e-9
            else:  # floor: got <= value < got + step
                err = value - got
                tol = step + 1e-9 * max(1.0, abs(value))
                if err < -1e-9 * max(1.0, abs(value)):
                    err = abs(err) + tol  # above the true value: a failure
            key = "%s.%s" % (fr.name, name)
            worst[key] = max(worst.get(key, 0.0), err / step)
            if err > tol:
                bad.append("frame %d %s: canmatrix %.9g, encoder input %.9g (%s, step %g)" %
                           (n, key, got, value, kind, step))
            if sig.values and name in ("State", "BrakeMode", "TrainerMode", "Command", "Table",
                                       "Model", "JointIndex"):
                named.setdefault(key, set()).add(str(ds.named_value))
        # protection fields
        if "Crc" in [s.name for s in fr.signals]:
            crc_checked += 1
            ident = m.arbitration_id
            if crc8_j1850(bytes([ident & 0xFF, (ident >> 8) & 0x07]) + data[:7]) != data[7]:
                crc_bad += 1
        alive = data[6] >> 4
        if fr.name in last_alive and "PEDALSIM" in fr.transmitters:
            if alive != (last_alive[fr.name] + 1) % 16:
                alive_bad += 1
        last_alive[fr.name] = alive

    for b in bad[:10]:
        print("       " + b)
    case("every signal within its resolution of the encoder's input", not bad,
         "%d signals compared, %d outside" % (sum(len(v) for v in expected.values()), len(bad)))
    top = sorted(worst.items(), key=lambda kv: -kv[1])[:5]
    info("worst errors", ", ".join("%s %.3f step" % kv for kv in top))
    for u in uncovered[:5]:
        print("       no expected value: " + u)
    case("every decoded signal has an expected value", not uncovered,
         "%d decoded signals without one" % len(uncovered))
    sig_total = len(worst)
    dbc_total = sum(1 for f in db.frames for s in f.signals
                    if s.name not in ("AliveCounter", "Crc"))
    case("every signal of the DBC exercised", sig_total == dbc_total,
         "%d of the DBC's %d signals (AliveCounter, Crc checked apart)" % (sig_total, dbc_total))
    case("Crc (CRC-8 SAE J1850 over id + bytes 0..6) valid", crc_bad == 0 and crc_checked > 1000,
         "%d frames checked, %d bad" % (crc_checked, crc_bad))
    case("alive counters +1 modulo 16 per message", alive_bad == 0, "%d jumps" % alive_bad)

    # frame rates against GenMsgCycleTime as canmatrix reads it
    rate_bad = []
    for name, ts in sorted(times.items()):
        fr = db.frame_by_name(name)
        if len(ts) < 3 or "PEDALSIM" not in fr.transmitters:
            continue  # the other nodes' messages are one frame each in the log
        gaps = [round((b - a) * 1000.0, 3) for a, b in zip(ts, ts[1:])]
        if any(abs(g - fr.cycle_time) > 1e-3 for g in gaps):
            rate_bad.append("%s: gaps %s..%s ms, DBC %d ms" % (name, min(gaps), max(gaps),
                                                               fr.cycle_time))
        info("rate", "%-12s %4d frames, every %d ms (DBC %d ms)" %
             (name, len(ts), int(round(gaps[0])), fr.cycle_time))
    for rb in rate_bad:
        print("       " + rb)
    case("frame period = GenMsgCycleTime for every streamed message", not rate_bad)

    case("value tables decoded by name",
         named.get("Status.State") == {"RUNNING"} and named.get("Status.Model") == {"TRAINER"} and
         named.get("Flywheel.BrakeMode") == {"TORQUE"} and
         named.get("Joints.JointIndex") == {"HIP_RIGHT", "KNEE_RIGHT", "ANKLE_RIGHT",
                                            "HIP_LEFT", "KNEE_LEFT", "ANKLE_LEFT"},
         "; ".join("%s=%s" % (k, "/".join(sorted(v))) for k, v in sorted(named.items())))

    # the DBC's own attributes, as canmatrix reads them
    cm = db.frame_by_name("AppSim")
    crr = cm.signal_by_name("Crr")
    case("GenSigStartValue read as raw by canmatrix (AppSim.Crr = 0.004)",
         abs(float(crr.initial_value) - 0.004) < 1e-12, "%s" % crr.initial_value)
    ids_ok = all(f.arbitration_id.id < 0x800 and not f.arbitration_id.extended and
                 f.size == 8 and f.cycle_time > 0 for f in db.frames)
    case("11-bit identifiers, DLC 8, cycle time on every message", ids_ok)
    le = all(s.is_little_endian for f in db.frames for s in f.signals)
    case("every signal little-endian (Intel) for canmatrix", le)

    limits = undocumented_limits(db)
    for u in limits:
        print("       " + u)
    case("every counter, accumulator and time the simulator sends says what happens at its "
         "limit (rolls over / saturates)", not limits,
         "%d without" % len(limits))

    meta = metadata_diffs(db)
    for d in meta[:10]:
        print("       " + d)
    case("dbcgen.py (the codec's source) reads every message and signal attribute as canmatrix",
         not meta, "%d differences" % len(meta))

    print("dbc_canmatrix: %d passed, %d failed" % (passed, failed))
    return 0 if failed == 0 else 1


def undocumented_limits(db):
    """Signals of the simulator's messages that grow with the run or measure
    a time (unit s or us; Count, Counter, Accum, Revolutions or Distance in
    the name; AliveCounter is specified in the general comment) whose own
    comment or message comment, as canmatrix reads them, does not say
    whether the value rolls over or saturates at its limit."""
    out = []
    for f in db.frames:
        if "PEDALSIM" not in f.transmitters:
            continue
        for s in f.signals:
            if s.name == "AliveCounter":
                continue
            grows = any(w in s.name for w in ("Count", "Accum", "Revolutions", "Distance"))
            if not (grows or s.unit in ("s", "us")):
                continue
            text = ((s.comment or "") + " " + (f.comment or "")).lower()
            if "rolls over" not in text and "saturates" not in text:
                out.append("%s.%s [%s..%s %s]: no roll-over or saturation stated" %
                           (f.name, s.name, s.min, s.max, s.unit))
    return out


def metadata_diffs(db):
    """What hil/tools/dbcgen.py (whose output is the committed codec, see
    tests/test-dbc-generated.sh) and canmatrix read from the DBC, compared:
    per message cycle time, start delay, timeout, sender, comment; per signal
    position, sign, factor, offset, range, unit, multiplexing, receivers,
    comment, start value (physical) and value table."""
    import canmatrix
    from fractions import Fraction
    sys.dont_write_bytecode = True  # no __pycache__ in hil/tools
    sys.path.insert(0, os.path.join(ROOT, "hil", "tools"))
    import dbcgen
    _, msgs = dbcgen.load(DBC)
    out = []
    if len(msgs) != len(db.frames):
        out.append("%d messages for dbcgen, %d for canmatrix" % (len(msgs), len(db.frames)))
    for m in msgs:
        f = db.frame_by_id(canmatrix.ArbitrationId(m.id))
        if f is None:
            out.append("%s: no frame 0x%X in canmatrix" % (m.name, m.id))
            continue
        for what, a, b in [("name", f.name, m.name), ("cycle", f.cycle_time, m.cycle),
                           ("start delay", int(f.attribute("GenMsgStartDelayTime", db) or 0), m.delay),
                           ("timeout", int(f.attribute("PsTimeoutTime", db) or 0), m.timeout),
                           ("sender", f.transmitters, [m.sender]), ("comment", f.comment or "", m.comment),
                           ("signals", len(f.signals), len(m.signals))]:
            if a != b:
                out.append("%s %s: canmatrix %r, dbcgen %r" % (m.name, what, a, b))
        for sg in m.signals:
            c = f.signal_by_name(sg.name)
            if c is None:
                out.append("%s.%s: not in canmatrix" % (m.name, sg.name))
                continue
            muxval = c.mux_val if c.multiplex not in (None, "Multiplexor") else None
            for what, a, b in [
                    ("start", c.start_bit, sg.start), ("length", c.size, sg.length),
                    ("signed", c.is_signed, sg.signed), ("factor", Fraction(str(c.factor)), sg.factor),
                    ("offset", Fraction(str(c.offset)), sg.offset),
                    ("min", Fraction(str(c.min)), Fraction(sg.min_txt)),
                    ("max", Fraction(str(c.max)), Fraction(sg.max_txt)), ("unit", c.unit, sg.unit),
                    ("multiplexer", bool(c.is_multiplexer), sg.is_mux), ("mux value", muxval, sg.mux_val),
                    ("receivers", c.receivers, sg.receivers), ("comment", c.comment or "", sg.comment),
                    ("start value", Fraction(str(c.initial_value)), sg.offset + sg.factor * sg.start_value),
                    ("values", sorted((int(k), v) for k, v in c.values.items()), sorted(sg.choices))]:
                if a != b:
                    out.append("%s.%s %s: canmatrix %r, dbcgen %r" % (m.name, sg.name, what, a, b))
    return out


if __name__ == "__main__":
    sys.exit(main())

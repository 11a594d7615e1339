"""check_fastlog.py LOG CSV PERIOD_US TICKS IFACE

Checks a candump log written by `pedalsim run --fast --can log:LOG --csv CSV`
(tests/test-run-cli.sh): every line is a valid candump -L line (strict
regular expression, and python-can's own reader reads the same frames), the
interface name, timestamps exactly (tick + 1) * period, the frames of every
message at exactly the ticks the DBC's cycle time and start delay give, the
final out-of-schedule Status (STOPPED) one period after the last tick, CRC
and alive counters (the final Status included), and the decoded values
against the CSV log.
Prints "check_fastlog: N passed, M failed"; exit status 1 on a failure.
"""
import sys

import check_stream
import pslog


def main():
    log, csvp, period_us, ticks, iface = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
    s = pslog.Suite("check_fastlog")
    db = pslog.load_db()
    sched = pslog.schedule(db)
    try:
        frames = pslog.parse_candump(log)
        ok = True
        why = ""
    except ValueError as e:
        frames = pslog.parse_candump(log, strict=False)
        ok = False
        why = str(e)
    s.check(ok and len(frames) > 0, "%d lines, each a candump -L line" % len(frames), why)

    import can  # python-can: an independent reader of the same format
    theirs = [(m.arbitration_id, bytes(m.data), round(m.timestamp * 1e6)) for m in can.CanutilsLogReader(log)]
    mine = [(f.id, f.data, f.t_us) for f in frames]
    s.check(theirs == mine, "python-can's CanutilsLogReader reads the same %d frames" % len(theirs),
            "%d vs %d frames" % (len(theirs), len(mine)))
    s.check(all(f.iface == iface for f in frames), "interface name %s on every line" % iface)
    frames, final = check_stream.split_final_status(db, sched, frames, s, (ticks + 1) * period_us,
                                                    ticks * period_us * 1e-6)

    bad_ts = [f for f in frames if f.t_us % period_us != 0 or not (1 <= f.t_us // period_us <= ticks)]
    s.check(not bad_ts, "timestamps are (tick + 1) * %d us for ticks 0..%d" % (period_us, ticks - 1),
            "first bad line %d" % (bad_ts[0].lineno if bad_ts else 0))
    mono = all(frames[i].t_us <= frames[i + 1].t_us for i in range(len(frames) - 1))
    s.check(mono, "timestamps never decrease")

    by_id = {}
    for f in frames:
        by_id.setdefault(f.id, []).append(f)
    unknown = sorted(set(by_id) - set(v[0] for v in sched.values()))
    s.check(not unknown, "only the simulator's messages are sent", "unknown ids %s" % unknown)
    frames_by_msg, ticks_by_msg = {}, {}
    sched_bad = []
    for name, (can_id, cyc, dly) in sorted(sched.items(), key=lambda kv: kv[1][0]):
        want, p, q = check_stream.due_ticks(cyc, dly, period_us, ticks)
        got = [f.t_us // period_us - 1 for f in by_id.get(can_id, [])]
        if got != want:
            sched_bad.append("%s: %d frames, want %d (P=%d Q=%d)" % (name, len(got), len(want), p, q))
        frames_by_msg[name] = by_id.get(can_id, [])
        ticks_by_msg[name] = got
        s.info("%-12s cycle %3d ms, start delay %2d ms: %4d frames = %.2f per second of simulated time"
               % (name, cyc, dly, len(got), len(got) / (ticks * period_us * 1e-6)))
    s.check(not sched_bad, "every message at exactly the ticks of its cycle time and start delay",
            "; ".join(sched_bad))

    check_stream.protection(dict(frames_by_msg, Status=frames_by_msg.get("Status", []) + ([final] if final else [])), s)
    timing = [pslog.decode(db, f) for f in frames_by_msg.get("Timing", [])]
    s.check(timing and all(v == 0.0 for d in timing for k, v in d.items() if k not in ("AliveCounter", "Crc")),
            "Timing frames carry 0 in --fast mode (%d frames)" % len(timing))
    head, rows = pslog.load_csv(csvp)
    s.check(len(rows) == ticks and [int(r[0]) for r in rows] == list(range(ticks)),
            "CSV log has one row per tick (%d)" % len(rows))
    check_stream.compare(db, sched, frames_by_msg, ticks_by_msg, head, rows, s, accum=True)
    return s.summary()


if __name__ == "__main__":
    sys.exit(main())

"""test_trainer_cli.py - the reference trainer controller ps-trainer
(hil/trainer) and the HIL options of `pedalsim run`, on the host, no CAN:

  - usage errors: exit 2 and a message naming the option (an option where a
    value belongs, --duration 0 included);
  - --can socketcan:vcan0 on a kernel without CAN: exit 1, clear message;
  - --stdio with malformed candump lines (a NUL byte, more than 510
    characters included): exit 2, the line number and why
    (a timestamp earlier than the previous line's too);
  - an open-loop replay of a simulator log (pedalsim run --fast, log:): one
    BrakeCommand per CrankMotion, a TrainerStatus every 10th, valid CRC and
    alive counters (decoded independently with python3-canmatrix), ERG from
    the AppErg frame of the scenario, the torque = power / flywheel speed
    law within its power-matching bound;
  - the fail-safe: a 1-s gap cut into the log -> TrainerStatus FailSafe = 1
    and BrakeCommand 0 N*m 100 ms after the last CrankMotion, repeated every
    100 ms, control resumes after the gap;
  - a log that starts at 0.000000 s fails safe on the same schedule as one
    starting at 1 us;
  - a 2000-s gap: every 100-ms keep-alive; beyond a day of gap the rest is
    not written, and said (line number, statistics);
  - the simulator's Status: STOP (scenario) -> FailSafe = 1, SimStale = 0 and
    BrakeCommand 0 N*m in answer to the first Status STOPPED, only the
    100-ms keep-alive while stopped (the first 100 ms after the answer)
    although CrankMotion goes on, bus time and the --log rows going on,
    control again after START; the runner's final Status (STOPPED) gets the
    same answer, and so does a Status FAULT;
  - TrainerStatus.AppStale: 0 without an application and while the App
    target is fresh, 1 after its 5 s of bus time, the target held;
  - crafted CrankEvent frames (valid CRC and counters, in DBC range): a
    revolution faster than 250 rpm or above 4000 W is a counted rejection
    that the statistics name, never the ERG ramp's seed; a plausible one is
    measured, 250 rpm itself too, and across the roll-over of all three
    counters; the zeros of a restarted sender only re-base (the revolution
    after the next event is measured); so does a revolution 60 s or more
    after the previous one, in bus time (alone: 60 s of bus time replayed
    in 6 s) or in log time (LastCrankEventTime wraps every 64 s), the next
    one measured;
  - a plant whose brake exceeds BrakeTorque's range (--param
    trainer_brake_max_Nm=1000, RESISTANCE 100 %): every command, on the wire
    and in --log, at the DBC's 655.35 N*m;
  - --param trainer_crr, trainer_rider_mass_kg... are SIM's road as --crr,
    --rider-mass... are (which win when both are given); an unknown name
    lists the trainer parameters;
  - frames the receiver refuses (a wrong Crc or length, a repeated counter, a
    frame of another base) and an AppSim grade of 150 % (in DBC range): the
    statistics name each reason, its count and its first line;
  - AppUser: a rider of 0 kg (or masses outside --rider-mass / --bike-mass's
    ranges) is a counted rejection that changes nothing;
  - standard output that cannot be written (a full device: a private
    character device 1,7 made in the test's folder when running as root, so
    the test never opens the system's /dev/full or /dev/null): exit 1, the reason;
  - timestamps beyond 9e9 s: exit 2 and why, no undefined behaviour (ASan + UBSan);
  - outputs that are inputs: --log naming standard input's or standard
    output's file, standard output appended to the replayed log, --ready
    naming the --log file (links followed): exit 2, nothing overwritten;
  - a bus that cannot be opened: exit 1, an old --log file kept;
  - SIGINT / SIGTERM while --stdio waits on an open pipe: exit 0, --log written;
  - the ASan + UBSan build gives the same output bytes;
  - pedalsim run: bad --scenario / --table / --lockstep usage, scenario end.
Run with /usr/bin/python3 (Debian's: canmatrix).
"""
import csv as csv_mod
import os
import signal
import stat
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(HERE, "can"))
import pslog  # noqa: E402

BUILD = os.environ.get("BUILD", "build")
TRAINER = os.path.join(BUILD, "ps-trainer")
ASAN_TRAINER = os.path.join(BUILD, "asan", "ps-trainer")
PEDALSIM = os.path.join(BUILD, "pedalsim")
S = pslog.Suite("test_trainer_cli")


def run(args, stdin=None, timeout=60):
    p = subprocess.run(args, input=stdin, capture_output=True, timeout=timeout, cwd=REPO)
    return p.returncode, p.stdout, p.stderr.decode(errors="replace")


def usage_errors():
    cases = [
        ([], "give exactly one of them"),
        (["--stdio", "--mode", "fast"], "--mode 'fast': expected erg, sim, resistance, torque or off"),
        (["--stdio", "--power", "5000"], "--power '5000': expected a number in 0..4000"),
        (["--stdio", "--power", "1e999"], "--power '1e999': expected a number"),
        (["--can", "log:x"], "--can 'log:x': expected socketcan:IFACE"),
        (["--stdio", "--can", "socketcan:vcan0"], "give exactly one of them"),
        (["--stdio", "--param", "nope=1"], "--param 'nope=1': no such trainer parameter"),
        (["--stdio", "--param", "trainer_accel_tau_s=0"], "--param 'trainer_accel_tau_s=0': out of range ([0.001, 10] s)"),
        # the simulated actuator's parameters, which the controller does not use
        (["--stdio", "--param", "trainer_brake_tau_s=5"], "--param 'trainer_brake_tau_s=5': a parameter of "
         "the simulated brake actuator (pedalsim run --param): the controller does not use it"),
        (["--stdio", "--param", "trainer_brake_crit_rpm=1"], "the controller does not use it"),
        # a target of another mode than the one it starts in would never act
        (["--stdio", "--torque", "10"], "--torque '10': a target of --mode torque, and the mode is erg: "
         "it would never act"),
        (["--stdio", "--resistance", "50"], "--resistance '50': a target of --mode resistance, and the mode is erg"),
        (["--stdio", "--grade", "8"], "--grade '8': a target of --mode sim, and the mode is erg"),
        (["--stdio", "--wind", "3", "--mode", "resistance"], "--wind '3': a target of --mode sim, and the mode is resistance"),
        (["--stdio", "--mode", "sim", "--power", "100"], "--power '100': a target of --mode erg (the default), "
         "and the mode is sim"),
        (["--stdio", "--param", "trainer_crr=1e301"], "--param 'trainer_crr=1e301': out of range ([0, 0.1])"),
        (["--stdio", "--param", "trainer_crr=1e-400"], "below the smallest normal double"),
        (["--stdio", "--param", "trainer_inertia_emulation=0.99999999999999999999"],
         "a switch, 0 or 1, in decimal digits"),
        (["--stdio", "--bench-torque", "5:3:1"], "expected 0 <= LOW < HIGH <= 655 N*m"),
        (["--stdio", "--bogus", "1"], "option '--bogus': unknown"),
        (["--stdio", "--power"], "--power '': unknown option or missing value"),
        (["--stdio", "--can-base", "0x7F0"], "expected an identifier 0..0x7CC"),
        (["--stdio", "--iface", "can 0"], "--iface 'can 0': expected 1..15 printable characters without spaces"),
        (["--stdio", "--iface", ""], "--iface '': expected 1..15 printable characters"),
        (["--stdio", "--iface", "x" * 16], "expected 1..15 printable characters"),
        (["--stdio", "--ready", "r"], "--ready 'r': only with --can (a replay opens no bus)"),
        (["--stdio", "--duration", "1"], "--duration '1': only with --can"),
        (["--can", "socketcan:vcan0", "--iface", "can0"], "--iface 'can0': only with --stdio"),
        (["--can", "socketcan:" + "x" * 16], "--can 'socketcan:%s': an interface name has 1..15 printable "
         "characters" % ("x" * 16)),
        (["--can", "socketcan:"], "--can 'socketcan:': an interface name has 1..15 printable characters"),
        # --bench-torque runs TORQUE mode and sets the torque: another mode or a
        # --torque would be dropped without a word
        (["--stdio", "--mode", "erg", "--bench-torque", "1:2:3"], "--mode 'erg': --bench-torque runs TORQUE mode"),
        (["--stdio", "--bench-torque", "1:2:3", "--torque", "5"], "--torque '5': --bench-torque sets the torque"),
        # a --log that cannot be written is bad usage, found before any input is read
        (["--stdio", "--log", ""], "ps-trainer: --log: empty output path"),
        (["--stdio", "--log", "/nonexistent-folder/x.csv"], "--log: /nonexistent-folder/x.csv: "
         "cannot create a file in its folder"),
        # a control byte is refused and not echoed (it would reach every output line)
        (["--stdio", "--iface", "c\x1b[31m"], "--iface '(not echoed)': expected 1..15 printable"),
        (["--can", "socketcan:v\x01can0"], "--can '(not echoed)': an interface name has 1..15 printable"),
    ]
    for args, want in cases:
        rc, _, err = run([TRAINER] + args)
        S.check(rc == 2 and want in err, "ps-trainer %s -> exit 2: %s" % (" ".join(args), err.strip()),
                "exit %d, stderr %r" % (rc, err))
    rc, _, err = run([TRAINER, "--can", "socketcan:vcan0", "--duration", "0"], stdin=b"")
    S.check(rc == 2 and "--duration '0': expected a number of seconds, 0 < S <= 1e7" in err,
            "ps-trainer --duration 0 -> exit 2 (not a run without end): %s" % err.strip(),
            "exit %d, stderr %r" % (rc, err))
    with tempfile.TemporaryDirectory() as tmp:
        p = subprocess.run([os.path.abspath(TRAINER), "--stdio", "--log", "--quiet"], input=b"",
                           capture_output=True, timeout=60, cwd=tmp)
        err = p.stderr.decode(errors="replace")
        S.check(p.returncode == 2 and "--log: missing value (the next argument '--quiet' is an "
                "option" in err and not os.listdir(tmp),
                "ps-trainer --log --quiet -> exit 2, no file called --quiet: %s" % err.strip(),
                "exit %d, stderr %r, files %s" % (p.returncode, err, os.listdir(tmp)))
    rc, out, _ = run([TRAINER, "--help"])
    S.check(rc == 0 and b"usage: ps-trainer" in out, "ps-trainer --help -> exit 0 and the usage")
    text = " ".join(out.decode(errors="replace").split())
    S.check(all(w in text for w in ("Exit status: 0 after SIGINT / SIGTERM", "; 1 the bus cannot",
                                    "; 2 bad usage")),
            "ps-trainer --help states the exit statuses (0, 1, 2) as pedalsim's commands do",
            text[-600:])


def no_can_here():
    rc, _, err = run([TRAINER, "--can", "socketcan:vcan0", "--duration", "0.3"])
    if rc == 0:
        S.check(True, "ps-trainer on vcan0: this kernel has SocketCAN (ran 0.3 s)")
    else:
        S.check(rc == 1 and "socketcan:vcan0" in err and "--can log:" not in err
                and "frames in" not in err,
                "ps-trainer --can socketcan:vcan0 without CAN -> exit 1, the reason and no "
                "statistics of a session that never ran: %s" % err.strip())


def bus_fails_log_kept(tmp):
    """A bus that cannot be opened (no such interface, or no SocketCAN here) leaves an old
    --log file as it was (it was emptied to a CSV header before the bus was tried)."""
    log = os.path.join(tmp, "kept.csv")
    with open(log, "w") as fh:
        fh.write("old\n")
    rc, _, err = run([TRAINER, "--can", "socketcan:psnosuch0", "--duration", "0.1", "--log", log,
                      "--ready", os.path.join(tmp, "kept.ready")])
    with open(log) as fh:
        kept = fh.read() == "old\n"
    S.check(rc == 1 and "socketcan:psnosuch0" in err and kept
            and not os.path.exists(os.path.join(tmp, "kept.ready")),
            "--can with a bus that cannot be opened -> exit 1, the old --log kept, no --ready: %s"
            % err.strip(), "exit %d, log kept %s, %r" % (rc, kept, err))


def replay_fails_log_kept(data, tmp):
    """--stdio --log replaces an old log only when the replay succeeds: a malformed line
    at the end of a long input (found after thousands of rows were written) leaves the
    old file as it was and no temporary file behind; a good replay then replaces it,
    keeping its permission bits."""
    sub = os.path.join(tmp, "kept-replay")
    os.mkdir(sub)
    log = os.path.join(sub, "ctl.csv")
    with open(log, "w") as fh:
        fh.write("old\n")
    os.chmod(log, 0o640)
    bad = data + b"(999999.000000) can0 12#00\n"
    rc, _, err = run([TRAINER, "--stdio", "--quiet", "--log", log], stdin=bad)
    with open(log) as fh:
        text = fh.read()
    S.check(rc == 2 and "not a candump -L line" in err and text == "old\n"
            and os.listdir(sub) == ["ctl.csv"],
            "--stdio --log, a malformed last line -> exit 2, the old log kept, no temporary "
            "file left: %s" % (err.strip().splitlines() or [""])[-1],
            "exit %d, log %r..., folder %r" % (rc, text[:40], os.listdir(sub)))
    rc, _, err = run([TRAINER, "--stdio", "--quiet", "--log", log], stdin=data)
    with open(log) as fh:
        rows = fh.read().splitlines()
    mode = os.stat(log).st_mode & 0o777
    S.check(rc == 0 and rows[0].startswith("tick,t_s,") and len(rows) > 100 and mode == 0o640
            and os.listdir(sub) == ["ctl.csv"],
            "--stdio --log, a good replay -> exit 0, the log replaced (%d rows), mode 0640 kept"
            % (len(rows) - 1), "exit %d, mode %o, %r" % (rc, mode, err))


def stop_while_waiting(data, tmp):
    """SIGINT / SIGTERM while --stdio waits for more input (a live candump -L into a pipe
    that stays open): exit 0 as documented, the frames so far answered and the --log
    written; the read interrupted by the signal used to be an input error (exit 1, no log)."""
    for sig in (signal.SIGINT, signal.SIGTERM):
        log = os.path.join(tmp, "live-%d.csv" % sig)
        outp = os.path.join(tmp, "live-%d.out" % sig)
        with open(outp, "wb") as fo:
            p = subprocess.Popen([TRAINER, "--stdio", "--quiet", "--log", log], cwd=REPO,
                                 stdin=subprocess.PIPE, stdout=fo, stderr=subprocess.PIPE)
            p.stdin.write(data)
            p.stdin.flush()
            # wait until it has answered everything and blocks in read(2) on the pipe
            # (the interrupted read is the case; a signal while it still works is not)
            waiting = False
            for _ in range(200):
                time.sleep(0.05)
                try:
                    with open("/proc/%d/wchan" % p.pid) as fh:
                        waiting = "pipe_read" in fh.read()
                except OSError:
                    break
                if waiting:
                    break
            time.sleep(0.1)
            p.send_signal(sig)
            # the pipe stays open until it has exited: closing it first would race the
            # signal with end of input
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
            p.stdin.close()
            err = p.stderr.read()
            p.stderr.close()
        with open(outp, "rb") as fh:
            out = fh.read()
        rows = 0
        if os.path.exists(log):
            with open(log) as fh:
                rows = len(fh.read().splitlines()) - 1
        S.check(waiting and p.returncode == 0 and rows > 100 and len(out) > 1000,
                "--stdio stopped by signal %d while blocked reading the pipe -> exit 0, "
                "%d --log rows, %d bytes of answers" % (sig, rows, len(out)),
                "exit %s, %d rows, %r" % (p.returncode, rows, err.decode(errors="replace")))


def malformed_lines():
    good = b"(1.000000) can0 110#0000000000000000\n"
    cases = [
        (b"garbage\n", "expected '(' and a timestamp"),
        (b"(1.0) can0 111#00\n(1x) can0\n", "timestamp: expected SECONDS.FRACTION"),
        (b"(1.000000) can0 12#00\n", "identifier: expected 3 or 8 hex digits and '#'"),
        (b"(1.000000) can0 800#00\n", "11-bit identifier above 7FF"),
        (b"(1.000000) can0 111#001\n", "data: an odd number of hex digits"),
        (b"(1.000000) can0 111#0G\n", "data: a character that is not a hex digit"),
        (b"(1.000000) can0 111#000102030405060708\n", "data: more than 8 bytes"),
        (b"(1.000000) can0 111#00 x\n", "unexpected characters after the data"),
        (b"(1.000000) averyveryverylongname 111#00\n", "interface name longer than 15"),
        (b"(1.000000) c\x1b[31m 111#00\n", "interface name: a control byte, '(', ')' or '#' (not echoed)"),
    ]
    for text, want in cases:
        rc, _, err = run([TRAINER, "--stdio", "--quiet"], stdin=good + text)
        line = 1 + text.count(b"\n")
        S.check(rc == 2 and ("-:%d: not a candump -L line: %s" % (line, want)) in err,
                "malformed input -> exit 2: %s" % err.strip(), "exit %d, %r" % (rc, err))
    rc, out, err = run([TRAINER, "--stdio", "--quiet"], stdin=good + b"(2.5) can0 1FFFFFFF#\n\n")
    S.check(rc == 0 and out == b"", "29-bit frames and blank lines are accepted and ignored")
    # remote, CAN FD and error frames are valid candump -L lines (a recorded session
    # has them): counted and skipped, the replay goes on (they made it exit 2 with no log)
    other = (b"(1.000000) can0 111#R\n(1.001000) can0 111##100\n(1.002000) can0 111#R\n"
             b"(1.003000) can0 20000080#0000000000000000\n")
    rc, out, err = run([TRAINER, "--stdio"], stdin=good + other + good.replace(b"(1.0", b"(1.1"))
    S.check(rc == 0 and "frames that are not classic data frames, not consumed: 2 remote, 1 error, 1 CAN FD "
            "(first on line -:2)" in err and "2 frames in" in err,
            "remote, CAN FD and error frame lines: counted and skipped, exit 0: %s"
            % err.strip().splitlines()[-1], "exit %d, %r" % (rc, err))
    nul = [(b"(1.000000) can0 111#00\0garbage", 2, 23, "a NUL on a last line without newline"),
           (b"(1.000000) can0 1\x0011#00" + b" " * 20 + b"\n" + good, 2, 18, "a NUL mid-file")]
    for text, line, col, what in nul:
        rc, out, err = run([TRAINER, "--stdio", "--quiet"], stdin=good + text)
        S.check(rc == 2 and "-:%d: unexpected character (NUL) at column %d" % (line, col) in err,
                "%s -> exit 2: %s" % (what, err.strip()), "exit %d, %r" % (rc, err))
    rc, _, err = run([TRAINER, "--stdio", "--quiet"], stdin=good + b"(1.000000) can0 110#00" +
                     b" " * 488 + b"\n" + b"(1.000000) can0 110#00" + b" " * 489 + b"\n")
    S.check(rc == 2 and "-:3: line longer than 510 characters" in err,
            "a line of 510 characters is read, one of 511 -> exit 2: %s" % err.strip())
    back = good + b"(1.000000) can0 110#00\n(0.999999) can0 110#00\n"
    rc, out, err = run([TRAINER, "--stdio", "--quiet"], stdin=back)
    S.check(rc == 2 and "-:3: timestamp 0.999999 s is earlier than the previous line's 1.000000 s"
            in err, "a timestamp that goes back -> exit 2: %s" % err.strip(), "exit %d, %r" % (rc, err))
    # on a line the controller does not consume as well (a remote frame)
    back = good + b"(1.000000) can0 110#00\n(0.500000) can0 111#R\n(1.010000) can0 110#00\n"
    rc, out, err = run([TRAINER, "--stdio", "--quiet"], stdin=back)
    S.check(rc == 2 and "-:3: timestamp 0.500000 s is earlier than the previous line's 1.000000 s"
            in err, "a remote frame whose timestamp goes back -> exit 2: %s" % err.strip(),
            "exit %d, %r" % (rc, err))


def full_device(tmp):
    """A device on which every write fails with ENOSPC: as root a private node
    (major 1, minor 7) in tmp, never the system's /dev/full (a program under
    test that replaced its output file would replace that node); unprivileged,
    /dev/full itself, which such a user cannot replace."""
    if os.geteuid() != 0:
        return "/dev/full"
    path = os.path.join(tmp, "full")
    os.mknod(path, 0o600 | stat.S_IFCHR, os.makedev(1, 7))
    return path


def write_errors(data, tmp):
    """Standard output that cannot be written: exit 1 and the reason, for a short output
    (the final flush fails) and a long one (a write fails)."""
    dev = full_device(tmp)
    for what, text in (("60 lines", b"".join(data.splitlines(keepends=True)[:60])), ("the whole log", data)):
        with open(dev, "wb") as full:
            p = subprocess.run([TRAINER, "--stdio", "--quiet"], input=text, stdout=full,
                               stderr=subprocess.PIPE, timeout=60, cwd=REPO)
        err = p.stderr.decode(errors="replace")
        S.check(p.returncode == 1 and "ps-trainer: writing standard output: No space left on device"
                in err, "stdout on a full device (%s) -> exit 1: %s" % (what, err.strip()),
                "exit %d, %r" % (p.returncode, err))
    # --log on a full device: said when the write fails, logging stops, the
    # controller's frames are all written (the same as with a good log), exit 1
    good = subprocess.run([TRAINER, "--stdio", "--quiet", "--log", os.path.join(tmp, "ok.csv")],
                          input=data, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          timeout=60, cwd=REPO)
    p = subprocess.run([TRAINER, "--stdio", "--quiet", "--log", dev], input=data,
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=60, cwd=REPO)
    err = p.stderr.decode(errors="replace")
    S.check(good.returncode == 0 and p.returncode == 1 and p.stdout == good.stdout and
            len(p.stdout) > 0 and
            ("ps-trainer: --log %s: write error: No space left on device; logging stops, the "
             "controller goes on" % dev) in err and err.count("\n") == 1,
            "--log on a full device -> said once, logging stops, every frame still written "
            "(%d bytes), exit 1" % len(p.stdout), "exit %d/%d, %r" % (good.returncode, p.returncode, err))


def log_descriptors(data, tmp):
    """--log naming one of the process's own descriptors is written through it as the
    shell opened it: a file opened to append keeps its lines (fopen "w" emptied it);
    with --stdio, --log on standard output itself is refused (it carries the frames)."""
    path = os.path.join(tmp, "append.csv")
    with open(path, "wb") as f:
        f.write(b"OLD LINE\n")
    fd = os.open(path, os.O_WRONLY | os.O_APPEND)
    try:
        p = subprocess.run([TRAINER, "--stdio", "--quiet", "--log", "/dev/fd/%d" % fd],
                           input=data, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           timeout=60, cwd=REPO, pass_fds=(fd,))
    finally:
        os.close(fd)
    with open(path, "rb") as f:
        lines = f.read().splitlines()
    S.check(p.returncode == 0 and lines[0] == b"OLD LINE" and lines[1].startswith(b"tick,t_s,")
            and len(lines) > 10,
            "--log /dev/fd/N open to append: the old line kept, %d lines appended" % (len(lines) - 1),
            "exit %d, first lines %r, %r" % (p.returncode, lines[:2], p.stderr[:200]))
    for name in ("-", "/dev/stdout"):
        p = subprocess.run([TRAINER, "--stdio", "--quiet", "--log", name], input=data,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=60, cwd=REPO)
        err = p.stderr.decode(errors="replace")
        S.check(p.returncode == 2 and "is standard output, which carries the controller's frames"
                in err and p.stdout == b"" and not os.path.exists(os.path.join(REPO, "-")),
                "--stdio --log %s refused (exit 2), nothing written" % name,
                "exit %d, %r" % (p.returncode, err))


def same_files(data, tmp):
    """An output that is an input (or the other output) is refused before anything is
    written: exit 2, the input intact."""
    src = os.path.join(tmp, "same-in.log")
    link = os.path.join(tmp, "same-link.log")
    os.symlink(src, link)
    for what, args, redirect, want in [
            ("--log FILE with FILE on standard input", ["--log", src], None,
             "--log %s is standard input's file (the same file)" % src),
            ("--log LINK to standard input's file", ["--log", link], None,
             "--log %s is standard input's file (the same file)" % link),
            ("standard output appended to standard input's file", [], "append",
             "standard output is standard input's file (the same file)"),
            ("--log FILE with FILE on standard output", ["--log", "OUT"], "out",
             "(the same file): refusing to overwrite it")]:
        with open(src, "wb") as fh:
            fh.write(data)
        out_path = os.path.join(tmp, "same-out.log")
        with open(out_path, "wb") as fh:
            fh.write(b"old\n")
        args = [out_path if a == "OUT" else a for a in args]
        with open(src, "rb") as inp, open(src if redirect == "append" else out_path, "ab") as out:
            p = subprocess.run([TRAINER, "--stdio", "--quiet"] + args, stdin=inp, stdout=out,
                               stderr=subprocess.PIPE, timeout=60, cwd=REPO)
        err = p.stderr.decode(errors="replace")
        with open(src, "rb") as fh:
            kept = fh.read() == data
        with open(out_path, "rb") as fh:
            kept = kept and fh.read() == b"old\n"
        S.check(p.returncode == 2 and want in err and kept,
                "%s -> exit 2, the files untouched: %s" % (what, err.strip()),
                "exit %d, input intact %s, %r" % (p.returncode, kept, err))
    log = os.path.join(tmp, "same-ready.csv")
    rc, _, err = run([TRAINER, "--can", "socketcan:vcan0", "--duration", "0.1", "--log", log,
                      "--ready", os.path.join(tmp, ".", "same-ready.csv")])
    S.check(rc == 2 and "is the --log file %s (the same file)" % log in err,
            "--ready naming the --log file -> exit 2 before the bus opens: %s" % err.strip(),
            "exit %d, %r" % (rc, err))


def decode_out(db, data):
    frames = []
    for n, line in enumerate(data.decode().splitlines(), 1):
        m = pslog.LINE.match(line)
        if m is None:
            raise ValueError("output line %d: %r" % (n, line))
        frames.append(pslog.Frame(int(m.group(1)) * 1000000 + int(m.group(2)), m.group(3),
                                  int(m.group(4), 16), bytes.fromhex(m.group(5)), n))
    return frames


def final_answer(db, status, answer, what):
    """The controller's answer to a Status STOPPED: TrainerStatus FailSafe = 1,
    SimStale = 0, then BrakeCommand 0 N*m, at that frame's time."""
    st = pslog.decode(db, status) if status.id == 0x118 else {}
    dec = [(f.id, pslog.decode(db, f)) for f in answer]
    ok = (st.get("State") == 3 and len(dec) == 2 and dec[0][0] == 0x120 and dec[1][0] == 0x101 and
          dec[0][1]["FailSafe"] == 1 and dec[0][1]["SimStale"] == 0 and
          dec[1][1]["BrakeTorque"] == 0.0 and all(f.t_us == status.t_us for f in answer))
    S.check(ok, "%s: answered at once by TrainerStatus FailSafe = 1, SimStale = 0 and "
            "BrakeCommand 0 N*m" % what, "Status %s, answer %s" % (st, dec))


def sim_log(tmp, name, events, what):
    """The candump log of a --fast run: the trainer model in ERG 300 W at 90 rpm from 0 s,
    then `events` (scenario lines). Returns (path, bytes)."""
    scn = os.path.join(tmp, name + ".scn")
    with open(scn, "w") as fh:
        fh.write("0 model trainer\n0 table cruise\n0 cadence 90\n0 reset\n0 start\n"
                 "0 user 86.2 6.8\n0 erg 300\n" + events)
    log = os.path.join(tmp, name + ".log")
    rc, _, err = run([PEDALSIM, "run", "--fast", "--scenario", scn, "--can", "log:" + log,
                      "--quiet"])
    S.check(rc == 0, "%s (exit %d)" % (what, rc), err)
    with open(log, "rb") as fh:
        return log, fh.read()


def stop_restart(db, tmp):
    log, data = sim_log(tmp, "stop", "2 stop\n3 start\n4 end\n",
                        "pedalsim run --fast with STOP at 2 s, START at 3 s")
    csv = os.path.join(tmp, "stop.csv")
    rc, out, err = run([TRAINER, "--stdio", "--log", csv], stdin=data)
    S.check(rc == 0 and "0 fail-safes, 2 simulator stops (in fail-safe)" in err,
            "ps-trainer: no stale fail-safe, two simulator stops (STOP, the final Status): %s"
            % err.strip())
    inp = pslog.parse_candump(log)
    outf = decode_out(db, out)
    stopped = [f for f in inp if f.id == 0x118 and pslog.decode(db, f)["State"] == 3]
    first = stopped[0] if stopped else None
    running = [f for f in inp if f.id == 0x118 and first is not None and f.t_us > first.t_us and
               pslog.decode(db, f)["State"] == 2]
    if first is None or not running:
        S.check(False, "the log has a Status STOPPED and a Status RUNNING after it")
        return
    t_stop, t_run = first.t_us, running[0].t_us
    S.check(2_000_000 <= t_stop <= 2_101_000, "Status says STOPPED %.0f ms after the STOP at 2 s"
            % ((t_stop - 2_000_000) / 1e3))
    final_answer(db, first, [f for f in outf if f.t_us == t_stop], "the first Status STOPPED")
    held = [f for f in outf if t_stop < f.t_us < t_run]
    motion = [f for f in inp if f.id == 0x111 and t_stop < f.t_us < t_run]
    brakes = [pslog.decode(db, f) for f in held if f.id == 0x101]
    fs = [pslog.decode(db, f) for f in held if f.id == 0x120]
    S.check(len(motion) >= 90 and 9 <= len(brakes) <= 11 and all(b["BrakeTorque"] == 0.0 for b in brakes)
            and len(fs) == len(brakes) and all(v["FailSafe"] == 1 and v["SimStale"] == 0 for v in fs),
            "while STOPPED: %d CrankMotion frames, only the 100-ms keep-alive answers "
            "(%d BrakeCommand 0 N*m, %d TrainerStatus FailSafe = 1)" % (len(motion), len(brakes), len(fs)))
    gap = (held[0].t_us - t_stop) / 1e3 if held else -1.0
    S.check(100.0 <= gap <= 110.0, "the first keep-alive %.1f ms after the answer to STOPPED "
            "(100 ms, at the next 10-ms poll)" % gap)
    head, rows = pslog.load_csv(csv)
    tick, ts, fsafe, tgt = (head.index(c) for c in ("tick", "t_s", "failsafe", "erg_target_W"))
    before = [r for r in rows if r[ts] < t_stop / 1e6]
    during = [r for r in rows if t_stop / 1e6 < r[ts] < t_run / 1e6]
    S.check(len(during) == len(motion) and all(r[fsafe] == 1 for r in during) and
            all(b[tick] == a[tick] + 1 for a, b in zip(during, during[1:])) and
            before and before[-1][tgt] > 0.0 and all(r[tgt] == 0.0 for r in during),
            "while STOPPED bus time goes on: one --log row per CrankMotion (%d), FailSafe = 1, "
            "the ERG state cleared (target %.1f W before, 0 while stopped)"
            % (len(during), before[-1][tgt] if before else -1.0))
    t_end = inp[-1].t_us
    again = [f for f in outf if t_run < f.t_us < t_end]
    m_again = [f for f in inp if f.id == 0x111 and t_run < f.t_us < t_end]
    st_again = [pslog.decode(db, f) for f in again if f.id == 0x120]
    S.check(len([f for f in again if f.id == 0x101]) == len(m_again) and st_again and
            all(v["FailSafe"] == 0 for v in st_again),
            "after START (Status RUNNING): one BrakeCommand per CrankMotion again (%d), FailSafe = 0"
            % len(m_again))
    final_answer(db, inp[-1], [f for f in outf if f.t_us >= t_end], "the runner's final Status")


def replay(db, tmp):
    log, data = sim_log(tmp, "sim", "8 end\n", "pedalsim run --fast --scenario writes a log")
    rc, out, err = run([TRAINER, "--stdio", "--log", os.path.join(tmp, "ctl.csv")], stdin=data)
    S.check(rc == 0, "ps-trainer --stdio replays it (exit %d): %s" % (rc, err.strip()))
    inp = pslog.parse_candump(log)
    outf = decode_out(db, out)
    t_end = inp[-1].t_us  # the runner's final Status (STOPPED)
    final_answer(db, inp[-1], [f for f in outf if f.t_us >= t_end], "the runner's final Status")
    outf = [f for f in outf if f.t_us < t_end]
    n_motion = sum(1 for f in inp if f.id == 0x111)
    brakes = [f for f in outf if f.id == 0x101]
    status = [f for f in outf if f.id == 0x120]
    S.check(len(brakes) == n_motion and len(status) == (n_motion + 9) // 10,
            "one BrakeCommand per CrankMotion (%d), a TrainerStatus every 10th (%d)"
            % (len(brakes), len(status)))
    bad = 0
    for seq in (brakes, status):
        for a, b in zip(seq, seq[1:]):
            if (pslog.alive(b.data) - pslog.alive(a.data)) % 16 != 1:
                bad += 1
        for f in seq:
            if f.data[7] != pslog.frame_crc(f.id, f.data):
                bad += 1
    S.check(bad == 0, "CRC-8 and alive counters of every output frame are right")
    st = [pslog.decode(db, f) for f in status]
    S.check(all(v["TrainerMode"] == 2 for v in st[1:]), "TrainerStatus: ERG from the App frame")
    # the law: torque = (P_use + I) / w_f with |I| <= 20 % (once ramped, above the guard)
    fly = {}
    for f in inp:
        if f.id == 0x112:
            fly[f.t_us] = pslog.decode(db, f)
    ratios = []
    last_fly = None
    times = sorted(fly)
    j = 0
    for f in brakes:
        while j < len(times) and times[j] <= f.t_us:
            last_fly = fly[times[j]]
            j += 1
        if f.t_us < 4_000_000 or last_fly is None:
            continue
        w = last_fly["FlywheelSpeed"] * 2 * 3.141592653589793 / 60
        ratios.append(pslog.decode(db, f)["BrakeTorque"] * w / 300.0)
    mean = sum(ratios) / len(ratios) if ratios else float("nan")
    # open loop: the plant ignores the commands, so the power-matching term
    # sits at its +-20 % bound; the flywheel ripple within a revolution adds
    # to it, per command and (up to a few per cent) on average: the law
    # divides by a 50-ms low-pass of the speed, this check multiplies by the
    # frame's instantaneous speed
    S.check(len(ratios) > 100 and 0.75 <= mean <= 1.25,
            "ERG 300 W: torque x flywheel speed averages %.1f %% of 300 W over %d commands "
            "(%.0f..%.0f %% per command; open loop: feed-forward +- the 20 %% power-matching "
            "bound)" % (100 * mean, len(ratios), 100 * min(ratios), 100 * max(ratios)))
    return data, out


def failsafe(db, data):
    lines = data.decode().splitlines(keepends=True)
    cut = [ln for ln in lines if not (5_000_000 <= int(ln[1:ln.index(".")]) * 1000000 +
                                      int(ln[ln.index(".") + 1:ln.index(")")]) < 6_000_000)]
    rc, out, err = run([TRAINER, "--stdio"], stdin="".join(cut).encode())
    S.check(rc == 0 and "1 fail-safes" in err, "a 1-s gap in the log: %s" % err.strip())
    outf = decode_out(db, out)
    motion = [int(ln[1:ln.index(".")]) * 1000000 + int(ln[ln.index(".") + 1:ln.index(")")])
              for ln in cut if " 111#" in ln]
    last_motion = max(t for t in motion if t < 5_000_000)
    fs = [(f.t_us, pslog.decode(db, f)) for f in outf if f.id == 0x120 and f.t_us > last_motion]
    on = [t for t, v in fs if v["FailSafe"] == 1 and v["SimStale"] == 1]
    zero = [f.t_us for f in outf if f.id == 0x101 and f.t_us > last_motion and
            pslog.decode(db, f)["BrakeTorque"] == 0.0 and f.t_us < 6_000_000]
    S.check(on and 90_000 <= on[0] - last_motion <= 120_000,
            "fail-safe %.0f ms after the last CrankMotion (rule: 100 ms without one)"
            % ((on[0] - last_motion) / 1e3 if on else -1))
    S.check(len(on) >= 8 and len(zero) == len(on),
            "fail-safe keep-alive every 100 ms: %d TrainerStatus FailSafe=1, %d BrakeCommand 0 N*m"
            % (len(on), len(zero)))
    t_end = int(cut[-1][1:cut[-1].index(".")]) * 1000000 + int(cut[-1][cut[-1].index(".") + 1:cut[-1].index(")")])
    after = [v for t, v in fs if 6_000_000 <= t < t_end]  # before the final Status's answer
    S.check(after and after[-1]["FailSafe"] == 0, "control resumes after the gap")


def crafted(db, frames):
    """A candump -L log of (t_us, message name, physical values) with valid CRC and alive
    counters (one sequence per message, from 0)."""
    alive = {}
    lines = []
    for t_us, name, vals in frames:
        a = alive.get(name, 0)
        alive[name] = a + 1
        can_id, data = pslog.encode(db, name, vals, a)
        lines.append("(%d.%06d) can0 %03X#%s\n" % (t_us // 1000000, t_us % 1000000, can_id,
                                                   data.hex().upper()))
    return "".join(lines).encode()


FLY = {"FlywheelSpeed": 360.0, "BrakeTorqueActual": 0.0, "BrakeTorqueLimit": 60.0, "BrakeMode": 1}
MOTION = {"Cadence": 90.0, "CrankPower": 200.0, "CrankAngle": 0.0}


def riding(t0_us, seconds):
    """Flywheel + CrankMotion every 10 ms from t0_us (90 rpm, 360 rpm at the flywheel)."""
    out = []
    for k in range(int(seconds * 100)):
        t = t0_us + k * 10000
        out += [(t, "Flywheel", FLY), (t + 1, "CrankMotion", MOTION)]
    return out


def crank_events(db, tmp):
    """Implausible CrankEvent differences are counted rejections, never a measurement."""
    def ev(t_us, revs, t_s, tq):
        return (t_us, "CrankEvent", {"CrankRevolutions": revs, "LastCrankEventTime": t_s,
                                     "AccumTorque": tq})
    cases = [
        # one revolution in 1/1024 s at 2031 N*m: 13 MW, 60000 rpm
        ("one revolution in 1/1024 s, +2031 N*m", [ev(0, 1, 1 / 1024, 1.0), ev(1000, 2, 2 / 1024, 2032.0)],
         "1 CrankEvent (revolution faster than 250 rpm), 0 CrankEvent (revolution above 4000 W)", None),
        ("one revolution in 0.5 s (120 rpm), +2000 N*m (25 kW)",
         [ev(0, 1, 1.0, 1.0), ev(1000, 2, 1.5, 2001.0)],
         "0 CrankEvent (revolution faster than 250 rpm), 1 CrankEvent (revolution above 4000 W)", None),
        ("a revolution with a negative mean torque (-1 N*m, wraps to 2047 N*m)",
         [ev(0, 1, 1.0, 10.0), ev(1000, 2, 1.667, 9.0)],
         "0 CrankEvent (revolution faster than 250 rpm), 1 CrankEvent (revolution above 4000 W)", None),
        ("two revolutions in 0.4 s (300 rpm)", [ev(0, 1, 1.0, 10.0), ev(1000, 3, 1.4, 20.0)],
         "1 CrankEvent (revolution faster than 250 rpm), 0 CrankEvent (revolution above 4000 W)", None),
        ("one revolution in 0.25 s (240 rpm), +30 N*m (754 W)", [ev(0, 1, 1.0, 10.0), ev(1000, 2, 1.25, 40.0)],
         None, 2 * 3.141592653589793 * 30 / 0.25),
        ("zeros (a restarted sender), then its first event", [ev(0, 5, 1.0, 10.0), ev(500, 0, 0.0, 0.0),
                                                              ev(1000, 1, 0.01, 1000.0)], None, None),
        ("zeros, its first event, then one revolution (1 s, +40 N*m) measured",
         [ev(0, 5, 1.0, 10.0), ev(500, 0, 0.0, 0.0), ev(1000, 1, 0.01, 1000.0),
          ev(1500, 2, 1.01, 1040.0)], None, 2 * 3.141592653589793 * 40 / 1.0),
        ("across the roll-over of all three (65535 -> 0 revolutions, 63.5 -> 0.25 s, "
         "2040 -> 22 N*m: 0.75 s, +30 N*m)",
         [ev(0, 65535, 63.5, 2040.0), ev(1000, 0, 0.25, 22.0)], None,
         2 * 3.141592653589793 * 30 / 0.75),
        ("25 revolutions in 6 s (250 rpm, the limit itself), +300 N*m",
         [ev(0, 1, 1.0, 10.0), ev(1000, 26, 7.0, 310.0)], None, 2 * 3.141592653589793 * 300 / 6.0),
    ]
    for what, events, want, power in cases:
        csv = os.path.join(tmp, "ev.csv")
        rc, out, err = run([TRAINER, "--stdio", "--log", csv], stdin=crafted(db, events + riding(2000, 10)))
        head, rows = pslog.load_csv(csv)
        tgt, rev, tq = (head.index(c) for c in ("erg_target_W", "rev_power_W", "torque_cmd_Nm"))
        st = [pslog.decode(db, f) for f in decode_out(db, out) if f.id == 0x120]
        top = power if power is not None else 200.0  # the ramp's start, or ERG 200 W
        ok = (rc == 0 and rows and max(r[tgt] for r in rows) <= top and rows[-1][tgt] == 200.0 and
              max(r[tq] for r in rows) < top / 37.7 * 1.01 and
              all(v["TargetPower"] <= top and v["MeasuredPower"] <= 4000.0 for v in st))
        if want is not None:
            ok = ok and ("rejected as implausible: " + want) in err and "1 rejected" in err
            ok = ok and all(r[rev] == 0.0 for r in rows)
        elif power is not None:
            ok = ok and "implausible" not in err and abs(rows[-1][rev] - power) < 1e-9
        else:
            ok = ok and "implausible" not in err and all(r[rev] == 0.0 for r in rows)
        S.check(ok, "CrankEvent, %s: %s; ERG target at most %.0f W, torque at most %.2f N*m"
                % (what, ("rejected (%s)" % want) if want else
                   ("measured %.1f W" % rows[-1][rev]) if power else "only re-bases",
                   max(r[tgt] for r in rows) if rows else -1, max(r[tq] for r in rows) if rows else -1),
                "exit %d, %s, last row %s" % (rc, err.strip(), rows[-1] if rows else None))


def crank_event_wrap(db, tmp):
    """LastCrankEventTime wraps every 64 s: a revolution 70 s after the previous one (the
    counter says 6 s) is only a new starting point, never 10.5 W measured over 6 s; the next
    revolution (1 s, +10 N*m: 62.8 W) is measured. Once over 70 s of riding (bus time), once
    over a 70-s silence of the simulator (the log's clock, bus time frozen)."""
    def ev(t_us, revs, t_s, tq):
        return (t_us, "CrankEvent", {"CrankRevolutions": revs, "LastCrankEventTime": t_s,
                                     "AccumTorque": tq})
    p1 = 2 * 3.141592653589793 * 10 / 1.0
    for what, quiet in (("70 s of riding", False), ("a 70-s silence", True)):
        frames = [ev(0, 1, 1.0, 10.0), ev(71_100_500, 2, 71.0 - 64.0, 20.0),
                  ev(72_100_500, 3, 72.0 - 64.0, 30.0)]
        frames += riding(1000, 1) + riding(71_100_000, 2) if quiet else riding(1000, 73)
        frames.sort(key=lambda f: f[0])
        csv = os.path.join(tmp, "wrap.csv")
        rc, _, err = run([TRAINER, "--stdio", "--log", csv], stdin=crafted(db, frames))
        head, rows = pslog.load_csv(csv)
        rev = head.index("rev_power_W")
        seen = sorted(set(round(r[rev], 3) for r in rows))
        S.check(rc == 0 and "implausible" not in err and seen == [0.0, round(p1, 3)],
                "CrankEvent after %s (LastCrankEventTime wrapped): a new starting point, the "
                "next revolution measured (%.1f W)" % (what, p1),
                "exit %d, rev_power_W %s, %s" % (rc, seen, err.strip()))


def crank_event_bus_span(db, tmp):
    """Bus time alone marks a span: 6000 CrankMotion frames (60 s of bus time) replayed in
    6 s of log time (a --fast lock-step session runs faster than real time). A revolution
    exactly 60 s of bus time after the starting point is only a new starting point; the
    next one (1 s, +20 N*m: 125.7 W) is measured."""
    def ev(t_us, revs, t_s, tq):
        return (t_us, "CrankEvent", {"CrankRevolutions": revs, "LastCrankEventTime": t_s,
                                     "AccumTorque": tq})
    frames = [ev(0, 1, 1.0, 10.0)]
    for k in range(6100):
        t = 1000 + k * 1000
        frames += [(t, "Flywheel", FLY), (t + 1, "CrankMotion", MOTION)]
        if k == 5999:      # after the 6000th CrankMotion: bus time 60 s
            frames.append((t + 2, "CrankEvent", {"CrankRevolutions": 2,
                                                 "LastCrankEventTime": 2.0, "AccumTorque": 20.0}))
        if k == 6049:
            frames.append((t + 2, "CrankEvent", {"CrankRevolutions": 3,
                                                 "LastCrankEventTime": 3.0, "AccumTorque": 40.0}))
    csv = os.path.join(tmp, "span.csv")
    rc, _, err = run([TRAINER, "--stdio", "--log", csv], stdin=crafted(db, frames))
    head, rows = pslog.load_csv(csv)
    rev = head.index("rev_power_W")
    seen = sorted(set(round(r[rev], 3) for r in rows))
    p = round(2 * 3.141592653589793 * 20 / 1.0, 3)
    S.check(rc == 0 and "implausible" not in err and seen == [0.0, p],
            "CrankEvent 60 s of bus time (6 s of log time) after the starting point: a new "
            "starting point, the next revolution measured (%.1f W)" % p,
            "exit %d, rev_power_W %s, %s" % (rc, seen, err.strip()))


def app_stale(db):
    """TrainerStatus.AppStale: 0 before any App frame and while the targets are fresh, 1 once
    every App message received has been silent for its 5 s (bus time), the target held."""
    frames = riding(1000, 7)
    out0 = run([TRAINER, "--stdio"], stdin=crafted(db, frames))[1]
    frames.insert(0, (0, "AppErg", {"TargetPower": 150.0}))
    rc, out, err = run([TRAINER, "--stdio", "--log", "/dev/null"], stdin=crafted(db, frames))
    none = [pslog.decode(db, f) for f in decode_out(db, out0) if f.id == 0x120]
    st = [(f.t_us, pslog.decode(db, f)) for f in decode_out(db, out) if f.id == 0x120]
    early = [v for t, v in st if t < 4_900_000]
    late = [v for t, v in st if t > 5_200_000]
    S.check(rc == 0 and none and all(v["AppStale"] == 0 for v in none) and early and late and
            all(v["AppStale"] == 0 for v in early) and all(v["AppStale"] == 1 for v in late) and
            all(v["TrainerMode"] == 2 and v["TargetPower"] == 150.0 for v in late),
            "TrainerStatus.AppStale: 0 without an application and for the first 5 s after "
            "AppErg, then 1 with the 150-W target held (%d and %d TrainerStatus)"
            % (len(early), len(late)), "exit %d, %s" % (rc, err.strip()))


def sim_fault(db):
    """A Status with State FAULT (the simulation failed) is the simulator's word like
    STOPPED: TrainerStatus FailSafe = 1, SimStale = 0 and BrakeCommand 0 N*m at once."""
    frames = riding(0, 1) + [(1_000_000, "Status", {"State": 4, "Model": 2})]
    rc, out, err = run([TRAINER, "--stdio"], stdin=crafted(db, frames))
    ans = [(f.id, pslog.decode(db, f)) for f in decode_out(db, out) if f.t_us == 1_000_000]
    ok = (rc == 0 and len(ans) == 2 and ans[0][0] == 0x120 and ans[0][1]["FailSafe"] == 1 and
          ans[0][1]["SimStale"] == 0 and ans[1][0] == 0x101 and ans[1][1]["BrakeTorque"] == 0.0 and
          "1 simulator stops (in fail-safe)" in err)
    S.check(ok, "Status FAULT: answered at once by TrainerStatus FailSafe = 1, SimStale = 0 and "
            "BrakeCommand 0 N*m", "exit %d, answer %s, %s" % (rc, ans, err.strip()))


def refused_frames(db):
    """A frame the receiver refuses is counted by reason in the statistics, with the first
    line of each reason: not only "N rejected"."""
    lines = crafted(db, riding(0, 1)).splitlines(keepends=True)   # lines 1..200
    text = list(lines)
    motion = lines[11]                                               # -:12, a CrankMotion
    text[11] = motion[:-3] + (b"00" if motion[-3:-1] != b"00" else b"01") + b"\n"
    text[40] = lines[40][:-3] + b"\n"                               # -:41, 7 data bytes
    text.insert(60, lines[59])                                       # -:61, a copy of -:60
    text.append(crafted(db, [(1_000_000, "AppSim", {"Grade": 150.0, "Crr": 0.004,
                                                    "CdARho": 0.5, "WindSpeed": 0.0})]))
    text = b"".join(text)
    rc, _, err = run([TRAINER, "--stdio"], stdin=text)
    want = ("frames the receiver refused or does not consume: 1 bad dlc (first on line -:41), "
            "1 bad crc (first on line -:12), 1 repeated counter (first on line -:61)")
    S.check(rc == 0 and want in err and "1 AppSim refused (a grade beyond +-100 %)" in err and
            "4 rejected" in err,
            "refused frames: the statistics name the reasons and lines: %s" % err.strip(),
            "exit %d, %r" % (rc, err))
    rc, _, err = run([TRAINER, "--stdio", "--can-base", "0x200"], stdin=b"".join(lines))
    S.check(rc == 0 and "200 rejected" in err and
            "does not consume: 200 unknown id (first on line -:1)" in err,
            "a log of another base: 200 frames refused as unknown id, said: %s" % err.strip(),
            "exit %d, %r" % (rc, err))


def app_user(db, tmp):
    """AppUser sets rider + bike; a rider of 0 kg (or a mass out of range) is a counted
    rejection that changes nothing, never a partial total. Seen in SIM at 5 %: the torque
    depends on the mass."""
    def csv_of(extra_args, user):
        csv = os.path.join(tmp, "user.csv")
        frames = riding(0, 2)
        if user is not None:
            frames.insert(0, (0, "AppUser", {"RiderMass": user[0], "BikeMass": user[1]}))
        rc, _, err = run([TRAINER, "--stdio", "--mode", "sim", "--grade", "5", "--log", csv]
                         + extra_args, stdin=crafted(db, frames))
        with open(csv, "rb") as fh:
            return rc, fh.read(), err
    _, ref, _ = csv_of([], None)                                   # 75 + 10 kg
    _, ref75, _ = csv_of(["--rider-mass", "75", "--bike-mass", "0"], None)
    _, ref60, _ = csv_of(["--rider-mass", "50", "--bike-mass", "10"], None)
    S.check(ref != ref75 and ref != ref60, "SIM 5 %: the torque depends on the road mass")
    for user, want, same, what in [
            ((0.0, 10.0), True, ref, "rider 0 kg, bike 10 kg: refused (not a 10-kg total)"),
            ((0.0, 0.0), True, ref, "rider and bike 0 kg: refused"),
            ((0.5, 10.0), True, ref, "rider 0.5 kg: refused"),
            ((600.0, 10.0), True, ref, "rider 600 kg: refused (--rider-mass's 1..500 kg)"),
            ((75.0, 0.0), False, ref75, "rider 75 kg, no bike mass: 75 kg, as --bike-mass 0"),
            ((50.0, 10.0), False, ref60, "rider 50 kg, bike 10 kg: 60 kg")]:
        rc, got, err = csv_of([], user)
        counted = "1 rejected, 1 App frames" in err and "1 AppUser (rider not 1..500 kg" in err
        S.check(rc == 0 and got == same and (counted if want else "rejected as implausible" not in err),
                "AppUser %s" % what, "exit %d, %s" % (rc, err.strip()))


def param_road(db, tmp):
    """--param's road parameters (trainer_crr, the masses, the wheel radius...) are SIM's
    road, as the dedicated options are; an option given too wins. Seen in SIM at 5 %."""
    stdin = crafted(db, riding(0, 2))

    def csv_of(extra_args):
        csv = os.path.join(tmp, "road.csv")
        rc, _, err = run([TRAINER, "--stdio", "--quiet", "--mode", "sim", "--grade", "5",
                          "--log", csv] + extra_args, stdin=stdin)
        with open(csv, "rb") as fh:
            return rc, fh.read(), err
    _, ref, _ = csv_of([])
    for param, option in [("trainer_crr=0.05", ["--crr", "0.05"]),
                          ("trainer_cda_rho_kg_m=1.5", ["--cdarho", "1.5"]),
                          ("trainer_rider_mass_kg=200", ["--rider-mass", "200"]),
                          ("trainer_bike_mass_kg=40", ["--bike-mass", "40"])]:
        rc1, got, err1 = csv_of(["--param", param])
        rc2, want, err2 = csv_of(option)
        S.check(rc1 == 0 and rc2 == 0 and got == want and got != ref,
                "--param %s acts on SIM as %s" % (param, " ".join(option)),
                "exit %d / %d, %s %s" % (rc1, rc2, err1.strip(), err2.strip()))
    rc, got, err = csv_of(["--param", "trainer_wheel_radius_m=0.5"])
    S.check(rc == 0 and got != ref, "--param trainer_wheel_radius_m=0.5 changes the SIM torque",
            "exit %d, %s" % (rc, err.strip()))
    rc, got, err = csv_of(["--param", "trainer_crr=0.05", "--crr", "0.004"])
    S.check(rc == 0 and got == ref, "--crr wins over --param trainer_crr", "exit %d, %s" % (rc, err.strip()))
    rc, _, err = run([TRAINER, "--stdio", "--param", "trainer_inertia_kgm2=3"], stdin=b"")
    S.check(rc == 2 and "no such trainer parameter; the trainer parameters are:" in err and
            "\n  trainer_brake_max_Nm\n" in err,
            "--param with a name that is not a trainer parameter -> exit 2 and the names",
            "exit %d, %r" % (rc, err))


def torque_range(db, tmp):
    """BrakeTorque is 0..655.35 N*m in the DBC: a brake of 1000 N*m (a trainer parameter's
    range) is commanded at most that, and the log says what the wire carries."""
    csv = os.path.join(tmp, "range.csv")
    motion = crafted(db, [(k * 10000, "CrankMotion", MOTION) for k in range(30)])
    rc, out, err = run([TRAINER, "--stdio", "--param", "trainer_brake_max_Nm=1000", "--mode",
                        "resistance", "--resistance", "100", "--log", csv], stdin=motion)
    head, rows = pslog.load_csv(csv)
    tq = head.index("torque_cmd_Nm")
    wire = [pslog.decode(db, f)["BrakeTorque"] for f in decode_out(db, out) if f.id == 0x101]
    S.check(rc == 0 and len(wire) == 30 and len(rows) == 30 and
            all(abs(v - 655.35) < 1e-9 for v in wire) and
            all(abs(r[tq] - 655.35) < 1e-9 for r in rows),
            "RESISTANCE 100 % of a 1000-N*m brake: BrakeCommand and --log at 655.35 N*m "
            "(BrakeTorque's range)",
            "exit %d, wire %s, log %s, %s" % (rc, sorted(set(wire)),
                                                sorted(set(r[tq] for r in rows)), err.strip()))


def cadence_clamped(db):
    """TrainerStatus.MeasuredCadence is 0..250 rpm in the DBC: a 300-rpm CrankMotion is sent
    as 250 rpm, and the statistics at exit say how many frames carried a clamped value."""
    fast = dict(MOTION, Cadence=300.0)
    frames = crafted(db, [(k * 10000, "CrankMotion", fast) for k in range(30)])
    rc, out, err = run([TRAINER, "--stdio", "--mode", "resistance", "--resistance", "10"],
                       stdin=frames)
    st = [pslog.decode(db, f)["MeasuredCadence"] for f in decode_out(db, out) if f.id == 0x120]
    S.check(rc == 0 and len(st) == 3 and all(abs(v - 250.0) < 1e-9 for v in st) and
            "3 frames sent with a value beyond its DBC range" in err,
            "a 300-rpm cadence: TrainerStatus.MeasuredCadence 250 rpm (its DBC maximum), "
            "the 3 clamped frames counted at exit",
            "exit %d, MeasuredCadence %s, %s" % (rc, st, err.strip()))
    rc, out, err = run([TRAINER, "--stdio", "--mode", "resistance", "--resistance", "10"],
                       stdin=crafted(db, [(k * 10000, "CrankMotion", MOTION) for k in range(30)]))
    S.check(rc == 0 and "beyond its DBC range" not in err,
            "at 90 rpm nothing is clamped and the statistics say nothing of it", err.strip())


def shifted(db, frames, t0):
    return [(t + t0, name, vals) for t, name, vals in frames]


def replay_start(db):
    """A log starting at 0.000000 s has the same fail-safe schedule as one starting at
    1 us: one CrankMotion, silence, one frame 2 s later."""
    frames = [(0, "CrankMotion", MOTION), (2_000_000, "Flywheel", FLY)]
    sched = []
    for t0 in (0, 1):
        rc, out, err = run([TRAINER, "--stdio", "--quiet"], stdin=crafted(db, shifted(db, frames, t0)))
        sched.append([(f.t_us - t0, f.id, f.data) for f in decode_out(db, out)])
    last = max(t for t, name, _ in frames if name == "CrankMotion")
    fs = [t for t, i, d in sched[0] if i == 0x120 and pslog.decode(db, pslog.Frame(t, "", i, d, 0))["FailSafe"]]
    S.check(sched[0] == sched[1] and fs and fs[0] - last <= 110_000 and len(fs) == 20,
            "a log starting at 0 s: the same %d output frames as from 1 us, fail-safe %.0f ms "
            "after the last CrankMotion, %d keep-alives in 2 s" %
            (len(sched[0]), (fs[0] - last) / 1e3 if fs else -1, len(fs)),
            "first fail-safe frames at %s us" % fs[:3])


def runner_restart(db, data):
    """A runner stopped and started again (its log twice, the second 12 s later: the
    alive counters start at 0 again) is answered at once: every CrankMotion of the second
    run gets its BrakeCommand and none of its frames is refused as a repeated counter (bus
    time stood still in the gap, so the old run's counters stayed 'fresh' and dozens of
    the new run's frames were refused, up to 0.5 s of fail-safe)."""
    lines = data.decode().splitlines()
    again = []
    for ln in lines:
        stamp, rest = ln.split(" ", 1)
        sec, frac = stamp[1:-1].split(".")
        again.append("(%d.%s) %s" % (int(sec) + 12, frac, rest))
    rc, out, err = run([TRAINER, "--stdio"], stdin=("\n".join(lines + again) + "\n").encode())
    def t_of(ln):
        return int(ln.split(" ", 1)[0][1:-1].replace(".", ""))
    # control resumes with the first CrankMotion after the new run's first Status
    # (RUNNING): until then the old run's final STOPPED holds the fail-safe (tctl.h)
    t_status = min(t_of(ln) for ln in again if " 118#" in ln)
    motion2 = [t_of(ln) for ln in again if " 111#" in ln and t_of(ln) > t_status]
    brakes2 = set(f.t_us for f in decode_out(db, out) if f.id == 0x101 and f.t_us >= 12_000_000)
    unanswered = [t for t in motion2 if t not in brakes2]
    S.check(rc == 0 and "repeated counter" not in err and motion2 and not unanswered,
            "a restarted runner (its log again 12 s later): each of its %d CrankMotion frames "
            "after its first Status answered at once, no repeated-counter refusals"
            % len(motion2),
            "exit %d, %d unanswered (first at %s us): %s"
            % (rc, len(unanswered), unanswered[:1], err.strip()))

def large_timestamps(db):
    """Seconds beyond PS_CANDUMP_MAX_S (9e9, where t_us * 1000 would overflow int64) are a
    clear error in the ASan + UBSan build; up to 9e9 s itself a log replays, fail-safe included."""
    env = dict(os.environ, UBSAN_OPTIONS="print_stacktrace=1")
    cases = [
        (9_300_000_000, 2, "-:1: not a candump -L line: timestamp: more than 9000000000 seconds"),
        (99_999_999_999_999, 2, "-:1: not a candump -L line: timestamp: more than 9000000000 seconds"),
        (8_999_999_999, 0, "1 fail-safes"),  # its last line at 9000000000.000000
    ]
    for sec, want_rc, want in cases:
        log = crafted(db, shifted(db, [(0, "CrankMotion", MOTION), (1_000_000, "Flywheel", FLY)],
                                  sec * 1_000_000))
        p = subprocess.run([ASAN_TRAINER, "--stdio"], input=log, capture_output=True, timeout=60,
                           env=env, cwd=REPO)
        err = p.stderr.decode(errors="replace")
        S.check(p.returncode == want_rc and want in err and "runtime error" not in err,
                "timestamp %d s (ASan + UBSan build) -> exit %d: %s" % (sec, want_rc, err.strip()[:160]),
                "exit %d, %r" % (p.returncode, err[-600:]))
    padded = b"(0000000001.000000) can0 110#0000000000000000\n"
    rc, _, err = run([TRAINER, "--stdio", "--quiet"], stdin=padded)
    S.check(rc == 0, "a zero-padded timestamp (0000000001.000000) is accepted", err)


def long_gaps(db):
    """A gap in the log gets every 100-ms fail-safe keep-alive of a bus (2000 s: no cap at
    1000 s any more); beyond one day of gap the rest is not written, said on stderr with the
    line number and in the statistics."""
    frames = [(1_000_000, "CrankMotion", MOTION), (2_001_000_000, "Flywheel", FLY)]
    rc, out, err = run([TRAINER, "--stdio"], stdin=crafted(db, frames))
    ka = [f.t_us for f in decode_out(db, out) if f.id == 0x101][1:]  # after the first command
    steps = [b - a for a, b in zip(ka, ka[1:])]
    S.check(rc == 0 and len(ka) == 20000 and steps and max(steps) == 100_000 and
            ka[-1] == 2_001_000_000 and "not written" not in err,
            "a 2000-s gap: %d keep-alives %.0f..%.0f ms apart, up to the next line"
            % (len(ka), min(steps) / 1e3 if steps else -1, max(steps) / 1e3 if steps else -1),
            "exit %d, last %s, %s" % (rc, ka[-1:] if ka else None, err.strip()))
    frames = [(1_000_000, "CrankMotion", MOTION), (1_000_000 + 2 * 86400_000_000, "Flywheel", FLY)]
    rc, out, err = run([TRAINER, "--stdio"], stdin=crafted(db, frames))
    lines = out.splitlines()
    n_brake = sum(1 for ln in lines if b" 101#" in ln)
    # the command at the CrankMotion, 863999 keep-alives from 1.1 s to 86400.9 s (the day
    # ticked), one at the next line
    S.check(rc == 0 and n_brake == 1 + 863999 + 1 and
            "-:2: a gap of 172800.000000 s before this line: the fail-safe keep-alives after its "
            "first 86400 s are not written" in err and
            "keep-alives not written for 86400.000000 s of log time" in err,
            "a 2-day gap: %d BrakeCommand (the first day's keep-alives, then the next line's), "
            "the rest reported" % n_brake, "exit %d, %s" % (rc, err.strip()))


def asan_same(data, out):
    if not os.path.exists(ASAN_TRAINER):
        S.check(False, "%s built" % ASAN_TRAINER)
        return
    env = dict(os.environ, ASAN_OPTIONS="detect_leaks=1", UBSAN_OPTIONS="print_stacktrace=1")
    p = subprocess.run([ASAN_TRAINER, "--stdio", "--quiet"], input=data, capture_output=True,
                       timeout=120, env=env, cwd=REPO)
    S.check(p.returncode == 0 and p.stdout == out,
            "ASan + UBSan build: same output bytes (%d), exit %d" % (len(p.stdout), p.returncode),
            p.stderr.decode(errors="replace")[-400:])


def pedalsim_options(tmp):
    bad = os.path.join(tmp, "bad.scn")
    with open(bad, "w") as fh:
        fh.write("0 start\n1 erg 5000\n")
    sink = "log:" + os.path.join(tmp, "sink.log")
    rc, _, err = run([PEDALSIM, "run", "--scenario", bad, "--can", sink])
    S.check(rc == 2 and "%s:2: erg 5000: out of range 0..4000 W" % bad in err,
            "pedalsim run --scenario with a bad line -> exit 2: %s" % err.strip())
    deep = os.path.join(tmp, *(["d" * 60] * 6))
    os.makedirs(deep, exist_ok=True)
    with open(os.path.join(deep, "bad.scn"), "w") as fh:
        fh.write("0 start\n1 erg 5000\n")
    rc, _, err = run([PEDALSIM, "run", "--scenario", os.path.join(deep, "bad.scn"), "--can",
                      sink])
    S.check(rc == 2 and "%s:2: erg 5000: out of range 0..4000 W" % os.path.join(deep, "bad.scn")
            in err, "pedalsim run --scenario PATH of %d characters: the message names it whole"
            % len(os.path.join(deep, "bad.scn")), err.strip()[-200:])
    rel = os.path.join(tmp, "rel.scn")
    with open(rel, "w") as fh:
        fh.write("0 param thigh_mass_frac 0.3\n0 param shank_mass_frac 0.2\n0.1 reset\n"
                 "0.2 start\n0.5 end\n")
    keep = os.path.join(tmp, "keep.csv")
    with open(keep, "w") as fh:
        fh.write("old\n")
    rc, _, err = run([PEDALSIM, "run", "--fast", "--scenario", rel, "--can", sink, "--csv", keep])
    with open(keep) as fh:
        kept = fh.read() == "old\n"
    S.check(rc == 2 and kept and "%s:3: reset: the parameters set so far break a relation "
            "(param shank_mass_frac on line 2): the legs' mass fractions" % rel in err,
            "pedalsim run --scenario whose param lines break a relation at a reset -> exit 2 "
            "before the run, the CSV untouched: %s" % err.strip())
    g0 = os.path.join(tmp, "g0.scn")
    with open(g0, "w") as fh:
        fh.write("0 param gravity_m_s2 0\n0 model track\n0.1 reset\n0.2 start\n0.5 end\n")
    rc, _, err = run([PEDALSIM, "run", "--fast", "--scenario", g0, "--can", sink, "--csv", keep])
    with open(keep) as fh:
        kept = fh.read() == "old\n"
    S.check(rc == 2 and kept and "%s:3: reset: the track model cannot be set up from the "
            "parameters set so far: value out of range (no static equilibrium on both tyres" % g0
            in err, "pedalsim run --scenario: a reset the model cannot start from -> exit 2 "
            "before the run, its cause and line named, the CSV untouched (it used to run in "
            "FAULT and exit 1)", err.strip()[-600:])
    hz = os.path.join(tmp, "hz.scn")
    with open(hz, "w") as fh:
        fh.write("0 model ergometer\n0 param hip_z_m 1.2\n0.1 reset\n0.5 end\n")
    rc, _, err = run([PEDALSIM, "run", "--fast", "--scenario", hz, "--can", sink])
    S.check(rc == 2 and "%s:3: reset: the ergometer model cannot be set up from the parameters "
            "set so far: value out of range (a pedal out of the leg's reach" % hz in err,
            "pedalsim run --scenario: a pedal out of reach after its param lines -> exit 2: %s"
            % err.strip()[-300:])
    rc, _, err = run([PEDALSIM, "run", "--fast", "--duration", "0.1", "--param", "hip_z_m=1.2",
                      "--can", sink])
    S.check(rc == 2 and "the ergometer model cannot be set up from the parameters: value out "
            "of range (a pedal out of the leg's reach" in err,
            "pedalsim run --param with a pedal out of reach -> exit 2 (bad input, as for sim): %s"
            % err.strip())
    rc, _, err = run([PEDALSIM, "run", "--scenario", os.path.join(tmp, "none.scn")])
    S.check(rc == 2 and "none.scn: cannot read: No such file or directory" in err,
            "pedalsim run --scenario missing file -> exit 2 (bad input): %s" % err.strip())
    rc, _, err = run([PEDALSIM, "run", "--scenario", tmp, "--can", sink])
    S.check(rc == 2 and "%s: cannot read: Is a directory" % tmp in err,
            "pedalsim run --scenario FOLDER -> exit 2: %s" % err.strip())
    rc, _, err = run([PEDALSIM, "run", "--lockstep", "100"])
    S.check(rc == 2 and "--lockstep '100': lock-step needs --can socketcan:IFACE (a controller "
            "on the bus), not --can log:" in err,
            "pedalsim run --lockstep with log: -> exit 2: %s" % err.strip())
    rc, _, err = run([PEDALSIM, "run", "--can", "socketcan:" + "x" * 16, "--duration", "0.1"])
    S.check(rc == 2 and "--can 'socketcan:%s': an interface name has 1..15 printable characters"
            % ("x" * 16) in err,
            "pedalsim run --can socketcan: with a 16-character name -> exit 2 (bad usage, as "
            "--log-iface; it was 1): %s" % err.strip())
    rc, _, err = run([PEDALSIM, "run", "--table", "optimal"])
    S.check(rc == 2 and "expected builtin, file:PATH, file:builtin, cruise or passive" in err,
            "pedalsim run --table optimal -> exit 2: %s" % err.strip())
    rc, _, err = run([PEDALSIM, "run", "--param", "trainer_brake_max_Nm=-1"])
    S.check(rc == 2 and "trainer_brake_max_Nm" in err,
            "pedalsim run --param trainer_brake_max_Nm=-1 -> exit 2: %s" % err.strip())
    ok = os.path.join(tmp, "end.scn")
    with open(ok, "w") as fh:
        fh.write("0 model trainer\n0 reset\n0 start\n0 brake torque 2\n0.5 end\n")
    rc, _, err = run([PEDALSIM, "run", "--fast", "--scenario", ok, "--can", sink])
    S.check(rc == 0 and "finished (scenario end)" in err and "periods: 501 " in err and
            "brake TORQUE from the scenario" in err,
            "pedalsim run: a scenario's end stops the run after its period (exit %d)" % rc, err)


def flywheel_missing(db, tmp):
    """ERG without a fresh Flywheel frame (none at all, or none after 1 s) releases the
    brake and says so; it asked the brake maximum (60 N*m) from the 1-rad/s floor."""
    def torques(frames):
        csv = os.path.join(tmp, "fly.csv")
        rc, _, err = run([TRAINER, "--stdio", "--log", csv], stdin=crafted(db, frames))
        with open(csv) as fh:
            rows = list(csv_mod.DictReader(fh))
        return rc, [(float(r["t_s"]), float(r["torque_cmd_Nm"])) for r in rows], err
    motion = [(k * 10000 + 1, "CrankMotion", MOTION) for k in range(300)]
    rc, rows, err = torques(motion)
    S.check(rc == 0 and rows and all(tq == 0.0 for _, tq in rows) and
            "300 ERG/SIM steps with the brake released: no fresh Flywheel frame" in err,
            "ERG with no Flywheel frame: the brake released at every step, counted",
            "exit %d, %s" % (rc, err.strip()[-200:]))
    frames = [f for f in riding(0, 3) if f[1] == "CrankMotion" or f[0] < 1000000]
    rc, rows, err = torques(frames)
    before = [tq for t, tq in rows if 0.5 < t < 1.0]
    after = [tq for t, tq in rows if t > 1.2]
    S.check(rc == 0 and before and min(before) > 0.0 and after and all(tq == 0.0 for tq in after)
            and "ERG/SIM steps with the brake released" in err,
            "ERG whose Flywheel frames stop at 1 s: braking before, released 100 ms after",
            "exit %d, %s" % (rc, err.strip()[-200:]))


def counter_gaps(db):
    """Frames lost on the bus (AliveCounter gaps up to 3) are tolerated and counted."""
    lines = crafted(db, riding(0, 1)).decode().splitlines(True)
    motion = [i for i, ln in enumerate(lines) if " 111#" in ln]
    drop = {motion[10], motion[20], motion[21]}  # one lost, then two in a row
    stdin = "".join(ln for i, ln in enumerate(lines) if i not in drop).encode()
    rc, _, err = run([TRAINER, "--stdio"], stdin=stdin)
    S.check(rc == 0 and "3 frames missing on the bus: AliveCounter gaps of up to 3 frames, "
            "tolerated" in err and " 0 rejected" in err,
            "frames lost on the bus: tolerated, counted", "exit %d, %s" % (rc, err.strip()))


def bench_no_effect(db):
    """--bench-torque over a log whose brake never follows says it measured nothing."""
    rc, _, err = run([TRAINER, "--stdio", "--bench-torque", "0:10:0.5"],
                     stdin=crafted(db, riding(0, 3)))
    S.check(rc == 0 and "no effect seen in Flywheel.BrakeTorqueActual (no latency measured)"
            in err, "--bench-torque without any effect: said", "exit %d, %s" % (rc, err.strip()))


def guard_order(db, tmp):
    """--guard sets the guard whatever the order: the stall release (below 20 rpm for 2 s)
    works below it, so a guard under 20 rpm lowers it, and a later --guard 60 restores it."""
    slow = []
    for k in range(600):  # 6 s of a rider at 10 rpm (40 rpm at the flywheel)
        t = k * 10000
        slow += [(t, "Flywheel", dict(FLY, FlywheelSpeed=40.0)),
                 (t + 1, "CrankMotion", dict(MOTION, Cadence=10.0, CrankPower=20.0))]
    stdin = crafted(db, slow)

    def torques(extra):
        csv = os.path.join(tmp, "guard.csv")
        rc, _, err = run([TRAINER, "--stdio", "--quiet", "--log", csv] + extra, stdin=stdin)
        with open(csv) as fh:
            rows = list(csv_mod.DictReader(fh))
        return rc, [float(r["torque_cmd_Nm"]) for r in rows], err
    rc60, t60, _ = torques(["--guard", "60"])
    rc_o, t_o, _ = torques(["--guard", "10", "--guard", "60"])
    rc10, t10, _ = torques(["--guard", "10"])
    S.check(rc60 == 0 and rc_o == 0 and rc10 == 0 and t60 == t_o,
            "--guard 10 --guard 60 is --guard 60 (the stall release back at 20 rpm)")
    S.check(t60[-1] == 0.0 and t10[-1] > 0.0,
            "a rider at 10 rpm: released by --guard 60 (torque 0 at the end), not by --guard 10 "
            "(%.3f N*m)" % t10[-1])


def main():
    for b in (TRAINER, PEDALSIM):
        if not os.path.exists(b):
            S.check(False, "%s built" % b)
            return S.summary()
    db = pslog.load_db()
    usage_errors()
    no_can_here()
    malformed_lines()
    with tempfile.TemporaryDirectory() as tmp:
        data, out = replay(db, tmp)
        failsafe(db, data)
        write_errors(data, tmp)
        same_files(data, tmp)
        log_descriptors(data, tmp)
        bus_fails_log_kept(tmp)
        replay_fails_log_kept(data, tmp)
        stop_while_waiting(data, tmp)
        stop_restart(db, tmp)
        replay_start(db)
        runner_restart(db, data)
        large_timestamps(db)
        long_gaps(db)
        crank_events(db, tmp)
        crank_event_wrap(db, tmp)
        crank_event_bus_span(db, tmp)
        app_stale(db)
        sim_fault(db)
        refused_frames(db)
        app_user(db, tmp)
        param_road(db, tmp)
        torque_range(db, tmp)
        cadence_clamped(db)
        guard_order(db, tmp)
        counter_gaps(db)
        bench_no_effect(db)
        flywheel_missing(db, tmp)
        asan_same(data, out)
        pedalsim_options(tmp)
    return S.summary()


if __name__ == "__main__":
    sys.exit(main())

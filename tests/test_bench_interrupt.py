#!/usr/bin/python3
"""test_bench_interrupt.py - Ctrl-C on `make bench` ends the run.

tests/run-bench.sh runs every benchmark in a process group of its own and,
on SIGINT / SIGTERM, stops that group and exits 130 with "run-bench:
interrupted". Checked with a copy of the script in a scratch tree whose two
benchmarks are stand-ins: the first behaves like `pedalsim optimize` (it
catches SIGINT and SIGTERM, says so and exits 0, which made the old loop go
on) and keeps a child process running; the second only says that it ran.

A terminal's Ctrl-C is SIGINT to the whole foreground process group: the
script is started in a new session with SIGINT at its default (a background
job of a shell starts with it ignored, which no shell can trap) and the
signal goes to that session's group. Also: without a signal both benchmarks
run and the exit status is 0; a benchmark that exits non-zero does not stop
the others, is named in the closing "run-bench: FAILED:" line and makes the
exit status 1; SIGTERM to the script alone does the same as Ctrl-C. Ends with "bench_interrupt: N passed, M failed".
"""

import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
RUN_BENCH = os.path.join(HERE, "run-bench.sh")

passed = 0
failed = 0


def check(ok, name, detail=""):
    global passed, failed
    if ok:
        passed += 1
        print("  ok   %s" % name)
    else:
        failed += 1
        print("  FAIL %s%s" % (name, (": " + detail) if detail else ""))


# The first stand-in: a long run that catches SIGINT / SIGTERM and exits 0,
# with a child (its pid in a file) that must not outlive the interrupt.
BENCH_A = """#!/bin/bash
trap 'echo "a: stopped"; exit 0' INT TERM
if [ -n "${FAKE_BENCH_SHORT:-}" ]; then echo "a: done"; exit 0; fi
sleep 60 &
echo $! > "$FAKE_BENCH_DIR/a.child"
echo "a: started"
wait
echo "a: done"
"""
BENCH_B = """#!/bin/bash
echo "b: ran"
if [ -n "${FAKE_BENCH_FAIL:-}" ]; then exit 3; fi
"""


def alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    # a zombie (exited, not yet reaped by its parent) has stopped too
    try:
        with open("/proc/%d/stat" % pid) as fh:
            return fh.read().split(") ")[-1].split()[0] != "Z"
    except OSError:
        return False


def start(tree, env_extra):
    env = dict(os.environ)
    env.update({"BUILD": os.path.join(tree, "build"), "FAKE_BENCH_DIR": tree})
    env.update(env_extra)
    return subprocess.Popen(
        ["bash", os.path.join(tree, "tests", "run-bench.sh")], cwd=tree, env=env,
        stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
        start_new_session=True,
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))


def wait_for(path, seconds):
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        if os.path.exists(path) and os.path.getsize(path) > 0:
            return True
        time.sleep(0.02)
    return False


def finish(p, seconds):
    """(exit status or None when still running after `seconds`, output)."""
    try:
        out, _ = p.communicate(timeout=seconds)
        return p.returncode, out.decode(errors="replace")
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        out, _ = p.communicate()
        return None, out.decode(errors="replace")


def interrupted(tree, how):
    child_file = os.path.join(tree, "a.child")
    if os.path.exists(child_file):
        os.remove(child_file)
    p = start(tree, {})
    if not wait_for(child_file, 20):
        rc, out = finish(p, 1)
        check(False, "%s: the first benchmark started" % how, out)
        return
    time.sleep(0.2)  # the stand-in's trap is set before it writes the file
    child = int(open(child_file).read())
    t0 = time.monotonic()
    if how == "Ctrl-C":
        os.killpg(p.pid, signal.SIGINT)  # what the terminal does
    else:
        os.kill(p.pid, signal.SIGTERM)
    rc, out = finish(p, 20)
    dt = time.monotonic() - t0
    end = time.monotonic() + 5
    while alive(child) and time.monotonic() < end:
        time.sleep(0.02)
    check(rc == 130 and "run-bench: interrupted" in out,
          "%s: run-bench.sh exits 130 and says interrupted (%.2f s)" % (how, dt),
          "exit %s, output %r" % (rc, out))
    check("b: ran" not in out and "a: done" not in out,
          "%s: the run ends there: the next benchmark does not run" % how, repr(out))
    check(not alive(child), "%s: the interrupted benchmark's processes are stopped" % how,
          "pid %d still running" % child)
    if alive(child):
        os.kill(child, signal.SIGKILL)


def main():
    tree = tempfile.mkdtemp(prefix="ps-bench-int.")
    try:
        os.makedirs(os.path.join(tree, "tests"))
        os.makedirs(os.path.join(tree, "build", "tests"))
        shutil.copy(RUN_BENCH, os.path.join(tree, "tests", "run-bench.sh"))
        for name, text in (("bench-a.sh", BENCH_A), ("bench-b.sh", BENCH_B)):
            with open(os.path.join(tree, "tests", name), "w") as fh:
                fh.write(text)

        p = start(tree, {"FAKE_BENCH_SHORT": "1"})
        rc, out = finish(p, 30)
        check(rc == 0 and "a: done" in out and "b: ran" in out and "interrupted" not in out,
              "no signal: every benchmark runs, exit 0", "exit %s, output %r" % (rc, out))

        p = start(tree, {"FAKE_BENCH_SHORT": "1", "FAKE_BENCH_FAIL": "1"})
        rc, out = finish(p, 30)
        check(rc == 1 and "a: done" in out and "-- bench-b.sh: exit 3" in out
              and "run-bench: FAILED: bench-b.sh" in out,
              "a failing benchmark: the others run, it is named, exit 1",
              "exit %s, output %r" % (rc, out))

        interrupted(tree, "Ctrl-C")
        interrupted(tree, "SIGTERM")
    finally:
        shutil.rmtree(tree, ignore_errors=True)
    print("bench_interrupt: %d passed, %d failed" % (passed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

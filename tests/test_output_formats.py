#!/usr/bin/python3
"""test_output_formats.py - pedalsim's output files, read by standard tools
written elsewhere, the way the README's "Reading the outputs" tells users to.

  * CSV (sim --log, run --csv, ps-trainer --log, results/*.csv): Python's
    csv module, numpy.genfromtxt (names=True; the tables' '#' lines filtered
    as the README shows) - ASCII, LF line endings, a final newline, one
    header of unique non-empty names, the same number of fields on every
    row, no trailing comma, every field a plain C-locale decimal number
    (no NaN / inf), and numpy reads the same values as float().
  * candump -L logs (run --can log:, --fast and paced, and ps-trainer
    --stdio's answer): python-can's CanutilsLogReader reads every line,
    timestamps never decrease; can-utils log2long converts every line;
    log2asc -> asc2log gives back the same frames at the same relative
    times for a wall-clock log, and for a --fast log (first timestamp below
    1 s) after the README's whole-second shift; python-can's logconvert
    writes a Vector ASC that its ASCReader reads back the same.
  * SVG (plot --table builtin): well-formed (xml.etree and xmllint),
    width / height / viewBox declared, labels as <text> with a generic
    family last in font-family, rendered by rsvg-convert with nothing on
    stderr at the declared size.
Needs can-utils, python3-can, python3-numpy, librsvg2-bin, libxml2-utils
(tests/install-deps.sh). Ends with "output_formats: N passed, M failed".
"""

import csv
import os
import re
import struct
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import can
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BUILD = os.environ.get("BUILD", "build")
PS = os.path.join(ROOT, BUILD, "pedalsim")
TRAINER = os.path.join(ROOT, BUILD, "ps-trainer")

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


def info(text):
    print("  info %s" % text)


def slurp(path, mode="r"):
    with open(path, mode) as fh:
        return fh.read()


def run(argv, stdin=None, stdout=subprocess.PIPE):
    return subprocess.run(argv, stdin=stdin, stdout=stdout, stderr=subprocess.PIPE)


NUMBER = re.compile(r"^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$")


def check_csv(path, label, comments):
    raw = slurp(path, "rb")
    check(raw.isascii() and b"\r" not in raw and raw.endswith(b"\n"),
          "%s: ASCII, LF line endings, a final newline" % label)
    lines = raw.decode("ascii").split("\n")[:-1]
    meta = [ln for ln in lines if ln.startswith("#")]
    body = [ln for ln in lines if not ln.startswith("#")]
    check(comments or not meta, "%s: no '#' lines%s" % (label, "" if comments else " (plain CSV)"))
    check(all(not ln.startswith("#") for ln in lines[len(meta):]),
          "%s: the '#' lines, if any, all come before the header" % label)
    rows = list(csv.reader(body))
    head = rows[0]
    check(len(set(head)) == len(head) and all(re.match(r"^[A-Za-z][A-Za-z0-9_]*$", h) for h in head),
          "%s: %d unique, non-empty, identifier-like column names" % (label, len(head)),
          str([h for h in head if head.count(h) > 1 or not h][:5]))
    widths = set(len(r) for r in rows)
    check(widths == {len(head)} and not any(ln.endswith(",") for ln in body),
          "%s: %d rows of %d fields, no trailing comma" % (label, len(rows) - 1, len(head)),
          "field counts %s" % sorted(widths))
    bad = [v for r in rows[1:] for v in r if not NUMBER.match(v)]
    check(not bad, "%s: every field a plain decimal number (C locale, no NaN / inf)" % label,
          str(bad[:5]))
    # numpy: the README's one-liners
    if comments:
        with open(path) as fh:
            a = np.genfromtxt((ln for ln in fh if ln[0] != "#"), delimiter=",", names=True)
    else:
        a = np.genfromtxt(path, delimiter=",", names=True)
    same = (a.shape == (len(rows) - 1,) and list(a.dtype.names) == head and
            all(float(rows[i + 1][j]) == a[head[j]][i] for i in range(0, len(rows) - 1, 97)
                for j in range(len(head))))
    check(same, "%s: numpy.genfromtxt(names=True) reads %s rows x %d named columns, the same values"
          % (label, a.shape[0] if a.shape else "?", len(a.dtype.names or ())))


def frames_of(msgs):
    return [(m.arbitration_id, bytes(m.data)) for m in msgs]


def rel_times(msgs):
    return [m.timestamp - msgs[0].timestamp for m in msgs]


def check_candump(path, label, tmp):
    lines = slurp(path).splitlines()
    msgs = list(can.CanutilsLogReader(path))
    ts = [m.timestamp for m in msgs]
    check(len(msgs) == len(lines) > 0 and all(not m.is_extended_id and m.dlc == 8 for m in msgs),
          "%s: python-can CanutilsLogReader reads all %d lines (11-bit ids, 8 bytes)"
          % (label, len(lines)), "%d messages" % len(msgs))
    check(all(a <= b for a, b in zip(ts, ts[1:])), "%s: timestamps never decrease" % label)
    with open(path, "rb") as fin:
        r = run(["log2long"], stdin=fin)
    out = r.stdout.decode().splitlines()
    check(r.returncode == 0 and len(out) == len(lines) and not r.stderr,
          "%s: log2long converts every line" % label, "exit %d, %d lines" % (r.returncode, len(out)))
    iface = lines[0].split()[1]
    src = path
    if ts[0] < 1.0:  # the README's whole-second shift for log2asc
        src = os.path.join(tmp, os.path.basename(path) + ".shifted")
        with open(src, "wb") as fh:
            r = run(["awk", '{split(substr($1, 2, length($1) - 2), t, "."); '
                            '$1 = "(" t[1] + 1000 "." t[2] ")"; print}', path], stdout=fh)
        check(r.returncode == 0, "%s: shifted by 1000 s for log2asc" % label)
    asc = os.path.join(tmp, os.path.basename(path) + ".asc")
    with open(asc, "wb") as fh:
        r = run(["log2asc", "-I", src, iface], stdout=fh)
    text = slurp(asc)
    check(r.returncode == 0 and text.count("\ndate ") + text.startswith("date ") == 1,
          "%s: log2asc writes one ASC header" % label,
          "exit %d, %d headers" % (r.returncode, text.count("date ")))
    back = os.path.join(tmp, os.path.basename(path) + ".back")
    with open(back, "wb") as fh:
        r = run(["asc2log", "-I", asc], stdout=fh)
    got = list(can.CanutilsLogReader(back)) if r.returncode == 0 else []
    err = max((abs(a - b) for a, b in zip(rel_times(msgs), rel_times(got))), default=-1.0)
    check(frames_of(got) == frames_of(msgs) and 0.0 <= err < 2e-6,
          "%s: log2asc -> asc2log: the same %d frames at the same relative times" % (label, len(got)),
          "exit %d, %d frames, max time error %.6f s" % (r.returncode, len(got), err))
    asc2 = os.path.join(tmp, os.path.basename(path) + ".pc.asc")
    r = run([sys.executable, "-m", "can.logconvert", path, asc2])
    got = list(can.ASCReader(asc2)) if r.returncode == 0 else []
    err = max((abs(a - b) for a, b in zip(rel_times(msgs), rel_times(got))), default=-1.0)
    check(frames_of(got) == frames_of(msgs) and 0.0 <= err < 2e-6,
          "%s: python-can logconvert to ASC and ASCReader: the same frames and times" % label,
          "exit %d, %d frames, max time error %.6f s" % (r.returncode, len(got), err))


def png_size(path):
    with open(path, "rb") as fh:
        head = fh.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n":
        return None
    return struct.unpack(">II", head[16:24])


def check_svg(path):
    label = os.path.basename(path)
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        check(False, "%s: xml.etree parses it" % label, str(e))
        return
    ns = "{http://www.w3.org/2000/svg}"
    r = run(["xmllint", "--noout", path])
    check(r.returncode == 0 and not r.stderr, "%s: well-formed (xml.etree, xmllint)" % label,
          r.stderr.decode()[:200])
    w, h, vb = root.get("width"), root.get("height"), root.get("viewBox")
    check(root.tag == ns + "svg" and w and h and vb and
          [float(x) for x in vb.split()] == [0.0, 0.0, float(w), float(h)],
          "%s: svg root with width %s, height %s and a matching viewBox" % (label, w, h))
    texts = root.iter(ns + "text")
    fams = set()
    n = 0
    for t in texts:
        n += 1
        fams.add(t.get("font-family") or "")
    generic = ("serif", "sans-serif", "monospace")
    check(n > 10 and all(f.split(",")[-1].strip() in generic for f in fams),
          "%s: %d labels as <text>, each font-family ending in a generic family" % (label, n),
          str(sorted(fams)))
    png = path + ".png"
    r = run(["rsvg-convert", "-o", png, path])
    size = png_size(png) if r.returncode == 0 else None
    check(r.returncode == 0 and not r.stderr and size == (round(float(w)), round(float(h))),
          "%s: rsvg-convert renders it, nothing on stderr, %s px" % (label, size),
          "exit %d: %s" % (r.returncode, r.stderr.decode()[:200]))


def main():
    for exe in (PS, TRAINER):
        if not os.access(exe, os.X_OK):
            check(False, "%s built" % exe)
            print("output_formats: %d passed, %d failed" % (passed, failed))
            return 1
    with tempfile.TemporaryDirectory() as tmp:
        p = lambda name: os.path.join(tmp, name)
        r = run([PS, "sim", "--model", "track", "--duration", "0.3", "--log", p("sim.csv")])
        check(r.returncode == 0, "pedalsim sim --log", r.stderr.decode()[:200])
        r = run([PS, "run", "--fast", "--model", "trainer", "--duration", "1.5",
                 "--can", "log:" + p("fast.log"), "--csv", p("run.csv")])
        check(r.returncode == 0, "pedalsim run --fast --can log: --csv", r.stderr.decode()[:200])
        r = run([PS, "run", "--duration", "0.2", "--log-iface", "vcan0",
                 "--can", "log:" + p("wall.log"), "--csv", p("wall.csv")])
        check(r.returncode == 0, "pedalsim run (paced) --can log:", r.stderr.decode()[:200])
        with open(p("fast.log"), "rb") as fin, open(p("ctl.log"), "wb") as fout:
            r = run([TRAINER, "--stdio", "--log", p("ctl.csv")], stdin=fin, stdout=fout)
        check(r.returncode == 0, "ps-trainer --stdio --log", r.stderr.decode()[:200])
        r = run([PS, "plot", "--table", "builtin", "--out", p("figs")])
        check(r.returncode == 0, "pedalsim plot --table builtin", r.stderr.decode()[:200])

        for f, label in (("sim.csv", "sim --log"), ("run.csv", "run --csv --fast"),
                         ("wall.csv", "run --csv (paced)"), ("ctl.csv", "ps-trainer --log")):
            if os.path.exists(p(f)):
                check_csv(p(f), label, comments=False)
        for t in ("track", "ergometer"):
            check_csv(os.path.join(ROOT, "results", t + ".csv"), "results/%s.csv" % t, comments=True)
        for f, label in (("fast.log", "run --fast log"), ("wall.log", "run paced log"),
                         ("ctl.log", "ps-trainer --stdio log")):
            if os.path.exists(p(f)):
                check_candump(p(f), label, tmp)
        figs = sorted(os.listdir(p("figs"))) if os.path.isdir(p("figs")) else []
        check(len(figs) >= 3, "plot wrote %d figures" % len(figs))
        for f in figs:
            check_svg(os.path.join(p("figs"), f))
    print("output_formats: %d passed, %d failed" % (passed, failed))
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())

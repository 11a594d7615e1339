#!/usr/bin/python3
"""dbcgen.py - validate hil/pedalsim.dbc and generate the C codec from it.

Usage:
    dbcgen.py DBC OUT_H OUT_C     write the codec (header, source)
    dbcgen.py --check DBC         validate only
    dbcgen.py --busload DBC       validate and print the bus load table
    dbcgen.py --help              this text

Exit status: 0; 2 bad usage (OUT_H or OUT_C naming the DBC or each other
included: nothing is written) or a DBC the generator does not accept (the
message names file:line; a file over 16 MiB, a NUL byte or another control
character is refused as no DBC); 1 an output that cannot be written, or
(--busload) a bus load of 50 % or more. Outputs: a symbolic link is followed
and stays; a device or FIFO (/dev/null, /dev/stdout) is written directly; a
regular file is replaced by a rename, both only once both are written.

The DBC is pedalsim's single source of truth for its CAN interface; the
generated include/pedalsim/can_db.h and src/can_db.c are committed and
tests/test-dbc-generated.sh fails when they differ from a fresh run.

What the generator accepts (anything else is an error naming file:line):
  * classic CAN: 11-bit identifiers (no bit 31), DLC 8, unique ids/names;
  * a message's SG_ lines directly after its BO_ line (an SG_ after any
    other statement belongs to no message);
  * every SG_ with its receivers (Vector__XXX for none);
  * Intel (@1) signals only, 1..32 bits, inside the 64 payload bits, not
    overlapping (signals of different multiplexer values may share bits);
  * at most one multiplexer (M) per message, mN signals only with one;
  * factor > 0, min <= max, a [min|max] that contains at least one raw value;
  * every message: a CM_ comment, BA_ "GenMsgCycleTime" > 0, an AliveCounter
    signal at 52|4@1+ (1,0); a Crc signal, if any, at 56|8@1+ (1,0);
  * VAL_, BA_, CM_ only for messages/signals that exist, at most one of each
    per object (a second BA_ of the same attribute, CM_ or VAL_ is an error);
    node names from BU_; within one VAL_, no value or name twice;
  * GenMsgCycleTime, GenMsgStartDelayTime, PsTimeoutTime (0..65535 ms) and
    GenSigStartValue defined INT; BA_DEF_ limits that are numbers; every
    attribute value (BA_, BA_DEF_DEF_) of its defined type, within its
    limits, a STRING one quoted;
  * names that stay distinct as C identifiers (CrankMotion, Crank_Motion
    would both be crank_motion; nodes App, APP both PS_CAN_NODE_APP), none
    a C keyword (a signal Int would be a member int).
Output is deterministic (same DBC, same bytes): no dates, no paths.
"""

import math
import os
import re
import sys
import tempfile
from fractions import Fraction

PREFIX = "ps_can"
MPREFIX = "PS_CAN"
DEFAULT_BASE = 0x100
ALIVE = ("AliveCounter", 52, 4)
CRC = ("Crc", 56, 8)
# attributes the codec stores as integers; the message ones in uint16_t (ms)
INT_ATTRS = ("GenMsgCycleTime", "GenMsgStartDelayTime", "PsTimeoutTime", "GenSigStartValue")
MSG_MS_ATTRS = ("GenMsgCycleTime", "GenMsgStartDelayTime", "PsTimeoutTime")
BITRATE = 500000
# Worst-case bits of a classic frame with an 11-bit identifier and n data
# bytes: 44 + 8n + stuff bits (at most floor((34 + 8n - 1) / 4)) + 3 IFS.
def frame_bits_worst(n):
    return 44 + 8 * n + (34 + 8 * n - 1) // 4 + 3


def frame_bits_nominal(n):
    return 44 + 8 * n + 3


class DbcError(Exception):
    pass


class Signal:
    def __init__(self, line):
        self.line = line
        self.name = ""
        self.start = 0
        self.length = 0
        self.signed = False
        self.factor_txt = "1"
        self.offset_txt = "0"
        self.factor = Fraction(1)
        self.offset = Fraction(0)
        self.min_txt = "0"
        self.max_txt = "0"
        self.unit = ""
        self.receivers = []
        self.is_mux = False
        self.mux_val = None
        self.comment = ""
        self.start_value = 0
        self.choices = []  # (value, name)
        self.raw_lo = 0
        self.raw_hi = 0
        self.type_lo = 0
        self.type_hi = 0
        self.ctype = ""
        self.seen = {}


class Message:
    def __init__(self, line):
        self.line = line
        self.id = 0
        self.name = ""
        self.dlc = 0
        self.sender = ""
        self.signals = []
        self.comment = ""
        self.attrs = {}
        self.attr_lines = {}
        self.seen = {}
        self.mux = None


def snake(name):
    s = re.sub(r"(?<=[a-z0-9])([A-Z])", r"_\1", name)
    s = re.sub(r"(?<=[A-Z])([A-Z][a-z])", r"_\1", s)
    return s.lower()


NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
IDENT = r"[A-Za-z_][A-Za-z0-9_]*"
C_DOUBLE = re.compile(r"^-?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?$")

RE_BO = re.compile(r"^BO_\s+(\d+)\s+(" + IDENT + r")\s*:\s*(\d+)\s+(" + IDENT + r")\s*$")
RE_SG = re.compile(
    r"^SG_\s+(" + IDENT + r")\s*(M|m\d+)?\s*:\s*(\d+)\|(\d+)@([01])([+-])\s*"
    r"\(\s*(" + NUM + r")\s*,\s*(" + NUM + r")\s*\)\s*"
    r"\[\s*(" + NUM + r")\s*\|\s*(" + NUM + r")\s*\]\s*"
    r"\"([^\"]*)\"\s*(.*)$")
RE_CM_BO = re.compile(r"^CM_\s+BO_\s+(\d+)\s+\"((?:[^\"\\]|\\.)*)\"\s*;$", re.S)
RE_CM_SG = re.compile(r"^CM_\s+SG_\s+(\d+)\s+(" + IDENT + r")\s+\"((?:[^\"\\]|\\.)*)\"\s*;$", re.S)
RE_CM_BU = re.compile(r"^CM_\s+BU_\s+(" + IDENT + r")\s+\"((?:[^\"\\]|\\.)*)\"\s*;$", re.S)
RE_CM_G = re.compile(r"^CM_\s+\"((?:[^\"\\]|\\.)*)\"\s*;$", re.S)
RE_BA_DEF = re.compile(r"^BA_DEF_\s+(?:(BU_|BO_|SG_|EV_)\s+)?\"(" + IDENT + r")\"\s+(INT|HEX|FLOAT|STRING|ENUM)\b(.*);$", re.S)
RE_BA_DEF_DEF = re.compile(r"^BA_DEF_DEF_\s+\"(" + IDENT + r")\"\s+(.*);$")
RE_BA_G = re.compile(r"^BA_\s+\"(" + IDENT + r")\"\s+(" + NUM + r"|\"[^\"]*\")\s*;$")
RE_BA_BO = re.compile(r"^BA_\s+\"(" + IDENT + r")\"\s+BO_\s+(\d+)\s+(" + NUM + r"|\"[^\"]*\")\s*;$")
RE_BA_SG = re.compile(r"^BA_\s+\"(" + IDENT + r")\"\s+SG_\s+(\d+)\s+(" + IDENT + r")\s+(" + NUM + r"|\"[^\"]*\")\s*;$")
RE_BA_BU = re.compile(r"^BA_\s+\"(" + IDENT + r")\"\s+BU_\s+(" + IDENT + r")\s+(" + NUM + r"|\"[^\"]*\")\s*;$")
RE_VAL = re.compile(r"^VAL_\s+(\d+)\s+(" + IDENT + r")\s+((?:\s*-?\d+\s+\"[^\"]*\")*)\s*;$")
RE_VAL_PAIR = re.compile(r"(-?\d+)\s+\"([^\"]*)\"")


def quotes(s):
    """The number of double quotes opening or closing a string in statement
    s: a CM_ text may hold a quote escaped by a backslash (RE_CM_*), which
    does neither."""
    return (re.sub(r"\\.", "", s) if s.startswith("CM_") else s).count('"')


def statements(text):
    """Yields (line_number, statement) with quoted strings allowed to span
    lines and SG_ lines kept separate from their BO_."""
    lines = text.split("\n")
    i = 0
    n = len(lines)
    while i < n:
        raw = lines[i]
        s = raw.strip()
        start = i + 1
        i += 1
        if not s:
            continue
        # a statement continues while a quoted string is open
        while quotes(s) % 2 == 1 and i < n:
            s += "\n" + lines[i]
            i += 1
        if quotes(s) % 2 == 1:
            raise DbcError("%d: unterminated string" % start)
        yield start, s, raw


# a DBC is text of some kB (hil/pedalsim.dbc: 23 kB); a larger file is not one
MAX_DBC_BYTES = 16 << 20
RE_CTRL = re.compile(rb"[\x00-\x08\x0b-\x1f\x7f]")


def parse(path):
    try:
        with open(path, "rb") as f:
            data = f.read(MAX_DBC_BYTES + 1)
    except OSError as e:
        raise DbcError("cannot read %s: %s" % (path, e.strerror))
    if len(data) > MAX_DBC_BYTES:
        raise DbcError(" larger than %d MiB: not a DBC" % (MAX_DBC_BYTES >> 20))
    try:
        text = data.decode("ascii")
    except UnicodeDecodeError as e:
        line = data[: e.start].count(b"\n") + 1
        raise DbcError("%d: non-ASCII byte (the DBC is kept ASCII for every tool)" % line)
    data = data.replace(b"\r\n", b"\n")
    m = RE_CTRL.search(data)
    if m:
        line = data[: m.start()].count(b"\n") + 1
        col = m.start() - (data.rfind(b"\n", 0, m.start()) + 1) + 1
        raise DbcError("%d: column %d: %s (not a text file)" %
                       (line, col, "NUL byte" if data[m.start()] == 0 else
                        "control character 0x%02X" % data[m.start()]))
    text = text.replace("\r\n", "\n")

    db = {"messages": [], "nodes": [], "comment": "", "attr_defs": {}, "attrs": {},
          "version": ""}
    msg = None
    in_ns = False
    pending = []  # (line, kind, args) resolved after all BO_ are read
    for ln, s, raw in statements(text):
        if in_ns:
            if raw.startswith((" ", "\t")) and re.match(r"^" + IDENT + r"$", s):
                continue
            in_ns = False
        # a message's SG_ lines follow its BO_ line; any other statement ends it
        is_sg = s.startswith("SG_ ") or s == "SG_"
        if not is_sg:
            msg = None
        if s.startswith("VERSION"):
            m = re.match(r'^VERSION\s+"([^"]*)"$', s)
            if not m:
                raise DbcError("%d: malformed VERSION" % ln)
            db["version"] = m.group(1)
        elif re.match(r"^NS_\s*:", s):
            in_ns = True
        elif re.match(r"^BS_\s*:", s):
            if s.replace(" ", "") != "BS_:":
                raise DbcError("%d: bus timing (BS_) values are not supported" % ln)
        elif re.match(r"^BU_\s*:", s):
            db["nodes"] = s.split(":", 1)[1].split()
            db["nodes_line"] = ln
            for node in db["nodes"]:
                if not re.match("^" + IDENT + "$", node):
                    raise DbcError("%d: bad node name %r" % (ln, node))
            if len(set(db["nodes"])) != len(db["nodes"]):
                raise DbcError("%d: duplicate node name" % ln)
            upper = [node.upper() for node in db["nodes"]]  # PS_CAN_NODE_<NODE>
            for k, node in enumerate(db["nodes"]):
                if upper.index(upper[k]) != k:
                    raise DbcError("%d: nodes %s and %s have the same C name %s" %
                                   (ln, db["nodes"][upper.index(upper[k])], node, upper[k]))
            if len(db["nodes"]) > 8:
                raise DbcError("%d: more than 8 nodes" % ln)
        elif s.startswith("BO_ ") or s == "BO_":
            m = RE_BO.match(s)
            if not m:
                raise DbcError("%d: malformed BO_ line" % ln)
            msg = Message(ln)
            msg.id = int(m.group(1))
            msg.name = m.group(2)
            msg.dlc = int(m.group(3))
            msg.sender = m.group(4)
            db["messages"].append(msg)
        elif is_sg:
            if msg is None:
                raise DbcError("%d: SG_ outside a BO_ (a message's SG_ lines follow its BO_ "
                               "line, before any other statement)" % ln)
            m = RE_SG.match(s)
            if not m:
                raise DbcError("%d: malformed SG_ line" % ln)
            sg = Signal(ln)
            sg.name = m.group(1)
            mux = m.group(2)
            if mux == "M":
                sg.is_mux = True
            elif mux:
                sg.mux_val = int(mux[1:])
            sg.start = int(m.group(3))
            sg.length = int(m.group(4))
            if m.group(5) != "1":
                raise DbcError("%d: signal %s.%s is big-endian (@0); pedalsim uses Intel "
                               "(@1) signals only" % (ln, msg.name, sg.name))
            sg.signed = m.group(6) == "-"
            sg.factor_txt, sg.offset_txt = m.group(7), m.group(8)
            sg.min_txt, sg.max_txt = m.group(9), m.group(10)
            sg.unit = m.group(11)
            if "\n" in sg.unit:
                raise DbcError("%d: unit of %s.%s spans lines (a closing quote missing?)" %
                               (ln, msg.name, sg.name))
            sg.receivers = [r for r in re.split(r"[\s,]+", m.group(12).strip()) if r]
            if not sg.receivers:
                # a receiver list is part of every SG_ (Vector__XXX for none):
                # a line that ends after the unit is cut short
                raise DbcError("%d: signal %s.%s has no receiver (a node of BU_, or "
                               "Vector__XXX for none): line cut short?" % (ln, msg.name, sg.name))
            msg.signals.append(sg)
        elif s.startswith("CM_"):
            m = RE_CM_SG.match(s)
            if m:
                pending.append((ln, "cm_sg", (int(m.group(1)), m.group(2), m.group(3))))
                continue
            m = RE_CM_BO.match(s)
            if m:
                pending.append((ln, "cm_bo", (int(m.group(1)), m.group(2))))
                continue
            m = RE_CM_BU.match(s)
            if m:
                pending.append((ln, "cm_bu", (m.group(1), m.group(2))))
                continue
            m = RE_CM_G.match(s)
            if m:
                if "comment_line" in db:
                    raise DbcError("%d: second general CM_ (first at line %d)" %
                                   (ln, db["comment_line"]))
                db["comment"] = m.group(1)
                db["comment_line"] = ln
                continue
            raise DbcError("%d: malformed CM_" % ln)
        elif s.startswith("BA_DEF_DEF_"):
            m = RE_BA_DEF_DEF.match(s)
            if not m:
                raise DbcError("%d: malformed BA_DEF_DEF_" % ln)
            pending.append((ln, "ba_def_def", (m.group(1), m.group(2).strip())))
        elif s.startswith("BA_DEF_"):
            m = RE_BA_DEF.match(s)
            if not m:
                raise DbcError("%d: malformed BA_DEF_" % ln)
            name = m.group(2)
            if name in db["attr_defs"]:
                raise DbcError("%d: attribute %s defined twice" % (ln, name))
            spec = m.group(4).strip()
            if m.group(3) in ("INT", "HEX") and not re.match(r"^(-?\d+\s+-?\d+)?$", spec):
                raise DbcError("%d: BA_DEF_ %s: %s limits must be two integers, not %r" %
                               (ln, name, m.group(3), spec))
            if m.group(3) == "FLOAT" and not re.match("^(" + NUM + r"\s+" + NUM + ")?$", spec):
                raise DbcError("%d: BA_DEF_ %s: FLOAT limits must be two numbers, not %r" %
                               (ln, name, spec))
            if name in INT_ATTRS and m.group(3) not in ("INT", "HEX"):
                raise DbcError("%d: attribute %s must be defined INT (pedalsim reads it as "
                               "an integer), not %s" % (ln, name, m.group(3)))
            db["attr_defs"][name] = {"obj": m.group(1) or "", "type": m.group(3),
                                     "spec": spec, "default": None, "line": ln}
        elif s.startswith("BA_"):
            for kind, rx in (("ba_bo", RE_BA_BO), ("ba_sg", RE_BA_SG), ("ba_bu", RE_BA_BU),
                             ("ba_g", RE_BA_G)):
                m = rx.match(s)
                if m:
                    pending.append((ln, kind, m.groups()))
                    break
            else:
                raise DbcError("%d: malformed BA_" % ln)
        elif s.startswith("VAL_TABLE_"):
            raise DbcError("%d: VAL_TABLE_ is not used; give each signal its VAL_" % ln)
        elif s.startswith("VAL_"):
            m = RE_VAL.match(s)
            if not m:
                raise DbcError("%d: malformed VAL_" % ln)
            pairs = [(int(a), b) for a, b in RE_VAL_PAIR.findall(m.group(3))]
            pending.append((ln, "val", (int(m.group(1)), m.group(2), pairs)))
        elif s.startswith("SIG_VALTYPE_"):
            raise DbcError("%d: float signals (SIG_VALTYPE_) are not supported" % ln)
        elif s.startswith("SG_MUL_VAL_"):
            raise DbcError("%d: extended multiplexing (SG_MUL_VAL_) is not supported" % ln)
        elif s.startswith("BO_TX_BU_"):
            raise DbcError("%d: BO_TX_BU_ (several senders) is not supported" % ln)
        else:
            word = s.split()[0]
            if len(word) > 40:
                word = word[:40] + "..."
            raise DbcError("%d: unknown or unsupported statement %s" % (ln, word))
    return db, pending


def attr_value(db, name, txt, ln):
    d = db["attr_defs"].get(name)
    if d is None:
        raise DbcError("%d: attribute %s used without BA_DEF_" % (ln, name))
    if d["type"] in ("INT", "HEX"):
        if not re.match(r"^-?\d+$", txt):
            raise DbcError("%d: attribute %s wants an integer, got %s" % (ln, name, txt))
        v = int(txt)
        lim = d["spec"].split()
        if len(lim) == 2 and not (int(lim[0]) <= v <= int(lim[1])):
            raise DbcError("%d: attribute %s = %d outside %s..%s" % (ln, name, v, lim[0], lim[1]))
        return v
    if d["type"] == "FLOAT":
        if not re.match("^" + NUM + "$", txt):
            raise DbcError("%d: attribute %s wants a number, got %s" % (ln, name, txt))
        v = float(txt)
        lim = d["spec"].split()
        if len(lim) == 2 and not (float(lim[0]) <= v <= float(lim[1])):
            raise DbcError("%d: attribute %s = %s outside %s..%s" % (ln, name, txt, lim[0], lim[1]))
        return v
    # STRING: one quoted string; ENUM: a quoted value name or its index
    if not (re.match(r'^"[^"]*"$', txt) or (d["type"] == "ENUM" and re.match(r"^\d+$", txt))):
        raise DbcError("%d: attribute %s (%s) wants a quoted string%s, got %s" %
                       (ln, name, d["type"], " or an index" if d["type"] == "ENUM" else "", txt))
    return txt[1:-1] if txt.startswith('"') else int(txt)


def resolve(db, pending):
    msgs = db["messages"]
    by_id = {}
    by_name = {}
    for m in msgs:
        if m.id & 0x80000000:
            raise DbcError("%d: message %s has an extended (29-bit) identifier; pedalsim uses "
                           "11-bit identifiers" % (m.line, m.name))
        if m.id > 0x7FF:
            raise DbcError("%d: message %s identifier 0x%X does not fit 11 bits" %
                           (m.line, m.name, m.id))
        if m.id < DEFAULT_BASE:
            raise DbcError("%d: message %s identifier 0x%X is below the default base 0x%X" %
                           (m.line, m.name, m.id, DEFAULT_BASE))
        if m.id in by_id:
            raise DbcError("%d: duplicate identifier 0x%X (%s, first at line %d)" %
                           (m.line, m.id, m.name, by_id[m.id].line))
        if m.name in by_name:
            raise DbcError("%d: duplicate message name %s" % (m.line, m.name))
        by_id[m.id] = m
        by_name[m.name] = m
        if m.dlc != 8:
            raise DbcError("%d: message %s has DLC %d; pedalsim frames are 8 bytes" %
                           (m.line, m.name, m.dlc))
        if m.sender not in db["nodes"]:
            raise DbcError("%d: message %s sender %s is not a node of BU_" %
                           (m.line, m.name, m.sender))
        if not m.signals:
            raise DbcError("%d: message %s has no signals" % (m.line, m.name))
    if not msgs:
        raise DbcError("0: no messages")

    def sig(mid, name, ln):
        m = by_id.get(mid)
        if m is None:
            raise DbcError("%d: no message with identifier %d" % (ln, mid))
        for s in m.signals:
            if s.name == name:
                return m, s
        raise DbcError("%d: message %s has no signal %s" % (ln, m.name, name))

    def once(obj, what, ln, where):
        """A second BA_ of one attribute (or a second CM_) for the same object."""
        seen = obj.seen if hasattr(obj, "seen") else obj.setdefault("seen", {})
        if what in seen:
            raise DbcError("%d: second %s for %s (first at line %d)" %
                           (ln, what if what == "CM_" else 'BA_ "%s"' % what, where, seen[what]))
        seen[what] = ln
        if hasattr(obj, "attr_lines"):
            obj.attr_lines[what] = ln

    db["net"] = {}
    node_seen = {}  # node -> {"CM_" or attribute: line}
    for ln, kind, args in pending:
        if kind == "ba_def_def":
            name, txt = args
            if name not in db["attr_defs"]:
                raise DbcError("%d: BA_DEF_DEF_ of undefined attribute %s" % (ln, name))
            db["attr_defs"][name]["default"] = attr_value(db, name, txt, ln)
    for ln, kind, args in pending:
        if kind == "cm_bo":
            m = by_id.get(args[0])
            if m is None:
                raise DbcError("%d: CM_ for unknown message %d" % (ln, args[0]))
            once(m, "CM_", ln, "message %s" % m.name)
            m.comment = args[1]
        elif kind == "cm_sg":
            m, s = sig(args[0], args[1], ln)
            once(s, "CM_", ln, "signal %s.%s" % (m.name, s.name))
            s.comment = args[2]
        elif kind == "cm_bu":
            if args[0] not in db["nodes"]:
                raise DbcError("%d: CM_ for unknown node %s" % (ln, args[0]))
            once(node_seen.setdefault(args[0], {}), "CM_", ln, "node %s" % args[0])
        elif kind == "ba_bo":
            name, mid, txt = args
            m = by_id.get(int(mid))
            if m is None:
                raise DbcError("%d: BA_ for unknown message %s" % (ln, mid))
            if db["attr_defs"].get(name, {}).get("obj") != "BO_":
                raise DbcError("%d: attribute %s is not a message (BO_) attribute" % (ln, name))
            once(m, name, ln, "message %s" % m.name)
            m.attrs[name] = attr_value(db, name, txt, ln)
        elif kind == "ba_sg":
            name, mid, sname, txt = args
            m, s = sig(int(mid), sname, ln)
            if db["attr_defs"].get(name, {}).get("obj") != "SG_":
                raise DbcError("%d: attribute %s is not a signal (SG_) attribute" % (ln, name))
            once(s, name, ln, "signal %s.%s" % (m.name, s.name))
            v = attr_value(db, name, txt, ln)  # every signal attribute is checked
            if name == "GenSigStartValue":
                s.start_value = v
        elif kind == "ba_bu":
            if args[1] not in db["nodes"]:
                raise DbcError("%d: BA_ for unknown node %s" % (ln, args[1]))
            if db["attr_defs"].get(args[0], {}).get("obj") != "BU_":
                raise DbcError("%d: attribute %s is not a node (BU_) attribute" % (ln, args[0]))
            once(node_seen.setdefault(args[1], {}), args[0], ln, "node %s" % args[1])
            attr_value(db, args[0], args[2], ln)
        elif kind == "ba_g":
            if db["attr_defs"].get(args[0], {}).get("obj", None) != "":
                raise DbcError("%d: attribute %s is not a network attribute" % (ln, args[0]))
            once(db["net"], args[0], ln, "the network")
            db["attrs"][args[0]] = attr_value(db, args[0], args[1], ln)
            if args[0] == "Baudrate" and not (isinstance(db["attrs"][args[0]], int) and
                                              10000 <= db["attrs"][args[0]] <= 1000000):
                raise DbcError("%d: Baudrate %s: expected a whole number of bit/s in "
                               "10000..1000000 (classical CAN)" % (ln, args[1]))
        elif kind == "val":
            m, s = sig(args[0], args[1], ln)
            if s.choices:
                raise DbcError("%d: second VAL_ for %s.%s" % (ln, m.name, s.name))
            s.choices = args[2]
            s.val_line = ln

    cnames = {}
    for m in msgs:
        check_message(db, m)
        other = cnames.setdefault(m.snake, m)
        if other is not m:
            raise DbcError("%d: messages %s and %s (line %d) have the same C name %s" %
                           (m.line, m.name, other.name, other.line, m.snake))
        snames = {}
        for sg in m.signals:
            o = snames.setdefault(sg.snake, sg)
            if o is not sg:
                raise DbcError("%d: signals %s.%s and %s (line %d) have the same C name %s" %
                               (sg.line, m.name, sg.name, o.name, o.line, sg.snake))
    check_c_names(db, msgs)
    return msgs


# names the generated code defines whatever the DBC holds
FIXED_C_NAMES = ["%s_%s" % (MPREFIX, x) for x in (
    "ENC_SATURATED", "ENC_NONFINITE", "DEFAULT_BASE_ID", "MAX_OFFSET", "N_MSG", "BITRATE",
    "MSG_F_CRC", "MSG_F_MUX")] + ["%s_%s" % (PREFIX, x) for x in (
        "signal_info", "msg_info", "msg_table", "db_phys", "db_encode", "db_decode",
        "db_phys_signal")]


# a signal's (a message's) C name is a member of the generated structs: not a
# C99 keyword, nor one of <stdbool.h>'s macros
C_RESERVED = frozenset((
    "auto break case char const continue default do double else enum extern float for goto "
    "if inline int long register restrict return short signed sizeof static struct switch "
    "typedef union unsigned void volatile while bool true false").split())


def check_c_names(db, msgs):
    """Every C name the generator will define, once: names made of a message's
    and a signal's (Control + TableX, ControlTable + X), a VAL_ entry's, or
    one of the fixed names (a message Max: PS_CAN_MAX_OFFSET) would clash."""
    P, M = PREFIX, MPREFIX
    owner = {}

    def add(name, what, ln):
        if name in owner:
            o_what, o_ln = owner[name]
            raise DbcError("%d: %s makes the C name %s, as does %s%s" %
                           (ln, what, name, o_what,
                            "" if o_ln is None else " (line %d)" % o_ln))
        owner[name] = (what, ln)

    for name in FIXED_C_NAMES:
        add(name, "the generator", None)
    for n in db["nodes"]:
        for f in ("NODE", "TX_MASK", "RX_MASK"):
            add("%s_%s_%s" % (M, f, n.upper()), "node %s" % n, db.get("nodes_line", 0))
    for m in msgs:
        for o, what in [(m, "message %s" % m.name)] + [
                (s, "signal %s.%s" % (m.name, s.name)) for s in m.signals]:
            if o.snake in C_RESERVED:
                raise DbcError("%d: %s has the C name %s, a C keyword or macro" %
                               (o.line, what, o.snake))
        what = "message %s" % m.name
        add("%s_MSG_%s" % (M, m.upper), what, m.line)
        for f in ("OFFSET", "FRAME_ID", "LENGTH", "CYCLE_TIME_MS", "START_DELAY_MS",
                  "TIMEOUT_MS"):
            add("%s_%s_%s" % (M, m.upper, f), what, m.line)
        for f in ("t", "phys", "pack", "unpack", "init", "encode", "decode", "is_in_range"):
            add("%s_%s_%s" % (P, m.snake, f), what, m.line)
        for s in m.signals:
            what = "signal %s.%s" % (m.name, s.name)
            for f in ("encode", "decode", "is_in_range"):
                add("%s_%s_%s_%s" % (P, m.snake, s.snake, f), what, s.line)
            for v, cname in s.choices:
                add("%s_%s_%s_%s_CHOICE" % (M, m.upper, s.upper, cname),
                    "VAL_ %s of %s.%s" % (cname, m.name, s.name), s.val_line)


def check_message(db, m):
    if not m.comment:
        raise DbcError("%d: message %s has no CM_ comment" % (m.line, m.name))
    if "GenMsgCycleTime" not in m.attrs or m.attrs["GenMsgCycleTime"] <= 0:
        raise DbcError("%d: message %s has no GenMsgCycleTime (BA_ \"GenMsgCycleTime\" BO_ %d "
                       "<ms>;)" % (m.line, m.name, m.id))
    names = set()
    muxes = [s for s in m.signals if s.is_mux]
    if len(muxes) > 1:
        raise DbcError("%d: message %s has more than one multiplexer" % (muxes[1].line, m.name))
    m.mux = muxes[0] if muxes else None
    for s in m.signals:
        if s.name in names:
            raise DbcError("%d: duplicate signal %s in %s" % (s.line, s.name, m.name))
        names.add(s.name)
        if s.mux_val is not None and m.mux is None:
            raise DbcError("%d: signal %s.%s is multiplexed (m%d) but %s has no multiplexer" %
                           (s.line, m.name, s.name, s.mux_val, m.name))
        if s.length < 1:
            raise DbcError("%d: signal %s.%s has length 0" % (s.line, m.name, s.name))
        if s.start + s.length > 64:
            raise DbcError("%d: signal %s.%s (bits %d..%d) extends beyond the 64 payload bits" %
                           (s.line, m.name, s.name, s.start, s.start + s.length - 1))
        if s.length > 32:
            raise DbcError("%d: signal %s.%s is %d bits; at most 32 are supported" %
                           (s.line, m.name, s.name, s.length))
        for r in s.receivers:
            if r != "Vector__XXX" and r not in db["nodes"]:
                raise DbcError("%d: signal %s.%s receiver %s is not a node of BU_" %
                               (s.line, m.name, s.name, r))
        for txt in (s.factor_txt, s.offset_txt, s.min_txt, s.max_txt):
            if not C_DOUBLE.match(txt.lstrip("+")):
                raise DbcError("%d: number %s of %s.%s is not a plain decimal" %
                               (s.line, txt, m.name, s.name))
            # the exact arithmetic below would build a huge integer for 1e999999999
            if not math.isfinite(float(txt)) or len(txt) > 64:
                raise DbcError("%d: number %s of %s.%s is beyond a double's range (or longer "
                               "than 64 characters)" % (s.line, txt, m.name, s.name))
        s.factor = Fraction(s.factor_txt)
        s.offset = Fraction(s.offset_txt)
        if s.factor <= 0:
            raise DbcError("%d: signal %s.%s factor must be > 0" % (s.line, m.name, s.name))
        lo, hi = Fraction(s.min_txt), Fraction(s.max_txt)
        if lo > hi:
            raise DbcError("%d: signal %s.%s has min > max" % (s.line, m.name, s.name))
        if s.signed:
            s.type_lo, s.type_hi = -(1 << (s.length - 1)), (1 << (s.length - 1)) - 1
        else:
            s.type_lo, s.type_hi = 0, (1 << s.length) - 1
        s.raw_lo = max(s.type_lo, math.ceil((lo - s.offset) / s.factor))
        s.raw_hi = min(s.type_hi, math.floor((hi - s.offset) / s.factor))
        if s.raw_lo > s.raw_hi:
            raise DbcError("%d: signal %s.%s: no raw value lies in [%s|%s]" %
                           (s.line, m.name, s.name, s.min_txt, s.max_txt))
        if (lo != s.offset + s.factor * s.raw_lo) or (hi != s.offset + s.factor * s.raw_hi):
            raise DbcError("%d: signal %s.%s: [%s|%s] is not on the raw grid (%s, %s) "
                           "or exceeds the %d-bit raw range" %
                           (s.line, m.name, s.name, s.min_txt, s.max_txt,
                            s.offset + s.factor * s.raw_lo, s.offset + s.factor * s.raw_hi,
                            s.length))
        if not (s.raw_lo <= s.start_value <= s.raw_hi):
            raise DbcError("%d: signal %s.%s GenSigStartValue %d outside raw range %d..%d" %
                           (s.line, m.name, s.name, s.start_value, s.raw_lo, s.raw_hi))
        vals, vnames = set(), set()
        for v, name in s.choices:
            # one name per value and one value per name (the name makes a macro)
            if v in vals or name in vnames:
                raise DbcError("%d: VAL_ of %s.%s: %s given twice" %
                               (s.val_line, m.name, s.name,
                                "value %d" % v if v in vals else "name %s" % name))
            vals.add(v)
            vnames.add(name)
            if not (s.type_lo <= v <= s.type_hi):
                raise DbcError("%d: VAL_ %d of %s.%s does not fit the signal" %
                               (s.val_line, v, m.name, s.name))
            if not re.match("^[A-Z][A-Z0-9_]*$", name):
                raise DbcError("%d: VAL_ name %r of %s.%s: use UPPER_CASE identifiers" %
                               (s.val_line, name, m.name, s.name))
        bits = 32 if s.length > 16 else 16 if s.length > 8 else 8
        s.ctype = ("int%d_t" if s.signed else "uint%d_t") % bits
        s.utype = "uint%d_t" % bits
    if m.mux is not None:
        if m.mux.signed or m.mux.factor != 1 or m.mux.offset != 0:
            raise DbcError("%d: multiplexer %s.%s must be unsigned with factor 1, offset 0" %
                           (m.mux.line, m.name, m.mux.name))
        for s in m.signals:
            if s.mux_val is not None and not (m.mux.raw_lo <= s.mux_val <= m.mux.raw_hi):
                raise DbcError("%d: signal %s.%s: multiplexer value %d outside %s's range" %
                               (s.line, m.name, s.name, s.mux_val, m.mux.name))
    # overlap: non-multiplexed signals against all, multiplexed against same value
    owner = {}
    for s in m.signals:
        for b in range(s.start, s.start + s.length):
            for other in owner.get(b, []):
                if s.mux_val is None or other.mux_val is None or s.mux_val == other.mux_val:
                    raise DbcError("%d: signal %s.%s overlaps %s at bit %d" %
                                   (s.line, m.name, s.name, other.name, b))
            owner.setdefault(b, []).append(s)
    # protection fields at their fixed places
    for pname, pstart, plen in (ALIVE, CRC):
        s = next((x for x in m.signals if x.name == pname), None)
        if s is None:
            if pname == ALIVE[0]:
                raise DbcError("%d: message %s has no %s signal" % (m.line, m.name, pname))
            continue
        if (s.start, s.length, s.signed, s.factor, s.offset, s.mux_val, s.is_mux) != \
                (pstart, plen, False, 1, 0, None, False):
            raise DbcError("%d: %s.%s must be %d|%d@1+ (1,0), not multiplexed" %
                           (s.line, m.name, pname, pstart, plen))
    for a in MSG_MS_ATTRS:
        v = m.attrs.get(a)
        if v is not None and not (0 <= v <= 0xFFFF):
            raise DbcError("%d: message %s %s %d outside 0..65535 ms" %
                           (m.attr_lines[a], m.name, a, v))
    m.has_crc = any(s.name == CRC[0] for s in m.signals)
    m.cycle = m.attrs["GenMsgCycleTime"]
    m.delay = m.attrs.get("GenMsgStartDelayTime", db["attr_defs"].get(
        "GenMsgStartDelayTime", {}).get("default") or 0)
    m.timeout = m.attrs.get("PsTimeoutTime", db["attr_defs"].get(
        "PsTimeoutTime", {}).get("default") or 0)
    m.snake = snake(m.name)
    m.upper = m.snake.upper()
    for s in m.signals:
        s.snake = snake(s.name)
        s.upper = s.snake.upper()
    m.receivers = sorted({r for s in m.signals for r in s.receivers if r != "Vector__XXX"},
                         key=db["nodes"].index)


# ----------------------------------------------------------------------------- C output

def c_string(txt):
    # ? escaped too: a ??/ or ??' would be a trigraph under -std=c99
    return '"' + txt.replace("\\", "\\\\").replace('"', '\\"').replace("?", "\\?") + '"'


def c_double(txt):
    t = txt.lstrip("+")
    if re.match(r"^-?\d+$", t):
        return t + ".0"
    if t.startswith("."):
        t = "0" + t
    if t.startswith("-."):
        t = "-0" + t[1:]
    return t


def c_int(v, ctype):
    if ctype.startswith("u"):
        return "%du" % v if v <= 0xFFFF else "%dUL" % v
    if v == -(1 << 31):
        return "(-2147483647L - 1)"
    return "%d" % v if -32768 <= v <= 32767 else "%dL" % v


def c_comment(txt):
    """DBC text to go inside a C comment: a */ would end the comment early
    (the rest compiled as code), a /* trips -Wcomment."""
    return txt.replace("*/", "* /").replace("/*", "/ *")


def wrap_comment(txt, indent, width=78):
    words = c_comment(txt).split()
    out, line = [], ""
    for w in words:
        if len(indent) + len(line) + len(w) + 1 > width and line:
            out.append(indent + line)
            line = w
        else:
            line = (line + " " + w) if line else w
    if line:
        out.append(indent + line)
    return out


def phys_signals(m):
    return [s for s in m.signals if s.name not in (ALIVE[0], CRC[0])]


def fmt_phys(v):
    """Exact decimal text of a Fraction with a finite decimal expansion."""
    if v.denominator == 1:
        return str(v.numerator)
    d = v.denominator
    k = 0
    while d % 2 == 0 or d % 5 == 0:
        if d % 2 == 0:
            d //= 2
        else:
            d //= 5
        k += 1
    if d != 1:
        return repr(float(v))
    s = str(abs(v.numerator) * 10 ** k // v.denominator)
    s = s.rjust(k + 1, "0")
    s = s[:-k] + "." + s[-k:]
    s = s.rstrip("0").rstrip(".")
    return ("-" if v < 0 else "") + s


def gen_header(db, msgs, dbc_name):
    P, M = PREFIX, MPREFIX
    o = []
    w = o.append
    w("/*")
    w(" * pedalsim/can_db.h - the CAN message set of pedalsim: codec generated from")
    w(" * %s by hil/tools/dbcgen.py, do not edit." % c_comment(dbc_name))
    w(" *")
    w(" * Per message (cantools' conventions, with saturating encoders):")
    w(" *   struct <msg>_t          raw values as on the wire (fixed-width integers);")
    w(" *   struct <msg>_phys       physical values in the DBC's units (double),")
    w(" *                           without AliveCounter and Crc;")
    w(" *   <msg>_pack(dst, src, size)   raw -> 8 payload bytes; size >= 8; returns 8")
    w(" *                           or PS_ERR_ARG / PS_ERR_LENGTH;")
    w(" *   <msg>_unpack(dst, src, size) 8 payload bytes -> raw, sign-extended;")
    w(" *                           size must be exactly 8; PS_OK / PS_ERR_ARG /")
    w(" *                           PS_ERR_LENGTH; for a multiplexed message only the")
    w(" *                           signals of the received multiplexer value are set,")
    w(" *                           the others are 0;")
    w(" *   <msg>_init(raw)         every signal at its GenSigStartValue;")
    w(" *   <msg>_encode(raw, phys) physical -> raw, every signal (not AliveCounter or")
    w(" *                           Crc); returns the OR of the signals' PS_CAN_ENC_* flags;")
    w(" *   <msg>_decode(phys, raw) raw -> physical;")
    w(" *   <msg>_is_in_range(raw)  every carried signal within its [min|max];")
    w(" *   <msg>_<sig>_encode(value, &raw)  round to nearest (halfway away from zero),")
    w(" *                           saturate to the DBC's [min|max] (never wrap); returns 0,")
    w(" *                           PS_CAN_ENC_SATURATED (clamped to the nearest limit) or")
    w(" *                           PS_CAN_ENC_NONFINITE (NaN: raw = GenSigStartValue);")
    w(" *   <msg>_<sig>_decode(raw)  raw * factor + offset;")
    w(" *   <msg>_<sig>_is_in_range(raw).")
    w(" * Pointers: pack, unpack and the generic ps_can_db_* functions check theirs")
    w(" * (PS_ERR_ARG); the per-message and per-signal init, encode and decode")
    w(" * functions take pointers that must not be NULL (not checked, as in")
    w(" * cantools' generated code: they return flags, not an error code).")
    w(" * Macros: PS_CAN_<MSG>_OFFSET (identifier - base), _FRAME_ID (at the default")
    w(" * base), _LENGTH, _CYCLE_TIME_MS, _START_DELAY_MS (GenMsgStartDelayTime),")
    w(" * _TIMEOUT_MS (PsTimeoutTime), PS_CAN_MSG_<MSG> (index in ps_can_msg_table)")
    w(" * and PS_CAN_<MSG>_<SIG>_<NAME>_CHOICE for every VAL_ entry.")
    w(" * Generic access by index: ps_can_msg_table, ps_can_db_encode/_decode.")
    w(" *")
    w(" * Freestanding; no state; uses ps_round from pedalsim/math.h.")
    w(" *")
    w(" * The database (its general comment):")
    for line in wrap_comment(db["comment"], " *   "):
        w(line)
    w(" */")
    w("#ifndef PEDALSIM_CAN_DB_H")
    w("#define PEDALSIM_CAN_DB_H")
    w("")
    w("#include <stdbool.h>")
    w("#include <stddef.h>")
    w("#include <stdint.h>")
    w("")
    w("/* Encoder result flags (non-negative; OR-ed over a message). */")
    w("#define %s_ENC_SATURATED 1" % M)
    w("#define %s_ENC_NONFINITE 2" % M)
    w("")
    w("#define %s_DEFAULT_BASE_ID 0x%03Xu /* identifiers of the DBC */" % (M, DEFAULT_BASE))
    maxoff = max(m.id for m in msgs) - DEFAULT_BASE
    w("#define %s_MAX_OFFSET 0x%03Xu /* largest identifier - base */" % (M, maxoff))
    w("#define %s_N_MSG %du" % (M, len(msgs)))
    w("#define %s_BITRATE %du /* bit/s the cycle times are laid out for */" %
      (M, bitrate(db)))
    w("")
    w("/* Nodes (BU_), as bits. */")
    for i, n in enumerate(db["nodes"]):
        w("#define %s_NODE_%s (1u << %d)" % (M, n.upper(), i))
    w("")
    w("/* Messages: index in ps_can_msg_table (ascending identifier). */")
    for i, m in enumerate(msgs):
        w("#define %s_MSG_%s %du" % (M, m.upper, i))
    w("")
    w("/* Message masks (bit = index): sent by / received by each node. */")
    for n in db["nodes"]:
        tx = sum(1 << i for i, m in enumerate(msgs) if m.sender == n)
        rx = sum(1 << i for i, m in enumerate(msgs) if n in m.receivers)
        w("#define %s_TX_MASK_%s 0x%05Xu" % (M, n.upper(), tx))
        w("#define %s_RX_MASK_%s 0x%05Xu" % (M, n.upper(), rx))
    w("")
    w("/* Message flags of ps_can_msg_info.flags. */")
    w("#define %s_MSG_F_CRC 1u /* carries Crc in byte 7 */" % M)
    w("#define %s_MSG_F_MUX 2u /* multiplexed */" % M)
    w("")
    w("typedef struct {")
    w("    const char *name;  /* DBC name */")
    w("    const char *unit;  /* \"\" when none */")
    w("    uint8_t start;     /* Intel start bit (LSB) */")
    w("    uint8_t length;    /* bits, 1..32 */")
    w("    bool is_signed;")
    w("    int16_t mux;       /* multiplexer value carrying it; -1 = always, -2 = the multiplexer */")
    w("    double factor, offset, min, max;")
    w("    int64_t raw_min, raw_max, start_value;")
    w("} ps_can_signal_info;")
    w("")
    w("typedef struct {")
    w("    const char *name;      /* DBC name */")
    w("    uint16_t offset;       /* identifier - base */")
    w("    uint8_t length;        /* DLC */")
    w("    uint8_t flags;         /* PS_CAN_MSG_F_* */")
    w("    uint16_t cycle_ms;     /* GenMsgCycleTime */")
    w("    uint16_t start_delay_ms; /* GenMsgStartDelayTime */")
    w("    uint16_t timeout_ms;   /* PsTimeoutTime, 0 = none */")
    w("    uint8_t sender;        /* PS_CAN_NODE_* */")
    w("    uint8_t receivers;     /* PS_CAN_NODE_* bits */")
    w("    uint8_t n_signals;")
    w("    const ps_can_signal_info *signals;")
    w("} ps_can_msg_info;")
    w("")
    w("extern const ps_can_msg_info ps_can_msg_table[%s_N_MSG];" % M)
    w("")
    for i, m in enumerate(msgs):
        n = "%s_%s" % (P, m.snake)
        N = "%s_%s" % (M, m.upper)
        head = "/* ---- %s (0x%03X, %s -> %s, %d ms) " % (m.name, m.id, m.sender,
                                                         ",".join(m.receivers) or "-", m.cycle)
        w(head + "-" * max(0, 78 - len(head)))
        for line in wrap_comment(m.comment, " * "):
            w(line)
        w(" */")
        w("#define %s_OFFSET 0x%03Xu" % (N, m.id - DEFAULT_BASE))
        w("#define %s_FRAME_ID 0x%03Xu" % (N, m.id))
        w("#define %s_LENGTH %du" % (N, m.dlc))
        w("#define %s_CYCLE_TIME_MS %du" % (N, m.cycle))
        w("#define %s_START_DELAY_MS %du" % (N, m.delay))
        w("#define %s_TIMEOUT_MS %du" % (N, m.timeout))
        for s in m.signals:
            for v, cname in s.choices:
                w("#define %s_%s_%s_CHOICE %s" % (N, s.upper, cname, c_int(v, s.ctype)))
        w("")
        w("typedef struct {")
        for s in m.signals:
            mx = " (multiplexer)" if s.is_mux else (" (m%d)" % s.mux_val if s.mux_val is not None else "")
            w("    %s %s; /* %d|%d@1%s (%s,%s) [%s|%s] \"%s\"%s */" %
              (s.ctype, s.snake, s.start, s.length, "-" if s.signed else "+", s.factor_txt,
               s.offset_txt, s.min_txt, s.max_txt, c_comment(s.unit), mx))
        w("} %s_t;" % n)
        w("")
        w("typedef struct {")
        for s in phys_signals(m):
            if s.comment:
                lines = wrap_comment(s.comment, "     * ")
                if len(lines) == 1 and len(lines[0]) + 3 <= 78:
                    w("    /*" + lines[0][6:] + " */")
                else:
                    w("    /*")
                    for line in lines:
                        w(line)
                    w("     */")
            w("    double %s; /* %s, [%s|%s]%s */" %
              (s.snake, c_comment(s.unit) or "no unit", s.min_txt, s.max_txt,
               "" if s.mux_val is None else ", multiplexer value %d" % s.mux_val))
        w("} %s_phys;" % n)
        w("")
        w("int %s_pack(uint8_t *dst, const %s_t *src, size_t size);" % (n, n))
        w("int %s_unpack(%s_t *dst, const uint8_t *src, size_t size);" % (n, n))
        w("void %s_init(%s_t *msg);" % (n, n))
        w("int %s_encode(%s_t *raw, const %s_phys *phys);" % (n, n, n))
        w("void %s_decode(%s_phys *phys, const %s_t *raw);" % (n, n, n))
        w("bool %s_is_in_range(const %s_t *raw);" % (n, n))
        for s in m.signals:
            w("int %s_%s_encode(double value, %s *raw);" % (n, s.snake, s.ctype))
            w("double %s_%s_decode(%s raw);" % (n, s.snake, s.ctype))
            w("bool %s_%s_is_in_range(%s raw);" % (n, s.snake, s.ctype))
        w("")
    w("/* Physical values of any message (the member named after the message). */")
    w("typedef union {")
    for m in msgs:
        w("    %s_%s_phys %s;" % (P, m.snake, m.snake))
    w("} ps_can_db_phys;")
    w("")
    w("/* Encodes message index msg from phys into dst[0..7] (AliveCounter and Crc")
    w(" * 0). Returns the PS_CAN_ENC_* flags (>= 0), or PS_ERR_ARG (NULL, bad index)")
    w(" * / PS_ERR_LENGTH (size < 8). */")
    w("int ps_can_db_encode(size_t msg, const ps_can_db_phys *phys, uint8_t *dst, size_t size);")
    w("")
    w("/* Decodes src[0..size-1] as message index msg into phys (the member of that")
    w(" * message; the union is zeroed first). Returns PS_OK, PS_ERR_ARG (NULL, bad")
    w(" * index), PS_ERR_LENGTH (size != 8) or PS_ERR_RANGE (decoded, but a carried")
    w(" * signal is outside its [min|max]).")
    w(" */")
    w("int ps_can_db_decode(size_t msg, const uint8_t *src, size_t size, ps_can_db_phys *phys);")
    w("")
    w("/* The physical value of signal sig (index in ps_can_msg_table[msg].signals)")
    w(" * inside phys, for tools that address signals by table; NULL for")
    w(" * AliveCounter, Crc or a bad index. */")
    w("double *ps_can_db_phys_signal(ps_can_db_phys *phys, size_t msg, size_t sig);")
    w("")
    w("#endif /* PEDALSIM_CAN_DB_H */")
    return "\n".join(o) + "\n"


def emit_grouped(w, m, sigs, stmt_of, indent="    "):
    """Emits stmt_of(s) lines for sigs: plain signals first (the multiplexer
    among them), then one block per multiplexer value."""
    for s in sigs:
        if s.mux_val is None:
            for line in stmt_of(s):
                w(indent + line)
    values = sorted({s.mux_val for s in sigs if s.mux_val is not None})
    for v in values:
        w(indent + "if (%s == %du) {" % (stmt_of.mux_expr, v))
        for s in sigs:
            if s.mux_val == v:
                for line in stmt_of(s):
                    w(indent + "    " + line)
        w(indent + "}")


def gen_source(db, msgs, dbc_name):
    P, M = PREFIX, MPREFIX
    o = []
    w = o.append
    w("/* can_db.c - the CAN codec: generated from %s by hil/tools/dbcgen.py," % c_comment(dbc_name))
    w(" * do not edit. See pedalsim/can_db.h. */")
    w('#include "pedalsim/can_db.h"')
    w("")
    w('#include "pedalsim/error.h"')
    w('#include "pedalsim/math.h"')
    w("")
    w("/* Payload bytes <-> one little-endian 64-bit word (Intel signals). */")
    w("static uint64_t load_le64(const uint8_t *src)")
    w("{")
    w("    uint64_t v = 0;")
    w("    unsigned i;")
    w("    for (i = 8u; i > 0u; i--) {")
    w("        v = (v << 8) | (uint64_t)src[i - 1u];")
    w("    }")
    w("    return v;")
    w("}")
    w("")
    w("static void store_le64(uint8_t *dst, uint64_t v)")
    w("{")
    w("    unsigned i;")
    w("    for (i = 0u; i < 8u; i++) {")
    w("        dst[i] = (uint8_t)((v >> (8u * i)) & 0xFFu);")
    w("    }")
    w("}")
    w("")
    w("/* Round to nearest and clamp to [lo, hi] in the raw domain. *raw gets the")
    w(" * result; the return value is the PS_CAN_ENC_* flag. NaN gives start. */")
    w("static int encode_raw(double scaled, double lo, double hi, double start, double *raw)")
    w("{")
    w("    double r = ps_round(scaled);")
    w("    if (r >= lo) {")
    w("        if (r <= hi) {")
    w("            *raw = r;")
    w("            return 0;")
    w("        }")
    w("        *raw = hi;")
    w("        return %s_ENC_SATURATED;" % M)
    w("    }")
    w("    if (r < lo) {")
    w("        *raw = lo;")
    w("        return %s_ENC_SATURATED;" % M)
    w("    }")
    w("    *raw = start; /* NaN */")
    w("    return %s_ENC_NONFINITE;" % M)
    w("}")
    w("")
    for m in msgs:
        n = "%s_%s" % (P, m.snake)
        N = "%s_%s" % (M, m.upper)
        w("/* ---- %s */" % m.name)
        w("")
        # signal functions
        for s in m.signals:
            fn = "%s_%s" % (n, s.snake)
            scaled = "value"
            if s.offset != 0:
                scaled = "(%s - (%s))" % (scaled, c_double(s.offset_txt))
            if s.factor != 1:
                scaled = "%s / %s" % (scaled, c_double(s.factor_txt))
            w("int %s_encode(double value, %s *raw)" % (fn, s.ctype))
            w("{")
            w("    double r;")
            w("    int flags = encode_raw(%s, %s.0, %s.0, %s.0, &r);" %
              (scaled, s.raw_lo, s.raw_hi, s.start_value))
            w("    *raw = (%s)r;" % s.ctype)
            w("    return flags;")
            w("}")
            w("")
            w("double %s_decode(%s raw)" % (fn, s.ctype))
            w("{")
            expr = "(double)raw"
            if s.factor != 1:
                expr = "%s * %s" % (expr, c_double(s.factor_txt))
            if s.offset != 0:
                expr = "%s + (%s)" % (expr, c_double(s.offset_txt))
            w("    return %s;" % expr)
            w("}")
            w("")
            w("bool %s_is_in_range(%s raw)" % (fn, s.ctype))
            w("{")
            conds = []
            # comparisons the raw type already guarantees are left out
            cbits = int(re.search(r"\d+", s.ctype).group(0))
            ct_lo = -(1 << (cbits - 1)) if s.signed else 0
            ct_hi = (1 << (cbits - 1)) - 1 if s.signed else (1 << cbits) - 1
            if s.raw_lo > ct_lo:
                conds.append("raw >= %s" % c_int(s.raw_lo, s.ctype))
            if s.raw_hi < ct_hi:
                conds.append("raw <= %s" % c_int(s.raw_hi, s.ctype))
            if conds:
                w("    return %s;" % " && ".join(conds))
            else:
                w("    (void)raw;")
                w("    return true;")
            w("}")
            w("")
        # pack
        w("int %s_pack(uint8_t *dst, const %s_t *src, size_t size)" % (n, n))
        w("{")
        w("    uint64_t v = 0;")
        w("    if (dst == NULL || src == NULL) {")
        w("        return PS_ERR_ARG;")
        w("    }")
        w("    if (size < %s_LENGTH) {" % N)
        w("        return PS_ERR_LENGTH;")
        w("    }")
        def pack_stmt(s):
            mask = "0x%XULL" % ((1 << s.length) - 1)
            val = "(uint64_t)(%s)src->%s" % (s.utype, s.snake) if s.signed else \
                "(uint64_t)src->%s" % s.snake
            return ["v |= (%s & %s) << %du;" % (val, mask, s.start)]
        if m.mux is not None:
            pack_stmt.mux_expr = "src->" + m.mux.snake
        emit_grouped(w, m, m.signals, pack_stmt)
        w("    store_le64(dst, v);")
        w("    return (int)%s_LENGTH;" % N)
        w("}")
        w("")
        # unpack
        w("int %s_unpack(%s_t *dst, const uint8_t *src, size_t size)" % (n, n))
        w("{")
        w("    uint64_t v;")
        w("    if (dst == NULL || src == NULL) {")
        w("        return PS_ERR_ARG;")
        w("    }")
        w("    if (size != %s_LENGTH) {" % N)
        w("        return PS_ERR_LENGTH;")
        w("    }")
        w("    v = load_le64(src);")
        for s in m.signals:
            if s.mux_val is not None:
                w("    dst->%s = 0;" % s.snake)

        def unpack_stmt(s):
            mask = "0x%XULL" % ((1 << s.length) - 1)
            get = "(v >> %du) & %s" % (s.start, mask)
            if not s.signed:
                return ["dst->%s = (%s)(%s);" % (s.snake, s.ctype, get)]
            return ["{",
                    "    int64_t x = (int64_t)(%s);" % get,
                    "    if (x >= (int64_t)1 << %du) {" % (s.length - 1),
                    "        x -= (int64_t)1 << %du; /* sign extension */" % s.length,
                    "    }",
                    "    dst->%s = (%s)x;" % (s.snake, s.ctype),
                    "}"]
        if m.mux is not None:
            unpack_stmt.mux_expr = "dst->" + m.mux.snake
        emit_grouped(w, m, m.signals, unpack_stmt)
        w("    return PS_OK;")
        w("}")
        w("")
        # init
        w("void %s_init(%s_t *msg)" % (n, n))
        w("{")
        for s in m.signals:
            w("    msg->%s = %s;" % (s.snake, c_int(s.start_value, s.ctype)))
        w("}")
        w("")
        # encode (phys -> raw)
        w("int %s_encode(%s_t *raw, const %s_phys *phys)" % (n, n, n))
        w("{")
        w("    int flags = 0;")
        for s in m.signals:
            if s.name in (ALIVE[0], CRC[0]):
                continue
            if s.mux_val is not None:
                w("    raw->%s = 0;" % s.snake)
        def enc_stmt(s):
            return ["flags |= %s_%s_encode(phys->%s, &raw->%s);" % (n, s.snake, s.snake, s.snake)]
        if m.mux is not None:
            enc_stmt.mux_expr = "raw->" + m.mux.snake
        emit_grouped(w, m, phys_signals(m), enc_stmt)
        w("    return flags;")
        w("}")
        w("")
        # decode
        w("void %s_decode(%s_phys *phys, const %s_t *raw)" % (n, n, n))
        w("{")
        for s in phys_signals(m):
            if s.mux_val is not None:
                w("    phys->%s = 0.0;" % s.snake)

        def dec_stmt(s):
            return ["phys->%s = %s_%s_decode(raw->%s);" % (s.snake, n, s.snake, s.snake)]
        if m.mux is not None:
            dec_stmt.mux_expr = "raw->" + m.mux.snake
        emit_grouped(w, m, phys_signals(m), dec_stmt)
        w("}")
        w("")
        # is_in_range
        w("bool %s_is_in_range(const %s_t *raw)" % (n, n))
        w("{")
        w("    bool ok = true;")

        def rng_stmt(s):
            return ["ok = ok && %s_%s_is_in_range(raw->%s);" % (n, s.snake, s.snake)]
        if m.mux is not None:
            rng_stmt.mux_expr = "raw->" + m.mux.snake
        emit_grouped(w, m, m.signals, rng_stmt)
        w("    return ok;")
        w("}")
        w("")
    # signal and message tables
    for m in msgs:
        w("static const ps_can_signal_info sig_%s[%d] = {" % (m.snake, len(m.signals)))
        for s in m.signals:
            mux = -2 if s.is_mux else (s.mux_val if s.mux_val is not None else -1)
            w("    {%s, %s, %du, %du, %s, %d, %s, %s, %s, %s, %d, %d, %d}," %
              (c_string(s.name), c_string(s.unit), s.start, s.length,
               "true" if s.signed else "false", mux, c_double(s.factor_txt),
               c_double(s.offset_txt), c_double(s.min_txt), c_double(s.max_txt),
               s.raw_lo, s.raw_hi, s.start_value))
        w("};")
        w("")
    w("const ps_can_msg_info ps_can_msg_table[%s_N_MSG] = {" % M)
    for m in msgs:
        flags = []
        if m.has_crc:
            flags.append("%s_MSG_F_CRC" % M)
        if m.mux is not None:
            flags.append("%s_MSG_F_MUX" % M)
        recv = " | ".join("%s_NODE_%s" % (M, r.upper()) for r in m.receivers) or "0u"
        w("    {%s, 0x%03Xu, %du, %s, %du, %du, %du, %s_NODE_%s, %s, %du, sig_%s}," %
          (c_string(m.name), m.id - DEFAULT_BASE, m.dlc, " | ".join(flags) or "0u",
           m.cycle, m.delay, m.timeout, M, m.sender.upper(), recv, len(m.signals), m.snake))
    w("};")
    w("")
    # generic dispatch
    w("int ps_can_db_encode(size_t msg, const ps_can_db_phys *phys, uint8_t *dst, size_t size)")
    w("{")
    w("    int flags;")
    w("    int rc;")
    w("    if (phys == NULL || dst == NULL) {")
    w("        return PS_ERR_ARG;")
    w("    }")
    w("    if (size < 8u) {")
    w("        return PS_ERR_LENGTH;")
    w("    }")
    w("    switch (msg) {")
    for m in msgs:
        n = "%s_%s" % (P, m.snake)
        w("    case %s_MSG_%s: {" % (M, m.upper))
        w("        %s_t raw;" % n)
        w("        %s_init(&raw);" % n)
        w("        raw.alive_counter = 0u;")
        if m.has_crc:
            w("        raw.crc = 0u;")
        w("        flags = %s_encode(&raw, &phys->%s);" % (n, m.snake))
        w("        rc = %s_pack(dst, &raw, size);" % n)
        w("        break;")
        w("    }")
    w("    default:")
    w("        return PS_ERR_ARG;")
    w("    }")
    w("    return rc < 0 ? rc : flags;")
    w("}")
    w("")
    w("int ps_can_db_decode(size_t msg, const uint8_t *src, size_t size, ps_can_db_phys *phys)")
    w("{")
    w("    int rc;")
    w("    bool in_range;")
    w("    if (phys == NULL || src == NULL || msg >= %s_N_MSG) {" % M)
    w("        return PS_ERR_ARG;")
    w("    }")
    w("    {")
    w("        static const ps_can_db_phys zero;")
    w("        *phys = zero;")
    w("    }")
    w("    switch (msg) {")
    for m in msgs:
        n = "%s_%s" % (P, m.snake)
        w("    case %s_MSG_%s: {" % (M, m.upper))
        w("        %s_t raw;" % n)
        w("        rc = %s_unpack(&raw, src, size);" % n)
        w("        if (rc != PS_OK) {")
        w("            return rc;")
        w("        }")
        w("        %s_decode(&phys->%s, &raw);" % (n, m.snake))
        w("        in_range = %s_is_in_range(&raw);" % n)
        w("        break;")
        w("    }")
    w("    default:")
    w("        return PS_ERR_ARG;")
    w("    }")
    w("    return in_range ? PS_OK : PS_ERR_RANGE;")
    w("}")
    w("")
    w("double *ps_can_db_phys_signal(ps_can_db_phys *phys, size_t msg, size_t sig)")
    w("{")
    w("    if (phys == NULL) {")
    w("        return NULL;")
    w("    }")
    w("    switch (msg) {")
    for m in msgs:
        w("    case %s_MSG_%s:" % (M, m.upper))
        w("        switch (sig) {")
        for k, s in enumerate(m.signals):
            if s.name in (ALIVE[0], CRC[0]):
                continue
            w("        case %d: return &phys->%s.%s;" % (k, m.snake, s.snake))
        w("        default: return NULL;")
        w("        }")
    w("    default:")
    w("        return NULL;")
    w("    }")
    w("}")
    return "\n".join(o) + "\n"


def bitrate(db):
    """The DBC's Baudrate attribute (bit/s), BITRATE when it has none."""
    return db["attrs"].get("Baudrate", BITRATE)


def busload(db, msgs):
    rate = bitrate(db)
    rows = []
    tot_fps = Fraction(0)
    for m in msgs:
        fps = Fraction(1000, m.cycle)
        tot_fps += fps
        rows.append((m, fps))
    lines = ["%-14s %5s %6s %8s %10s" % ("message", "id", "cycle", "frames/s", "bit/s worst")]
    per_node = {}
    for m, fps in rows:
        bits = fps * frame_bits_worst(m.dlc)
        per_node[m.sender] = per_node.get(m.sender, 0) + bits
        lines.append("%-14s 0x%03X %4d ms %8.1f %10.0f" % (m.name, m.id, m.cycle, float(fps),
                                                         float(bits)))
    total = sum(per_node.values())
    nominal = sum(fps * frame_bits_nominal(m.dlc) for m, fps in rows)
    for n, b in per_node.items():
        lines.append("node %-9s %10.0f bit/s = %5.2f %%" % (n, float(b), float(b) * 100 / rate))
    lines.append("total %.1f frames/s, %.0f bit/s worst = %.2f %% of %d bit/s (nominal %.2f %%)" %
                 (float(tot_fps), float(total), float(total) * 100 / rate, rate,
                  float(nominal) * 100 / rate))
    return "\n".join(lines), float(total) / rate


def load(path):
    db, pending = parse(path)
    msgs = resolve(db, pending)
    msgs.sort(key=lambda m: m.id)
    return db, msgs


def main(argv):
    try:
        if len(argv) == 3 and argv[1] == "--check":
            load(argv[2])
            return 0
        if len(argv) == 3 and argv[1] == "--busload":
            db, msgs = load(argv[2])
            text, load_frac = busload(db, msgs)
            print(text)
            return 0 if load_frac < 0.5 else 1
        if len(argv) == 2 and argv[1] in ("-h", "--help"):
            sys.stdout.write(__doc__)
            return 0
        if len(argv) != 4 or argv[1].startswith("-"):
            sys.stderr.write(__doc__)
            return 2
        dbc, out_h, out_c = argv[1], argv[2], argv[3]
        db, msgs = load(dbc)
        name = "hil/pedalsim.dbc" if dbc.endswith("pedalsim.dbc") else dbc
        h = gen_header(db, msgs, name)
        c = gen_source(db, msgs, name)
    except DbcError as e:
        sys.stderr.write("%s:%s\n" % (argv[-1] if argv[1] == "--check" or argv[1] == "--busload"
                                      else argv[1], e))
        return 2
    # an output that is the DBC (or both outputs one file) would destroy the input;
    # links followed (two links to one file that does not exist yet, too)
    for a, b, what in ((out_h, dbc, "OUT_H is the DBC"), (out_c, dbc, "OUT_C is the DBC"),
                       (out_h, out_c, "OUT_H and OUT_C are one file")):
        if os.path.realpath(a) == os.path.realpath(b) or (
                os.path.exists(a) and os.path.exists(b) and os.path.samefile(a, b)):
            sys.stderr.write("dbcgen: %s (%s): nothing written\n" % (what, a))
            return 2
    # a folder cannot be replaced by the rename below: refused before either
    # output is touched (else OUT_H would be replaced and OUT_C not)
    for path in (out_h, out_c):
        if os.path.isdir(path):
            sys.stderr.write("dbcgen: cannot write %s: Is a directory (nothing changed)\n" % path)
            return 1
    # both written to temporary files next to them first (unique names: a
    # user's file is never clobbered), then renamed: a failed write leaves the
    # previous pair as it was, never a mismatched one. A device or FIFO
    # (/dev/null, /dev/stdout) is written directly once the temporary files
    # are, never replaced by a regular file.
    tmps = []
    current = out_h
    replaced = []
    try:
        reals = [os.path.realpath(p) for p in (out_h, out_c)]  # a link stays a link
        direct = [os.path.exists(p) and not os.path.isfile(p) for p in (out_h, out_c)]
        for path, real, text, d in zip((out_h, out_c), reals, (h, c), direct):
            if d:
                continue
            current = path
            old = os.stat(real).st_mode & 0o7777 if os.path.exists(real) else None
            fd, tmp = tempfile.mkstemp(prefix=os.path.basename(real) + ".tmp.",
                                       dir=os.path.dirname(real))
            tmps.append(tmp)
            if old is None:
                umask = os.umask(0)
                os.umask(umask)
                old = 0o666 & ~umask
            os.fchmod(fd, old)  # mkstemp makes it 0600
            with os.fdopen(fd, "w", encoding="ascii", newline="\n") as f:
                f.write(text)
        for path, text, d in zip((out_h, out_c), (h, c), direct):
            if d:
                current = path
                with open(path, "w", encoding="ascii", newline="\n") as f:
                    f.write(text)
        for path, real, tmp in zip([p for p, d in zip((out_h, out_c), direct) if not d],
                                   [r for r, d in zip(reals, direct) if not d], tmps):
            current = path
            os.replace(tmp, real)
            replaced.append(path)
    except OSError as e:
        sys.stderr.write("dbcgen: cannot write %s: %s (%s)\n" %
                         (current, e.strerror, "%s was written" % replaced[0] if replaced
                          else "nothing changed"))
        for tmp in tmps:
            try:
                os.unlink(tmp)
            except OSError:
                pass
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

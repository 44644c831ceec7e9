#!/usr/bin/env python3
"""Payload benchmark analysis: where the bytes of every captured datagram go.

Reads the runs listed in a manifest written by run-payload-bench (one capture per run), decodes
every datagram with tshark's RTPS dissector (PDML output: submessage kinds and boundaries, SEDP
parameters), attributes every byte to a traffic class (a user topic of mapcomm, or discovery /
builtin traffic) and a part (IP/UDP header, RTPS header, one column per submessage kind, and
inside DATA the fixed header, the serialized CDR payload and the alignment padding), joins the
abstraction samples with the programs' own records (steps.csv, sensor_steps.csv), and writes:

  payload.csv            one row per profile / framework / traffic class / kind / template
  runs/<profile>/<fw>/datagrams.csv   one row per captured datagram with its parts
  runs/<profile>/<fw>/steps_wire.csv  per abstraction step: paper bits, CDR bytes, wire bytes
  report.md              the tables (per-message breakdown, AS/FI ratios, before/after, checks)
  bits_per_step.png, abstraction_bytes.png (unless --no-plots; needs python3-matplotlib)

Python standard library only (matplotlib only for the plots). Exit status 1 if a check fails.
"""
import argparse
import csv
import datetime
import json
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET
from collections import OrderedDict, defaultdict

TOPICS = {"mapcomm_abstraction": "abstraction", "mapcomm_plan": "plan", "mapcomm_hello": "hello"}
USER_CLASSES = ("abstraction", "plan", "hello")

SM_DATA, SM_DATA_FRAG, SM_HEARTBEAT, SM_ACKNACK, SM_GAP = 0x15, 0x16, 0x07, 0x06, 0x08
SM_INFO_TS, SM_INFO_DST, SM_NACK_FRAG, SM_HB_FRAG = 0x09, 0x0E, 0x12, 0x13
SM_NAMES = {0x01: "PAD", 0x06: "ACKNACK", 0x07: "HEARTBEAT", 0x08: "GAP", 0x09: "INFO_TS", 0x0C: "INFO_SRC",
            0x0D: "INFO_REPLY_IP4", 0x0E: "INFO_DST", 0x0F: "INFO_REPLY", 0x12: "NACK_FRAG",
            0x13: "HEARTBEAT_FRAG", 0x15: "DATA", 0x16: "DATA_FRAG"}
WRITER_SIDE = (SM_DATA, SM_DATA_FRAG, SM_HEARTBEAT, SM_GAP, SM_HB_FRAG)  # submessages of a writer
READER_SIDE = (SM_ACKNACK, SM_NACK_FRAG)                                # submessages of a reader

# The byte breakdown. Every datagram's IP total length is the sum of these.
PARTS = ["ip_udp", "rtps_header", "info_dst", "info_ts", "data_header", "serialized_payload", "cdr_padding",
         "data_frag_header", "data_frag_payload", "heartbeat", "acknack", "gap", "vendor", "other_submessages",
         "undecoded"]
PART_TITLES = {"ip_udp": "IP/UDP", "rtps_header": "RTPS header", "info_dst": "INFO_DST", "info_ts": "INFO_TS",
               "data_header": "DATA header", "serialized_payload": "serialized payload", "cdr_padding": "CDR padding",
               "data_frag_header": "DATA_FRAG header", "data_frag_payload": "DATA_FRAG payload",
               "heartbeat": "HEARTBEAT", "acknack": "ACKNACK", "gap": "GAP", "vendor": "vendor 0x80-0xff",
               "other_submessages": "other submessages", "undecoded": "undecoded"}

# Builtin entity ids (RTPS 2.3 table 9.2 and Fast DDS).
BUILTIN = {
    "000100c2": "spdp", "000100c7": "spdp",
    "000003c2": "sedp", "000003c7": "sedp", "000004c2": "sedp", "000004c7": "sedp",
    "000200c2": "wlp", "000200c7": "wlp",
    "000300c3": "typelookup", "000300c4": "typelookup", "000301c3": "typelookup", "000301c4": "typelookup",
}
SEDP_WRITERS = ("000003c2", "000004c2")


# ---------------------------------------------------------------------------------------------
# Decoding
# ---------------------------------------------------------------------------------------------

def u16(b, o, le):
    return int.from_bytes(b[o:o + 2], "little" if le else "big")


def u32(b, o, le):
    return int.from_bytes(b[o:o + 4], "little" if le else "big")


def align(o, n):
    return (o + n - 1) // n * n


class CdrReader:
    """Walks plain (final) CDR after the 4-byte encapsulation header (Fast CDR 1.x alignment)."""

    def __init__(self, payload):
        if len(payload) < 4:
            raise ValueError("no encapsulation header")
        self.b = payload[4:]
        self.le = payload[1] in (1, 3)  # CDR_LE, PL_CDR_LE
        self.o = 0

    def _take(self, n, al):
        self.o = align(self.o, al)
        if self.o + n > len(self.b):
            raise ValueError("truncated")
        v = self.b[self.o:self.o + n]
        self.o += n
        return v

    def uint(self, n):
        return int.from_bytes(self._take(n, n), "little" if self.le else "big")

    def octets(self):
        return self._take(self.uint(4), 1)

    def seq_u32(self):
        count = self.uint(4)
        return [self.uint(4) for _ in range(count)]

    def string(self):
        return self._take(self.uint(4), 1).rstrip(b"\0").decode("utf-8", "replace")

    def size(self):
        return 4 + self.o  # with the encapsulation header, as serializedSize() counts it


def decode_sample(topic, payload):
    """Returns (cdr_size, info) for a user sample (see idl/mapcomm.idl), or (None, error)."""
    try:
        r = CdrReader(payload)
        if topic == "abstraction":
            step = r.uint(4)
            row, col = r.uint(2), r.uint(2)
            packed = r.octets()
            return r.size(), {"step": step, "sensor": (row, col), "packed_bytes": len(packed)}
        if topic == "plan":
            step = r.uint(4)
            r.uint(2), r.uint(2)
            finished = r.uint(1)
            path_length = r.uint(2)
            moves = r.octets()
            applied = r.seq_u32()
            return r.size(), {"step": step, "finished": finished, "path_length": path_length,
                              "moves_bytes": len(moves), "applied_steps": applied}
        if topic == "hello":
            role = r.string()
            r.string()
            r.uint(8)
            framework = r.string()
            r.uint(4), r.uint(4)
            return r.size(), {"role": role, "framework": framework}
    except ValueError as e:
        return None, str(e)
    return None, "unknown topic"


def run_tshark(tshark, pcap, err_path):
    cmd = [tshark, "-n", "-r", pcap, "-T", "pdml", "-J", "frame ip udp rtps"]
    err = open(err_path, "w")
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=err)
    return proc, err


def field_values(elem, names):
    """First occurrence of each named field below elem: {name: (show, value, pos, size)}."""
    out = {}
    for f in elem.iter("field"):
        n = f.get("name")
        if n in names and n not in out:
            out[n] = (f.get("show"), f.get("value"), f.get("pos"), f.get("size"))
    return out


def parse_packet(pkt):
    """One captured datagram -> dict with its IP/UDP sizes and RTPS submessages (raw bytes)."""
    protos = {p.get("name"): p for p in pkt.findall("proto")}
    d = {"number": None, "time": None, "ip_len": None, "ip_hdr": 20, "udp_len": None, "dport": None,
         "src_prefix": None, "sms": [], "rtps_size": None}
    fr = protos.get("frame")
    if fr is not None:
        fv = field_values(fr, ("frame.number", "frame.time_epoch"))
        d["number"] = int(fv["frame.number"][0])
        d["time"] = float(fv["frame.time_epoch"][0])
    ip = protos.get("ip")
    if ip is not None:
        iv = field_values(ip, ("ip.hdr_len", "ip.len"))
        d["ip_hdr"] = int(iv["ip.hdr_len"][0])
        d["ip_len"] = int(iv["ip.len"][0])
    udp = protos.get("udp")
    if udp is not None:
        uv = field_values(udp, ("udp.length", "udp.dstport", "udp.srcport"))
        d["udp_len"] = int(uv["udp.length"][0])
        d["dport"] = int(uv["udp.dstport"][0])
    rtps = protos.get("rtps")
    if rtps is None:
        return d
    d["rtps_size"] = int(rtps.get("size"))
    for f in rtps:
        if f.tag != "field":
            continue
        name = f.get("name")
        if name == "rtps.guidPrefix.src" and d["src_prefix"] is None:
            d["src_prefix"] = f.get("value")
        elif name == "rtps.sm.id":
            raw = bytes.fromhex(f.get("value") or "")
            sm = {"id": int(f.get("show"), 16), "size": int(f.get("size")), "raw": raw}
            if sm["id"] == SM_DATA:
                sv = field_values(f, ("rtps.param.topicName", "rtps.param.endpoint_guid"))
                if "rtps.param.topicName" in sv:
                    sm["topic_name"] = sv["rtps.param.topicName"][0]
                if "rtps.param.endpoint_guid" in sv:
                    sm["endpoint_guid"] = sv["rtps.param.endpoint_guid"][1]
            d["sms"].append(sm)
    return d


def entity_ids(sm):
    """(readerId, writerId) hex of a submessage that names endpoints, else (None, None)."""
    raw, k = sm["raw"], sm["id"]
    if k in (SM_DATA, SM_DATA_FRAG) and len(raw) >= 16:
        return raw[8:12].hex(), raw[12:16].hex()
    if k in (SM_HEARTBEAT, SM_ACKNACK, SM_GAP, SM_NACK_FRAG, SM_HB_FRAG) and len(raw) >= 12:
        return raw[4:8].hex(), raw[8:12].hex()
    return None, None


def data_layout(sm):
    """DATA / DATA_FRAG: (header bytes incl. inline QoS, payload bytes, flags). None if short."""
    raw, k = sm["raw"], sm["id"]
    if len(raw) < 8:
        return None
    flags = raw[1]
    le = bool(flags & 0x01)
    start = 8 + u16(raw, 6, le)  # octetsToInlineQos counts from the byte after itself
    if flags & 0x02:  # inline QoS: a parameter list up to PID_SENTINEL
        o = start
        while o + 4 <= len(raw):
            pid, plen = u16(raw, o, le), u16(raw, o + 2, le)
            o += 4 + plen
            if pid == 0x0001:
                break
        start = o
    start = min(start, sm["size"])
    has_payload = bool(flags & 0x0C) if k == SM_DATA else True  # DATA: D or K flag
    payload = raw[start:sm["size"]] if has_payload else b""
    return start, payload, flags


# ---------------------------------------------------------------------------------------------
# Per-run analysis
# ---------------------------------------------------------------------------------------------

def read_csv(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


def classify_entity(prefix, entity, endpoint_topics):
    """Traffic class of an endpoint: a user topic class or 'discovery:<builtin protocol>'."""
    kind = int(entity[6:8], 16)
    if kind & 0xC0 == 0xC0:
        return "discovery:" + BUILTIN.get(entity, "other-builtin")
    if kind & 0xC0 == 0x40:
        return "discovery:vendor-entity"
    topic = endpoint_topics.get((prefix or "") + entity)
    if topic is None:
        return "user:unmapped"
    return TOPICS.get(topic, "user:" + topic)


class Run:
    def __init__(self, m, tshark):
        self.label, self.profile, self.framework = m["label"], m["profile"], m["framework"]
        self.dir, self.pcap, self.rc, self.seconds = m["dir"], m["pcap"], int(m["rc"]), float(m["seconds"])
        self.dumpcap_log = m.get("dumpcap_log", "")
        self.loss = int(m.get("loss_percent") or 0)
        self.tshark = tshark
        self.checks = []  # (name, ok, detail)
        self.summary = read_json(os.path.join(self.dir, "summary.json"))
        self.sensor_summary = read_json(os.path.join(self.dir, "sensor_summary.json"))
        self.steps = {int(r["step"]): r for r in read_csv(os.path.join(self.dir, "steps.csv"))}
        self.sensor_steps = {int(r["step"]): r for r in read_csv(os.path.join(self.dir, "sensor_steps.csv"))}

    def check(self, name, ok, detail=""):
        self.checks.append((name, bool(ok), detail))
        return ok

    def dumpcap_drops(self):
        try:
            text = open(self.dumpcap_log).read()
        except OSError:
            return None
        found = re.findall(r"received/dropped on interface .*?: (\d+)/(\d+)", text)
        return sum(int(d) for _, d in found) if found else None

    def decode(self):
        proc, err = run_tshark(self.tshark, self.pcap, os.path.join(self.dir, "tshark.err"))
        datagrams = []
        for _, elem in ET.iterparse(proc.stdout, events=("end",)):
            if elem.tag == "packet":
                datagrams.append(parse_packet(elem))
                elem.clear()
        rc = proc.wait()
        err.close()
        self.check("tshark decoded the capture", rc == 0, f"tshark exit {rc}")
        return datagrams

    def analyse(self):
        datagrams = self.decode()
        # Pass 1: endpoint GUID -> topic, from SEDP (DATA(w), DATA(r)); tshark's own topic
        # attribution of user DATA is the fallback.
        endpoint_topics = {}
        for d in datagrams:
            for sm in d["sms"]:
                if sm["id"] != SM_DATA:
                    continue
                _, wr = entity_ids(sm)
                if wr in SEDP_WRITERS and "topic_name" in sm and "endpoint_guid" in sm:
                    endpoint_topics[sm["endpoint_guid"]] = sm["topic_name"]
        for d in datagrams:
            for sm in d["sms"]:
                if sm["id"] == SM_DATA and "topic_name" in sm:
                    _, wr = entity_ids(sm)
                    if wr and int(wr[6:8], 16) & 0xC0 == 0 and d["src_prefix"]:
                        endpoint_topics.setdefault(d["src_prefix"] + wr, sm["topic_name"])
        self.endpoint_topics = endpoint_topics

        # Pass 2: attribute every byte.
        self.records = []   # per datagram
        self.samples = []   # per user DATA submessage
        undecoded = mixed = 0
        for d in datagrams:
            rec = self.attribute(d, endpoint_topics)
            if rec["parts"]["undecoded"]:
                undecoded += 1
            if rec["mixed"]:
                mixed += 1
            self.records.append(rec)
        self.check("every datagram fully decoded as RTPS (20 + submessages = UDP payload)", undecoded == 0,
                   f"{undecoded} of {len(datagrams)} datagrams with undecoded bytes")
        bad_sum = [r["number"] for r in self.records if sum(r["parts"].values()) != r["ip_len"]]
        self.check("bytes per datagram = sum of its parts", not bad_sum,
                   f"{len(bad_sum)} datagrams differ" + (f" (frames {bad_sum[:5]})" if bad_sum else ""))
        self.check("captured at least one datagram", len(datagrams) > 0, f"{len(datagrams)} datagrams")
        self.mixed = mixed
        drops = self.dumpcap_drops()
        self.check("no packet dropped by the capture", drops == 0, f"dumpcap dropped {drops}")
        self.check_samples()
        self.first_time = min((r["time"] for r in self.records), default=0.0)
        self.last_time = max((r["time"] for r in self.records), default=0.0)
        # The lock-step loop: from the first to the last datagram carrying an abstraction.
        ad = [r["time"] for r in self.records if r["primary"] == "abstraction" and r["kind"] == "data"]
        self.loop = (min(ad), max(ad)) if ad else (0.0, -1.0)
        for r in self.records:
            r["in_loop"] = self.loop[0] <= r["time"] <= self.loop[1]

    def attribute(self, d, endpoint_topics):
        parts = OrderedDict((p, 0) for p in PARTS)
        own = OrderedDict()  # class -> its endpoint submessages' parts (and the INFO_TS before a DATA)
        ip_len = d["ip_len"] if d["ip_len"] is not None else 0
        parts["ip_udp"] = min(d["ip_hdr"] + 8, ip_len)
        udp_payload = (d["udp_len"] - 8) if d["udp_len"] is not None else ip_len - parts["ip_udp"]
        prefix = d["src_prefix"]
        decoded = d["rtps_size"] is not None and bool(d["sms"]) and \
            20 + sum(sm["size"] for sm in d["sms"]) == udp_payload == d["rtps_size"]
        classes = []       # class of each endpoint submessage, in order
        has_data = set()   # classes whose samples this datagram carries
        sample_refs = []
        if decoded:
            parts["rtps_header"] = 20
            pending = []   # INFO_TS parts waiting for the DATA they precede
            for sm in d["sms"]:
                k, size = sm["id"], sm["size"]
                rd, wr = entity_ids(sm)
                cls = None
                if k in WRITER_SIDE and wr:
                    cls = classify_entity(prefix, wr, endpoint_topics)
                elif k in READER_SIDE and rd:
                    cls = classify_entity(prefix, rd, endpoint_topics)
                if k in (SM_DATA, SM_DATA_FRAG):
                    lay = data_layout(sm)
                    if lay is None:
                        split = [("other_submessages", size)]
                    else:
                        start, payload, _ = lay
                        hp, pp = ("data_header", "serialized_payload") if k == SM_DATA else \
                                 ("data_frag_header", "data_frag_payload")
                        split = [(hp, start)]
                        cdr = None
                        if k == SM_DATA and cls in USER_CLASSES and payload:
                            cdr, info = decode_sample(cls, payload)
                            sample = {"class": cls, "datagram": d["number"], "wire_payload": len(payload),
                                      "cdr": cdr, "info": info if cdr is not None else {},
                                      "error": None if cdr is not None else info, "time": d["time"]}
                            self.samples.append(sample)
                            sample_refs.append(sample)
                        if cdr is not None and cdr <= len(payload):
                            split += [(pp, cdr), ("cdr_padding", len(payload) - cdr)]
                        else:
                            split += [(pp, size - start)]
                        if payload and cls is not None:
                            has_data.add(cls)
                elif k == SM_INFO_DST:
                    split = [("info_dst", size)]
                elif k == SM_INFO_TS:
                    split = [("info_ts", size)]
                elif k == SM_HEARTBEAT:
                    split = [("heartbeat", size)]
                elif k == SM_ACKNACK:
                    split = [("acknack", size)]
                elif k == SM_GAP:
                    split = [("gap", size)]
                elif k >= 0x80:
                    split = [("vendor", size)]
                else:
                    split = [("other_submessages", size)]
                for p, n in split:
                    parts[p] += n
                if cls is not None:
                    classes.append(cls)
                    c = own.setdefault(cls, OrderedDict((p, 0) for p in PARTS))
                    for p, n in pending + split:
                        c[p] += n
                    pending = []
                elif k == SM_INFO_TS:
                    pending.extend(split)
        else:
            parts["undecoded"] = ip_len - parts["ip_udp"]
        primary = classes[0] if classes else ("unattributed" if decoded else "undecoded")
        # Everything not owned by an endpoint submessage (IP/UDP, RTPS header, INFO_DST, vendor,
        # an INFO_TS before no DATA, undecoded bytes) goes to the datagram's first class.
        by_class = OrderedDict((cls, c) for cls, c in own.items())
        target = by_class.setdefault(primary, OrderedDict((p, 0) for p in PARTS))
        for p in PARTS:
            target[p] += parts[p] - sum(c[p] for c in own.values())
        kind = "data" if primary in has_data else "control"
        steps = [s["info"].get("step") for s in sample_refs if s["class"] == "abstraction" and s["cdr"] is not None]
        for s in sample_refs:
            s["datagram_bytes"] = ip_len
            s["first_in_datagram"] = s is sample_refs[0]
        names = []
        for sm in d["sms"]:
            k = sm["id"]
            names.append(SM_NAMES.get(k, ("VENDOR_%02X" if k >= 0x80 else "0x%02X") % k))
        return {"number": d["number"], "time": d["time"], "ip_len": ip_len, "dport": d["dport"],
                "parts": parts, "by_class": by_class, "primary": primary, "kind": kind,
                "mixed": len(set(classes)) > 1, "classes": classes, "abstraction_steps": steps,
                "names": " ".join(names)}

    def template_of(self, step):
        if self.framework == "fi":
            return "full"
        s = self.sensor_steps.get(step) or self.steps.get(step)
        return f"theta={s['theta']}" if s else "unknown"

    def check_samples(self):
        abst = [s for s in self.samples if s["class"] == "abstraction"]
        bad = [s for s in abst if s["cdr"] is None]
        self.check("every abstraction sample on the wire parses as msg::Abstraction", not bad,
                   f"{len(bad)} unparsable" + (f": {bad[0]['error']}" if bad else ""))
        ok = [s for s in abst if s["cdr"] is not None]
        wire_steps = defaultdict(list)
        for s in ok:
            wire_steps[s["info"]["step"]].append(s)
        sent = set(self.sensor_steps)
        missing = sorted(sent - set(wire_steps))
        extra = sorted(set(wire_steps) - sent)
        self.check("every abstraction the Sensor sent (sensor_steps.csv) was captured", not missing and not extra,
                   f"{len(sent)} sent, {len(wire_steps)} captured, missing {missing[:5]}, unexpected {extra[:5]}")
        mism_sensor, mism_actor, mism_packed = [], [], []
        for step, lst in wire_steps.items():
            srow = self.sensor_steps.get(step)
            arow = self.steps.get(step)
            for s in lst:
                if srow and s["cdr"] != int(srow["serialized_bytes"]):
                    mism_sensor.append(step)
                if srow and s["info"]["packed_bytes"] != int(srow["payload_bytes"]):
                    mism_packed.append(step)
                if arow and int(arow["theta"]) != -1 and s["cdr"] != int(arow["payload_bytes"]):
                    mism_actor.append(step)
        self.check("wire CDR size = sensor_steps.csv serialized_bytes, every sample", not mism_sensor,
                   f"steps {sorted(set(mism_sensor))[:5]}")
        self.check("wire CDR size = steps.csv payload_bytes, every received sample", not mism_actor,
                   f"steps {sorted(set(mism_actor))[:5]}")
        self.check("wire packed payload = sensor_steps.csv payload_bytes", not mism_packed,
                   f"steps {sorted(set(mism_packed))[:5]}")
        pads = [s["wire_payload"] - s["cdr"] for s in ok]
        self.check("CDR padding on the wire is 0..3 bytes (4-byte submessage alignment)",
                   all(0 <= p <= 3 for p in pads), f"paddings {sorted(set(pads))}")
        self.wire_steps = wire_steps

    # -- aggregation ---------------------------------------------------------------------------

    def rows(self):
        """Rows of payload.csv for this run (non-aggregate rows partition the capture)."""
        groups = OrderedDict()

        def group(traffic, kind, template):
            key = (traffic, kind, template)
            if key not in groups:
                groups[key] = {"datagrams": 0, "samples": 0, "steps": set(), "paper_bits": 0,
                               "program_serialized_bytes": 0, "sensor_serialized_bytes": 0, "loop_bytes": 0,
                               "parts": OrderedDict((p, 0) for p in PARTS)}
            return groups[key]

        for r in self.records:
            for cls, cparts in r["by_class"].items():
                if cls == r["primary"]:
                    template = ""
                    if cls == "abstraction" and r["kind"] == "data":
                        template = self.template_of(r["abstraction_steps"][0]) if r["abstraction_steps"] \
                            else "unknown"
                    g = group(cls, r["kind"], template)
                    g["datagrams"] += 1
                else:
                    # submessages of another class inside this datagram (rare: Fast DDS groups per
                    # writer); counted as that class's bytes, not as a datagram of it
                    g = group(cls, "inside-other-datagrams", "")
                for p, n in cparts.items():
                    g["parts"][p] += n
                if r["in_loop"]:
                    g["loop_bytes"] += sum(cparts.values())
        by_number = {x["number"]: x for x in self.records}
        for s in self.samples:
            if s["class"] != "abstraction" or s["cdr"] is None:
                continue
            step = s["info"]["step"]
            rec = by_number[s["datagram"]]
            if rec["primary"] != "abstraction" or rec["kind"] != "data":
                continue
            template = self.template_of(rec["abstraction_steps"][0])
            g = groups[("abstraction", "data", template)]
            g["samples"] += 1
            g["steps"].add(step)
            a = self.steps.get(step)
            if a and int(a["theta"]) != -1:
                g["paper_bits"] += int(a["bits"])
                g["program_serialized_bytes"] += int(a["payload_bytes"])
            srow = self.sensor_steps.get(step)
            if srow:
                g["sensor_serialized_bytes"] += int(srow["serialized_bytes"])
        for s in self.samples:
            if s["class"] in ("plan", "hello") and s["cdr"] is not None:
                rec = by_number[s["datagram"]]
                key = (rec["primary"], rec["kind"], "")
                if key in groups and rec["primary"] == s["class"]:
                    groups[key]["samples"] += 1
        out = []
        for (traffic, kind, template), g in groups.items():
            out.append(self.make_row(traffic, kind, template, g, aggregate=0))
        # aggregates: abstraction data over all templates, each class, discovery, total
        def agg(name_traffic, name_kind, pred):
            g = {"datagrams": 0, "samples": 0, "steps": set(), "paper_bits": 0, "program_serialized_bytes": 0,
                 "sensor_serialized_bytes": 0, "loop_bytes": 0, "parts": OrderedDict((p, 0) for p in PARTS)}
            for (traffic, kind, template), x in groups.items():
                if pred(traffic, kind, template):
                    for key in ("datagrams", "samples", "paper_bits", "program_serialized_bytes",
                                "sensor_serialized_bytes", "loop_bytes"):
                        g[key] += x[key]
                    g["steps"] |= x["steps"]
                    for p in PARTS:
                        g["parts"][p] += x["parts"][p]
            return self.make_row(name_traffic, name_kind, "all", g, aggregate=1)
        out.append(agg("abstraction", "data", lambda t, k, tp: t == "abstraction" and k == "data"))
        for cls in USER_CLASSES:
            out.append(agg(cls, "all", lambda t, k, tp, c=cls: t == c))
        out.append(agg("discovery", "all", lambda t, k, tp: not t in USER_CLASSES))
        out.append(agg("total", "all", lambda t, k, tp: True))
        return out

    def make_row(self, traffic, kind, template, g, aggregate):
        wire = sum(g["parts"].values())
        row = OrderedDict([
            ("profile", self.label), ("framework", self.framework), ("traffic", traffic), ("kind", kind),
            ("template", template), ("aggregate", aggregate), ("datagrams", g["datagrams"]),
            ("samples", g["samples"]), ("unique_samples", len(g["steps"]) if traffic == "abstraction" else ""),
            ("paper_bits", g["paper_bits"] if traffic == "abstraction" else ""),
            ("program_serialized_bytes", g["program_serialized_bytes"] if traffic == "abstraction" else ""),
            ("sensor_serialized_bytes", g["sensor_serialized_bytes"] if traffic == "abstraction" else ""),
            ("wire_bytes", wire)])
        for p in PARTS:
            row[p] = g["parts"][p]
        row["bytes_per_datagram"] = round(wire / g["datagrams"], 2) if g["datagrams"] else ""
        row["loop_wire_bytes"] = g["loop_bytes"]
        return row

    def write_datagrams(self):
        path = os.path.join(self.dir, "datagrams.csv")
        with open(path, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["frame", "time", "dst_port", "traffic", "kind", "mixed", "in_loop", "abstraction_steps",
                        "submessages", "ip_bytes"] + PARTS)
            for r in self.records:
                w.writerow([r["number"], "%.6f" % r["time"], r["dport"], r["primary"], r["kind"], int(r["mixed"]),
                            int(r["in_loop"]),
                            ";".join(str(s) for s in r["abstraction_steps"]), r["names"], r["ip_len"]] +
                           [r["parts"][p] for p in PARTS])

    def step_series(self):
        """Per abstraction step: paper bits, program CDR bytes, wire bytes of its datagram(s)."""
        out = []
        for step in sorted(set(self.steps) | set(self.wire_steps)):
            a = self.steps.get(step)
            if not a or int(a["theta"]) == -1:
                if step not in self.wire_steps:
                    continue
            wire = [s for s in self.wire_steps.get(step, [])]
            wire_bytes = sum(s["datagram_bytes"] for s in wire if s["first_in_datagram"])
            out.append({"step": step, "theta": a["theta"] if a else "", "bits": int(a["bits"]) if a else "",
                        "payload_bytes": int(a["payload_bytes"]) if a else "",
                        "wire_cdr_bytes": wire[0]["cdr"] if wire else "", "datagrams": len(wire),
                        "wire_bytes": wire_bytes})
        return out

    def write_steps(self, series):
        path = os.path.join(self.dir, "steps_wire.csv")
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=["step", "theta", "bits", "payload_bytes", "wire_cdr_bytes", "datagrams",
                                              "wire_bytes"])
            w.writeheader()
            for r in series:
                w.writerow(r)


# ---------------------------------------------------------------------------------------------
# Report
# ---------------------------------------------------------------------------------------------

def fmt(x, digits=1):
    if x == "" or x is None:
        return ""
    if isinstance(x, float):
        return f"{x:,.{digits}f}"
    return f"{x:,}"


def ratio(a, b):
    return a / b if b else float("nan")


def md_table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" if i == 0 else "---:" for i in range(len(header))) + "|"]
    for r in rows:
        out.append("| " + " | ".join(str(c) for c in r) + " |")
    return "\n".join(out)


def find(rows, **kw):
    for r in rows:
        if all(str(r[k]) == str(v) for k, v in kw.items()):
            return r
    return None


def level_figures(run, rows):
    """The five levels of the AS/FI comparison for one run (totals, and abstractions sent)."""
    informed = [s for s in run.steps.values() if int(s["theta"]) != -1]
    bits = sum(int(s["bits"]) for s in informed)
    cdr = sum(int(s["payload_bytes"]) for s in informed)
    ad = find(rows, traffic="abstraction", kind="data", template="all")
    aa = find(rows, traffic="abstraction", kind="all", template="all")
    tot = find(rows, traffic="total", kind="all", template="all")
    return {"messages": len(informed), "sent": len(run.sensor_steps), "bits": bits / 8.0, "cdr": cdr,
            "abst_data": ad["wire_bytes"], "abst_all": aa["wire_bytes"], "loop": tot["loop_wire_bytes"],
            "total": tot["wire_bytes"]}


LEVELS = [("bits", "paper bits n / 8 (steps.csv bits)"),
          ("cdr", "serialized CDR payload (steps.csv payload_bytes)"),
          ("abst_data", "abstraction DATA datagrams on the wire (IP+UDP+RTPS)"),
          ("abst_all", "abstraction topic on the wire, with its HEARTBEAT/ACKNACK/GAP datagrams"),
          ("loop", "everything on the wire during the lock-step loop (first to last abstraction)"),
          ("total", "everything captured: discovery, hello, plan and abstraction topics, whole run")]


def breakdown_table(runs_rows):
    header = ["profile", "framework", "template", "messages", "n bits", "CDR (program)"] + \
             [PART_TITLES[p] for p in ("ip_udp", "rtps_header", "info_dst", "info_ts", "data_header",
                                       "serialized_payload", "cdr_padding", "heartbeat", "vendor")] + \
             ["other", "bytes / message", "topic control / message", "total / message"]
    out = []
    for run, rows in runs_rows:
        ctl = find(rows, traffic="abstraction", kind="control", template="")
        ctl_bytes = ctl["wire_bytes"] if ctl else 0
        dr = [r for r in rows if r["traffic"] == "abstraction" and r["kind"] == "data" and r["aggregate"] == 0]
        dr.sort(key=lambda r: (r["template"] != "full", int(r["template"].split("=")[1])
                               if r["template"].startswith("theta=") else 0))
        allrow = find(rows, traffic="abstraction", kind="data", template="all")
        for r in dr + ([allrow] if allrow else []):
            n = r["datagrams"]
            if not n:
                continue
            main = ("ip_udp", "rtps_header", "info_dst", "info_ts", "data_header", "serialized_payload",
                    "cdr_padding", "heartbeat", "vendor")
            other = r["wire_bytes"] - sum(r[p] for p in main)
            tot_msgs = allrow["datagrams"] if allrow else n
            per_ctl = ctl_bytes / tot_msgs if tot_msgs else 0.0
            out.append([run.label, run.framework.upper(), r["template"] if r["aggregate"] == 0 else "**all**", n,
                        fmt(r["paper_bits"] / n), fmt(r["program_serialized_bytes"] / n)] +
                       [fmt(r[p] / n) for p in main] + [fmt(other / n), fmt(r["wire_bytes"] / n),
                                                        fmt(per_ctl), fmt(r["wire_bytes"] / n + per_ctl)])
    return md_table(header, out)


def traffic_table(runs_rows):
    header = ["profile", "framework", "traffic", "kind", "datagrams", "bytes", "IP/UDP", "RTPS hdr", "INFO_DST",
              "INFO_TS", "DATA hdr", "payload", "pad", "DATA_FRAG", "HEARTBEAT", "ACKNACK", "GAP", "vendor", "other"]
    out = []
    for run, rows in runs_rows:
        for r in rows:
            if r["traffic"] == "abstraction" and r["kind"] == "data":
                if r["aggregate"] == 0:
                    continue
            elif r["aggregate"] == 1 and r["traffic"] in USER_CLASSES:
                continue
            other = r["other_submessages"] + r["undecoded"]
            out.append([run.label, run.framework.upper(), ("**%s**" % r["traffic"]) if r["aggregate"] else r["traffic"],
                        r["kind"], fmt(r["datagrams"]), fmt(r["wire_bytes"]), fmt(r["ip_udp"]), fmt(r["rtps_header"]),
                        fmt(r["info_dst"]), fmt(r["info_ts"]), fmt(r["data_header"]), fmt(r["serialized_payload"]),
                        fmt(r["cdr_padding"]), fmt(r["data_frag_header"] + r["data_frag_payload"]),
                        fmt(r["heartbeat"]), fmt(r["acknack"]), fmt(r["gap"]), fmt(r["vendor"]), fmt(other)])
    return md_table(header, out)


def ratio_table(label, as_fig, fi_fig):
    header = ["level", "AS bytes", "FI bytes", "AS / FI", "reduction", "AS per message", "FI per message",
              "AS / FI per message"]
    out = []
    for key, title in LEVELS:
        a, f = as_fig[key], fi_fig[key]
        pa, pf = a / max(as_fig["messages"], 1), f / max(fi_fig["messages"], 1)
        out.append([title, fmt(float(a)), fmt(float(f)), "%.4f" % ratio(a, f), "%.1f %%" % (100 * (1 - ratio(a, f))),
                    fmt(pa), fmt(pf), "%.4f" % ratio(pa, pf)])
    return md_table(header, out)


def before_after_table(runs_rows, labels):
    header = ["profile", "framework", "messages", "abstraction DATA / msg", "abstraction control / msg (loop)",
              "plan topic / msg (loop)", "discovery + builtin (loop)", "all traffic / msg (loop)",
              "AS/FI (loop)", "discovery + builtin (run)", "total (run)", "total / msg (run)", "AS/FI (run)",
              "sensor timeouts", "goal", "run s"]
    figs = {(run.label, run.framework): (run, rows) for run, rows in runs_rows}
    out = []
    for label in labels:
        loop, tot = {}, {}
        for fw in ("as", "fi"):
            if (label, fw) in figs:
                t = find(figs[(label, fw)][1], traffic="total", kind="all", template="all")
                loop[fw], tot[fw] = t["loop_wire_bytes"], t["wire_bytes"]
        for fw in ("as", "fi"):
            if (label, fw) not in figs:
                continue
            run, rows = figs[(label, fw)]

            def g(key="wire_bytes", **kw):
                return (find(rows, **kw) or {key: 0})[key]
            msgs = max(len(run.sensor_steps), 1)
            ad = g(traffic="abstraction", kind="data", template="all")
            actl = g("loop_wire_bytes", traffic="abstraction", kind="all", template="all") - \
                g("loop_wire_bytes", traffic="abstraction", kind="data", template="all")
            both = len(loop) == 2
            out.append([label, fw.upper(), len(run.sensor_steps), fmt(ad / msgs), fmt(actl / msgs),
                        fmt(g("loop_wire_bytes", traffic="plan", kind="all", template="all") / msgs),
                        fmt(g("loop_wire_bytes", traffic="discovery", kind="all", template="all")),
                        fmt(loop[fw] / msgs), "%.4f" % ratio(loop["as"], loop["fi"]) if both else "",
                        fmt(g(traffic="discovery", kind="all", template="all")), fmt(tot[fw]), fmt(tot[fw] / msgs),
                        "%.4f" % ratio(tot["as"], tot["fi"]) if both else "",
                        run.summary.get("sensor_timeouts", "?"), "yes" if run.summary.get("reached_goal") else "no",
                        "%.1f" % run.seconds])
    return md_table(header, out)


def tool_versions(tshark):
    v = {}
    try:
        v["tshark"] = subprocess.run([tshark, "-v"], capture_output=True, text=True, timeout=30).stdout.splitlines()[0]
    except (OSError, IndexError, subprocess.SubprocessError):
        v["tshark"] = "?"
    try:
        out = subprocess.run(["dpkg-query", "-W", "-f", "${Version}", "libfastrtps2.9"], capture_output=True,
                             text=True, timeout=30).stdout.strip()
        v["fastdds"] = "libfastrtps2.9 " + out if out else "?"
    except (OSError, subprocess.SubprocessError):
        v["fastdds"] = "?"
    return v


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--manifest", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--scenario-name", required=True)
    ap.add_argument("--command", default="")
    ap.add_argument("--note", action="append", default=[])
    ap.add_argument("--tshark", default="tshark")
    ap.add_argument("--no-plots", action="store_true")
    args = ap.parse_args()

    with open(args.manifest, newline="") as f:
        manifest = list(csv.DictReader(f, delimiter="\t"))
    runs_rows = []
    all_rows = []
    labels = []
    for m in manifest:
        run = Run(m, args.tshark)
        if m["label"] not in labels:
            labels.append(m["label"])
        run.check("mapcomm-run finished (exit 0: goal reached, 4: step limit)", run.rc in (0, 4), f"exit {run.rc}")
        run.check("the Actor had no Sensor timeout", run.summary.get("sensor_timeouts", 1) == 0,
                  f"sensor_timeouts {run.summary.get('sensor_timeouts')}")
        run.analyse()
        rows = run.rows()
        tot = find(rows, traffic="total", kind="all", template="all")
        captured = sum(r["ip_len"] for r in run.records)
        run.check("non-aggregate rows add up to every captured byte",
                  sum(r["wire_bytes"] for r in rows if r["aggregate"] == 0) == captured == tot["wire_bytes"],
                  f"{captured} bytes captured")
        bad_rows = [r for r in rows if r["wire_bytes"] != sum(r[p] for p in PARTS)]
        run.check("every CSV row: wire_bytes = sum of its parts", not bad_rows, f"{len(bad_rows)} rows differ")
        ad = [r for r in rows if r["traffic"] == "abstraction" and r["kind"] == "data"]
        run.check("abstraction rows: serialized_payload = program's sizes (steps.csv, sensor_steps.csv)",
                  all(r["serialized_payload"] == r["program_serialized_bytes"] == r["sensor_serialized_bytes"]
                      for r in ad), "")
        run.write_datagrams()
        series = run.step_series()
        run.write_steps(series)
        run.series = series
        runs_rows.append((run, rows))
        all_rows.extend(rows)

    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "payload.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(all_rows[0].keys()))
        w.writeheader()
        for r in all_rows:
            w.writerow(r)

    plots = []
    plot_note = ""
    if not args.no_plots:
        try:
            sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
            import payload_plots
            plots = payload_plots.make_plots(args.out, runs_rows, labels, PARTS)
        except ImportError as e:
            plot_note = f"Plots skipped: {e} (install python3-matplotlib)."
            print("run-payload-bench: " + plot_note, file=sys.stderr)

    versions = tool_versions(args.tshark)
    failed = [(run, c) for run, _ in runs_rows for c in run.checks if not c[1]]
    L = []
    L.append(f"# Payload on the wire: scenario `{args.scenario_name}`\n")
    L.append(f"Made by `{args.command}` on {datetime.date.today().isoformat()}.\n" if args.command else "")
    for n in args.note:
        L.append(f"> {n}\n")
    repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

    def shown(path):
        if os.path.isabs(path) and os.path.commonpath([repo, os.path.abspath(path)]) == repo:
            return os.path.relpath(path, repo)
        return path
    L.append(f"- Scenario: `{shown(args.scenario)}`")
    for label in labels:
        prof = next(m["profile"] for m in manifest if m["label"] == label)
        L.append(f"- Profile `{label}`: `{shown(prof)}`")
    L.append(f"- Runs: mapcomm-run (Sensor and Actor as two processes) over UDPv4 on loopback, one DDS domain "
             f"({', '.join(sorted(set(m['domain'] for m in manifest)))}), capture on `lo` filtered to that domain's "
             f"ports (dumpcap), decoded with tshark's RTPS dissector ({versions['tshark']}); {versions['fastdds']}.")
    L.append("- Bytes are IP datagram bytes: IPv4 + UDP headers (28) + the RTPS message. A real link adds its own "
             "framing (Ethernet: 14 header + 4 FCS + 20 preamble/gap per frame), not counted here.")
    L.append("- Traffic classes: the user topics `mapcomm_abstraction`, `mapcomm_plan`, `mapcomm_hello` "
             "(endpoint GUIDs mapped to topics from SEDP); everything else (SPDP, SEDP, WLP and other builtin "
             "endpoints) is discovery. A datagram's IP/UDP, RTPS header, INFO_DST and vendor submessage go to the "
             "class of its first endpoint submessage; INFO_TS to the DATA it precedes. "
             f"Datagrams mixing classes: {sum(r.mixed for r, _ in runs_rows)}.")
    L.append("- 'CDR padding' is the 0..3 bytes Fast DDS appends after the serialized payload to keep the next "
             "submessage 4-byte aligned; 'serialized payload' is the CDR size the programs report.\n")

    summary = []
    for label in labels:
        pair = {run.framework: (run, rows) for run, rows in runs_rows if run.label == label}
        if "as" in pair and "fi" in pair:
            a, f = level_figures(*pair["as"]), level_figures(*pair["fi"])
            pct = {k: 100 * ratio(a[k], f[k]) for k, _ in LEVELS}
            summary.append(f"- Profile `{label}`: AS needs {pct['bits']:.1f} % of FI's paper bits "
                           f"({100 - pct['bits']:.1f} % less), {pct['cdr']:.1f} % of its serialized payload, "
                           f"{pct['abst_data']:.1f} % of its abstraction datagrams on the wire, "
                           f"{pct['abst_all']:.1f} % of its abstraction topic with the topic's control traffic, "
                           f"{pct['loop']:.1f} % of everything on the wire during the loop and "
                           f"{pct['total']:.1f} % of everything over the whole run ({100 - pct['total']:.1f} % less).")
    if summary:
        L.append("## Summary\n")
        L.extend(summary)
        L.append("")
    L.append("## Runs\n")
    rr = []
    for run, rows in runs_rows:
        s = run.summary
        resent = sum(len(v) - 1 for v in run.wire_steps.values())
        rr.append([run.label, run.framework.upper(), run.loss, s.get("steps", "?"), len(run.sensor_steps),
                   s.get("messages", "?"), resent, s.get("sensor_timeouts", "?"), s.get("rejected_samples", "?"),
                   "yes" if s.get("reached_goal") else "no", "%.1f" % run.seconds,
                   "%.2f" % (run.loop[1] - run.loop[0]) if run.loop[1] >= run.loop[0] else "",
                   len(run.records), run.rc])
    L.append(md_table(["profile", "framework", "loss %", "actor steps", "abstractions sent", "abstractions applied",
                       "abstractions resent", "sensor timeouts", "rejected", "goal", "run s", "loop s",
                       "datagrams", "exit"], rr))
    L.append("\n'loss %': datagrams dropped at random on input (--loss; the capture still sees them). "
             "'abstractions resent': abstraction samples seen on the wire more than once (repairs). "
             "'loop s': first to last abstraction datagram.\n")
    L.append("")

    L.append("## Where each abstraction message's bytes go (mean bytes per message)\n")
    L.append("One message = one datagram carrying an abstraction sample. 'topic control / message' is the "
             "abstraction topic's separate HEARTBEAT / ACKNACK / GAP datagrams (both directions) divided by the "
             "messages; 'HEARTBEAT' is a heartbeat piggy-backed in the data datagram.\n")
    L.append(breakdown_table(runs_rows))
    L.append("")

    for label in labels:
        pair = {run.framework: (run, rows) for run, rows in runs_rows if run.label == label}
        if "as" in pair and "fi" in pair:
            a, f = level_figures(*pair["as"]), level_figures(*pair["fi"])
            L.append(f"## AS / FI at every level (profile `{label}`)\n")
            L.append(f"Totals over the run; 'per message' divides by the abstractions applied (AS {a['messages']}, "
                     f"FI {f['messages']}). The paper's reduction is the first line.\n")
            L.append(ratio_table(label, a, f))
            L.append("")

    if len(labels) > 1:
        L.append("## Before / after: DDS profiles\n")
        L.append("Same scenario, seed and benchmark; bytes per abstraction message ('/ msg' divides by the "
                 "abstractions sent).\n")
        L.append(before_after_table(runs_rows, labels))
        L.append("")

    L.append("## All traffic by class and kind\n")
    L.append("'data' = datagrams carrying samples of the class, 'control' = HEARTBEAT / ACKNACK / GAP only. "
             "Bold rows are sums.\n")
    L.append(traffic_table(runs_rows))
    L.append("")

    if plots:
        L.append("## Plots\n")
        for p, title in plots:
            L.append(f"![{title}]({p})\n")
    elif plot_note:
        L.append(f"{plot_note}\n")

    L.append("## Checks\n")
    cr = []
    for run, _ in runs_rows:
        for name, ok, detail in run.checks:
            cr.append([run.label, run.framework.upper(), name, "ok" if ok else "**FAILED**", detail])
    L.append(md_table(["profile", "framework", "check", "result", "detail"], cr))
    L.append("")
    L.append("Files: `payload.csv` (one row per profile / framework / traffic / kind / template; `aggregate` = 1 "
             "marks sums), `runs/<profile>/<framework>/` (the programs' results, `capture.pcapng`, "
             "`datagrams.csv` with every datagram's parts, `steps_wire.csv`).\n")
    with open(os.path.join(args.out, "report.md"), "w") as f:
        f.write("\n".join(L))
    for run, c in failed:
        print(f"run-payload-bench: CHECK FAILED ({run.label}, {run.framework}): {c[0]}: {c[2]}", file=sys.stderr)
    print(f"run-payload-bench: {os.path.join(args.out, 'report.md')}, payload.csv"
          + (", " + ", ".join(p for p, _ in plots) if plots else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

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
  report.md              the tables (every level AS/FI and before/after, resends, per-message breakdown, checks)
  figures.json           the per-run figures of those tables (read by wire_comparison.py)
  bits_per_step.png, abstraction_bytes.png (unless --no-plots; needs python3-matplotlib)

The user samples are decoded with the CDR layout parsed from idl/mapcomm.idl (idl_cdr.py), so the
benchmark follows the IDL. rtps_pdml.py reads tshark's PDML, payload_tables.py makes the tables.
Python standard library only (matplotlib only for the plots). Exit status 1 if a check fails.
"""
import argparse
import csv
import datetime
import json
import os
import re
import sys
import xml.etree.ElementTree as ET
from collections import OrderedDict, defaultdict

from idl_cdr import decode_sample, parse_idl
from payload_tables import (LEVELS, PARTS, USER_CLASSES, breakdown_table, find, levels_table, md_table, ratio,
                            resend_table, tool_versions, traffic_table)
from rtps_pdml import (BUILTIN, SEDP_WRITERS, SM_ACKNACK, SM_DATA, SM_DATA_FRAG, SM_GAP, SM_HEARTBEAT, SM_INFO_DST,
                       SM_INFO_TS, SM_NAMES, READER_SIDE, WRITER_SIDE, data_layout, entity_ids, parse_packet, run_tshark)

# topic name -> (traffic class, IDL struct)
TOPICS = {"mapcomm_abstraction": ("abstraction", "Abstraction"), "mapcomm_plan": ("plan", "Plan"),
          "mapcomm_hello": ("hello", "Hello")}
REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
IDL = os.path.join(REPO, "idl", "mapcomm.idl")
LAYOUT = {cls: parse_idl(IDL)[struct] for cls, struct in TOPICS.values()}  # the samples' CDR layout, from the IDL


def decode_user_sample(cls, payload):
    """(cdr_size, info) of a user sample, decoded with the IDL's layout; (None, error) if it does not parse.
    info: the fields, with each octet sequence replaced by its length; packed_bytes = their sum (the
    bit-packed payload / body); bye = an abstraction with an empty payload (docs/protocol.md)."""
    cdr, values = decode_sample(LAYOUT[cls], payload)
    if cdr is None:
        return None, values
    info = {k: (len(v) if isinstance(v, bytes) else v) for k, v in values.items()}
    info["packed_bytes"] = sum(len(v) for v in values.values() if isinstance(v, bytes))
    info["bye"] = cls == "abstraction" and info["packed_bytes"] == 0
    return cdr, info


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


# userDefinedID -> topic under static discovery: id = 1 + 8 * role + 2 * topic + (0 writer, 1 reader),
# topic 0 abstraction, 1 plan, 2 hello (transport/src/StaticDiscovery.cpp, staticEndpointId).
STATIC_TOPICS = ("mapcomm_abstraction", "mapcomm_plan", "mapcomm_hello")


def static_endpoint_topic(user_id):
    index = ((user_id - 1) % 8) // 2
    return STATIC_TOPICS[index] if user_id >= 1 and index < len(STATIC_TOPICS) else None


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
    return TOPICS[topic][0] if topic in TOPICS else "user:" + topic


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
        # Static endpoint discovery (profiles with <EDP>STATIC</EDP>): no SEDP; each participant
        # announces its endpoints' userDefinedIDs in SPDP, and the ids name the topics
        # (mapcomm::transport::staticEndpointId, transport/src/StaticDiscovery.cpp).
        for d in datagrams:
            for sm in d["sms"]:
                for kind, user_id, entity in sm.get("static_endpoints", ()):
                    topic = static_endpoint_topic(user_id)
                    if topic and d["src_prefix"]:
                        endpoint_topics.setdefault(d["src_prefix"] + entity, topic)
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
                            cdr, info = decode_user_sample(cls, payload)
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
        ok = [s for s in sample_refs if s["class"] == "abstraction" and s["cdr"] is not None]
        steps = [s["info"]["step"] for s in ok if not s["info"]["bye"]]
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
                "bye": any(s["info"]["bye"] for s in ok),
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
        ok = [s for s in abst if s["cdr"] is not None and not s["info"]["bye"]]
        self.byes = sum(1 for s in abst if s["cdr"] is not None and s["info"]["bye"])
        wire_steps = defaultdict(list)
        for s in ok:
            wire_steps[s["info"]["step"]].append(s)
        plans = [s for s in self.samples if s["class"] == "plan"]
        self.check("every plan sample on the wire parses as msg::Plan", all(s["cdr"] is not None for s in plans),
                   f"{sum(s['cdr'] is None for s in plans)} of {len(plans)} unparsable")
        self.wire_plan_steps = defaultdict(int)
        for s in plans:
            if s["cdr"] is not None:
                self.wire_plan_steps[s["info"]["step"]] += 1
        sessions = {s["info"]["session"] for s in self.samples if s["class"] in ("abstraction", "plan") and s["cdr"]}
        self.check("one session id on the data topics (pairing)", len(sessions) <= 1, f"sessions {sorted(sessions)}")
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
                if srow and s["cdr"] != int(srow["cdr_bytes"]):
                    mism_sensor.append(step)
                if srow and s["info"]["packed_bytes"] != int(srow["packed_bytes"]):
                    mism_packed.append(step)
                if arow and int(arow["theta"]) != -1 and s["cdr"] != int(arow["cdr_bytes"]):
                    mism_actor.append(step)
        self.check("wire CDR size = sensor_steps.csv cdr_bytes, every sample", not mism_sensor,
                   f"steps {sorted(set(mism_sensor))[:5]}")
        self.check("wire CDR size = steps.csv cdr_bytes, every received sample", not mism_actor,
                   f"steps {sorted(set(mism_actor))[:5]}")
        self.check("wire packed payload = sensor_steps.csv packed_bytes", not mism_packed,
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
                               "program_cdr_bytes": 0, "sensor_cdr_bytes": 0, "loop_bytes": 0,
                               "bye_bytes": 0, "parts": OrderedDict((p, 0) for p in PARTS)}
            return groups[key]

        for r in self.records:
            for cls, cparts in r["by_class"].items():
                if cls == r["primary"]:
                    template = ""
                    if cls == "abstraction" and r["kind"] == "data":
                        template = self.template_of(r["abstraction_steps"][0]) if r["abstraction_steps"] \
                            else "bye" if r["bye"] else "unknown"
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
            template = self.template_of(rec["abstraction_steps"][0]) if rec["abstraction_steps"] else "bye"
            g = groups[("abstraction", "data", template)]
            g["samples"] += 1
            if s["info"]["bye"]:  # (a bye can share a datagram with repaired samples: RELIABLE under loss)
                g["bye_bytes"] += s["cdr"]
                continue
            g["steps"].add(step)
            a = self.steps.get(step)
            if a and int(a["theta"]) != -1:
                g["paper_bits"] += int(a["bits"])
                g["program_cdr_bytes"] += int(a["cdr_bytes"])
            srow = self.sensor_steps.get(step)
            if srow:
                g["sensor_cdr_bytes"] += int(srow["cdr_bytes"])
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
            g = {"datagrams": 0, "samples": 0, "steps": set(), "paper_bits": 0, "program_cdr_bytes": 0,
                 "sensor_cdr_bytes": 0, "loop_bytes": 0, "bye_bytes": 0,
                 "parts": OrderedDict((p, 0) for p in PARTS)}
            for (traffic, kind, template), x in groups.items():
                if pred(traffic, kind, template):
                    for key in ("datagrams", "samples", "paper_bits", "program_cdr_bytes",
                                "sensor_cdr_bytes", "loop_bytes", "bye_bytes"):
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
            ("program_cdr_bytes", g["program_cdr_bytes"] if traffic == "abstraction" else ""),
            ("sensor_cdr_bytes", g["sensor_cdr_bytes"] if traffic == "abstraction" else ""),
            ("bye_cdr_bytes", g["bye_bytes"] if traffic == "abstraction" else ""),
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
                        "cdr_bytes": int(a["cdr_bytes"]) if a else "",
                        "wire_cdr_bytes": wire[0]["cdr"] if wire else "", "datagrams": len(wire),
                        "wire_bytes": wire_bytes})
        return out

    def figures(self, rows):
        """Everything the reports compare, for this run (also written to figures.json)."""
        def g(traffic, kind="all", template="all", key="wire_bytes"):
            return (find(rows, traffic=traffic, kind=kind, template=template) or {key: 0})[key]
        informed = [s for s in self.steps.values() if int(s["theta"]) != -1]
        control = {cls: sum(1 for r in self.records if r["primary"] == cls and r["kind"] == "control"
                            and re.search(r"\b(HEARTBEAT|ACKNACK)\b", r["names"])) for cls in ("abstraction", "plan")}
        s, ss = self.summary, self.sensor_summary
        steps = s.get("steps") or len(self.steps)
        f = OrderedDict([
            ("label", self.label), ("profile", self.profile), ("framework", self.framework), ("loss", self.loss),
            ("rc", self.rc), ("seconds", self.seconds), ("dir", self.dir),
            ("loop_seconds", max(self.loop[1] - self.loop[0], 0.0)),
            ("actor_steps", steps), ("informed", len(informed)), ("sensor_sent", len(self.sensor_steps)),
            ("bits", sum(int(x["bits"]) for x in informed) / 8.0),
            ("cdr", sum(int(x["cdr_bytes"]) for x in informed)),
            ("abst_data", g("abstraction", "data")), ("abst_data_datagrams", g("abstraction", "data", key="datagrams")),
            ("abst_all", g("abstraction")), ("plan", g("plan")), ("hello", g("hello")), ("discovery", g("discovery")),
            ("discovery_hello", g("discovery") + g("hello")), ("loop", g("total", key="loop_wire_bytes")),
            ("total", g("total")), ("total_datagrams", len(self.records)),
            ("ctl_abstraction", control["abstraction"]), ("ctl_plan", control["plan"]),
            ("wire_abstractions", sum(len(v) for v in self.wire_steps.values())),
            ("wire_abstraction_steps", len(self.wire_steps)), ("byes", self.byes),
            ("wire_plans", sum(self.wire_plan_steps.values())), ("wire_plan_steps", len(self.wire_plan_steps))])
        # Turn-around times from the capture: plan -> the next abstraction datagram (the Sensor's
        # answer) and abstraction -> the next plan (the Actor's step), median and 90th percentile in ms.
        ev = [(r["time"], r["primary"]) for r in self.records if r["kind"] == "data" and r["primary"] in ("plan", "abstraction")]
        for name, first, second in (("sensor_turn", "plan", "abstraction"), ("actor_turn", "abstraction", "plan")):
            gaps = sorted(1e3 * (t2 - t1) for (t1, c1), (t2, c2) in zip(ev, ev[1:]) if c1 == first and c2 == second)
            f[name + "_ms_p50"] = gaps[len(gaps) // 2] if gaps else 0.0
            f[name + "_ms_p90"] = gaps[int(0.9 * len(gaps))] if gaps else 0.0
        f["per_actor_step"] = f["total"] / max(steps, 1)
        f["abst_mean_datagram"] = f["abst_data"] / max(f["abst_data_datagrams"], 1)
        for key in ("plan_resends", "duplicate_samples", "foreign_samples", "rejected_samples", "sensor_timeouts",
                    "sensor_seed", "reached_goal", "accumulated_cost", "messages"):
            f[key] = s.get(key, "?")
        for key in ("abstraction_resends", "duplicate_samples", "rejected_samples", "foreign_samples", "lost_actor"):
            f[("" if key == "abstraction_resends" else "sensor_") + key] = ss.get(key, "?")
        f["checks_failed"] = [name for name, ok, _ in self.checks if not ok]
        return f

    def write_steps(self, series):
        path = os.path.join(self.dir, "steps_wire.csv")
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=["step", "theta", "bits", "cdr_bytes", "wire_cdr_bytes", "datagrams",
                                              "wire_bytes"])
            w.writeheader()
            for r in series:
                w.writerow(r)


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
        run.check("the Actor paired with a Sensor of its seed (summary.json sensor_seed)",
                  run.summary.get("sensor_seed") is not None and run.summary.get("sensor_seed") == run.summary.get("seed"),
                  f"seed {run.summary.get('seed')}, sensor_seed {run.summary.get('sensor_seed')}")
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
        # (the Actor's steps.csv has the sizes of the samples it applied: after a Sensor timeout, fewer)
        run.check("abstraction rows: serialized_payload - byes = sensor_steps.csv sizes"
                  + ("" if run.summary.get("sensor_timeouts") else " = steps.csv sizes"),
                  all(r["serialized_payload"] - r["bye_cdr_bytes"] == r["sensor_cdr_bytes"] and (
                      run.summary.get("sensor_timeouts") or
                      r["serialized_payload"] - r["bye_cdr_bytes"] == r["program_cdr_bytes"])
                      for r in ad), "")
        run.write_datagrams()
        series = run.step_series()
        run.write_steps(series)
        run.series = series
        run.fig = run.figures(rows)
        if run.fig["ctl_abstraction"] == run.fig["ctl_plan"] == 0:  # no RTPS repairs: every resend is the programs'
            wa = run.fig["wire_abstractions"] - run.fig["wire_abstraction_steps"]
            wp = run.fig["wire_plans"] - run.fig["wire_plan_steps"]
            run.check("resends on the wire = the programs' counters (abstraction_resends, plan_resends)",
                      wa == run.fig["abstraction_resends"] and wp == run.fig["plan_resends"],
                      f"abstractions {wa} / {run.fig['abstraction_resends']}, plans {wp} / {run.fig['plan_resends']}")
        runs_rows.append((run, rows))
        all_rows.extend(rows)

    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "payload.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(all_rows[0].keys()))
        w.writeheader()
        for r in all_rows:
            w.writerow(r)

    with open(os.path.join(args.out, "figures.json"), "w") as f:
        json.dump({"scenario": args.scenario_name, "command": args.command,
                   "runs": [run.fig for run, _ in runs_rows]}, f, indent=1)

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

    def shown(path):
        if os.path.isabs(path) and os.path.commonpath([REPO, os.path.abspath(path)]) == REPO:
            return os.path.relpath(path, REPO)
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

    figs = {(run.label, run.framework): run.fig for run, _ in runs_rows}
    if any((label, "as") in figs and (label, "fi") in figs for label in labels):
        L.append("## Summary\n")
    for label in labels:
        a, f = figs.get((label, "as")), figs.get((label, "fi"))
        if a and f:
            pct = {k: 100 * ratio(a[k], f[k]) for k, _ in LEVELS}
            L.append(f"- Profile `{label}`: AS needs {pct['bits']:.1f} % of FI's paper bits, {pct['cdr']:.1f} % of its "
                     f"serialized payload, {pct['abst_data']:.1f} % of its abstraction datagrams, {pct['abst_all']:.1f} % "
                     f"of its abstraction topic with control traffic, {pct['plan']:.1f} % of its plan topic and "
                     f"{pct['total']:.1f} % of everything over the whole run; {a['per_actor_step']:.1f} bytes per "
                     f"Actor step (FI {f['per_actor_step']:.1f}); mean AS abstraction datagram "
                     f"{a['abst_mean_datagram']:.1f} bytes.")
    L.append("\n## Runs\n")
    rr = [[f["label"], f["framework"].upper(), f["loss"], f["actor_steps"], f["sensor_sent"], f["messages"],
           f["sensor_timeouts"], "yes" if f["reached_goal"] is True else "no", "%.1f" % f["seconds"],
           "%.2f" % f["loop_seconds"], "%.1f / %.1f" % (f["sensor_turn_ms_p50"], f["sensor_turn_ms_p90"]),
           "%.1f / %.1f" % (f["actor_turn_ms_p50"], f["actor_turn_ms_p90"]), f["total_datagrams"], f["rc"]]
          for f in (run.fig for run, _ in runs_rows)]
    L.append(md_table(["profile", "framework", "loss %", "actor steps", "abstractions sent", "abstractions applied",
                       "sensor timeouts", "goal", "run s", "loop s", "Sensor turn ms p50 / p90",
                       "Actor turn ms p50 / p90", "datagrams", "exit"], rr))
    L.append("\n'loss %': datagrams dropped at random on input (--loss; the capture still sees them). "
             "'loop s': first to last abstraction datagram. 'Sensor turn': from a plan datagram to the next "
             "abstraction datagram on the wire; 'Actor turn': from an abstraction to the next plan.\n")
    L.append("## Resends and duplicates\n")
    L.append("On the wire: samples of the topic and the distinct steps they carry; the difference is resends "
             "(by the application under the lean protocol, by RTPS repairs under RELIABLE). Beside them the "
             "programs' own counters: summary.json plan_resends, duplicate_samples, rejected_samples, "
             "foreign_samples and sensor_summary.json abstraction_resends, duplicate_samples, ... 'byes' are the "
             "Sensor's empty-payload answers to the finished plan (docs/protocol.md).\n")
    L.append(resend_table([run.fig for run, _ in runs_rows]))
    L.append("")

    L.append("## Where each abstraction message's bytes go (mean bytes per message)\n")
    L.append("One message = one datagram carrying an abstraction sample. 'topic control / message' is the "
             "abstraction topic's separate HEARTBEAT / ACKNACK / GAP datagrams (both directions) divided by the "
             "messages; 'HEARTBEAT' is a heartbeat piggy-backed in the data datagram.\n")
    L.append(breakdown_table(runs_rows))
    L.append("")

    L.append("## Every level: AS / FI" + (" and before / after" if len(labels) > 1 else "") + "\n")
    L.append("Bytes over the whole run unless the line says otherwise; the after/before columns divide the "
             "later profile's figure by the first profile's. HEARTBEAT/ACKNACK datagrams are the datagrams of a "
             "data topic that carry no sample, only RTPS control.\n")
    L.append(levels_table(figs, labels))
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

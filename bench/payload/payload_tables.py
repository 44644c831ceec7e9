"""Markdown tables of the payload benchmark (payload_report.py, wire_comparison.py)."""
import subprocess

USER_CLASSES = ("abstraction", "plan", "hello")
# The byte breakdown. Every datagram's IP total length is the sum of these.
PARTS = ["ip_udp", "rtps_header", "info_dst", "info_ts", "data_header", "serialized_payload", "cdr_padding",
         "data_frag_header", "data_frag_payload", "heartbeat", "acknack", "gap", "vendor", "other_submessages",
         "undecoded"]
PART_TITLES = {"ip_udp": "IP/UDP", "rtps_header": "RTPS header", "info_dst": "INFO_DST", "info_ts": "INFO_TS",
               "data_header": "DATA header", "serialized_payload": "serialized payload", "cdr_padding": "CDR padding",
               "data_frag_header": "DATA_FRAG header", "data_frag_payload": "DATA_FRAG payload",
               "heartbeat": "HEARTBEAT", "acknack": "ACKNACK", "gap": "GAP", "vendor": "vendor 0x80-0xff",
               "other_submessages": "other submessages", "undecoded": "undecoded"}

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


# The levels of the AS/FI and before/after comparisons: keys of a run's figures (payload_report.Run.figures).
LEVELS = [("bits", "paper bits n / 8 (steps.csv bits)"),
          ("cdr", "serialized CDR payload (steps.csv cdr_bytes)"),
          ("abst_data", "abstraction DATA datagrams on the wire (IP+UDP+RTPS)"),
          ("abst_all", "abstraction topic on the wire, with its HEARTBEAT/ACKNACK/GAP datagrams"),
          ("plan", "plan topic on the wire, with its control datagrams"),
          ("discovery_hello", "discovery (SPDP/SEDP/builtin) + hello topic"),
          ("loop", "everything on the wire during the loop (first to last abstraction)"),
          ("total", "everything captured, whole run")]
# Further per-run figures shown in the before/after table: (key, title, digits)
EXTRA = [("per_actor_step", "whole run / Actor step (bytes)", 1),
         ("abst_mean_datagram", "mean abstraction DATA datagram (bytes)", 1),
         ("ctl_abstraction", "separate HEARTBEAT/ACKNACK datagrams, abstraction topic", 0),
         ("ctl_plan", "separate HEARTBEAT/ACKNACK datagrams, plan topic", 0),
         ("total_datagrams", "datagrams, whole run", 0),
         ("actor_steps", "Actor steps", 0),
         ("informed", "abstractions applied", 0)]


def num(x, digits=1):
    return fmt(float(x), digits) if digits else fmt(int(x))


def levels_table(figs, labels):
    """Every level for AS and FI of each profile, AS/FI per profile, and after/before per framework.
    figs: {(label, framework): figures}."""
    header = ["level"]
    for label in labels:
        header += [f"{label} AS", f"{label} FI", f"{label} AS/FI"]
    pairs = [(labels[0], l) for l in labels[1:]]
    for before, after in pairs:
        header += [f"AS {after}/{before}", f"FI {after}/{before}"]
    out = []
    for key, title, digits in [(k, t, 1) for k, t in LEVELS] + EXTRA:
        row = [title]
        for label in labels:
            a, f = figs.get((label, "as")), figs.get((label, "fi"))
            row += [num(a[key], digits) if a else "", num(f[key], digits) if f else "",
                    "%.4f" % ratio(a[key], f[key]) if a and f and f[key] else ""]
        for before, after in pairs:
            for fw in ("as", "fi"):
                x, y = figs.get((before, fw)), figs.get((after, fw))
                row.append("%.4f" % ratio(y[key], x[key]) if x and y and x[key] else "")
        out.append(row)
    return md_table(header, out)


def resend_table(figs):
    """Resends and duplicates: what the wire shows and what the programs counted."""
    header = ["profile", "framework", "loss %", "plans on the wire", "plan steps", "plans resent (wire)",
              "Actor plan_resends", "abstractions on the wire", "abstraction steps", "abstractions resent (wire)",
              "Sensor abstraction_resends", "byes", "duplicates (Actor / Sensor)", "rejected (Actor / Sensor)",
              "foreign (Actor / Sensor)", "sensor timeouts"]
    out = []
    for f in figs:
        out.append([f["label"], f["framework"].upper(), f["loss"], f["wire_plans"], f["wire_plan_steps"],
                    f["wire_plans"] - f["wire_plan_steps"], f["plan_resends"], f["wire_abstractions"],
                    f["wire_abstraction_steps"], f["wire_abstractions"] - f["wire_abstraction_steps"],
                    f["abstraction_resends"], f["byes"], f"{f['duplicate_samples']} / {f['sensor_duplicate_samples']}",
                    f"{f['rejected_samples']} / {f['sensor_rejected_samples']}",
                    f"{f['foreign_samples']} / {f['sensor_foreign_samples']}", f["sensor_timeouts"]])
    return md_table(header, out)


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
                        fmt(r["paper_bits"] / n), fmt(r["program_cdr_bytes"] / n)] +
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



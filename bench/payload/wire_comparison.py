#!/usr/bin/env python3
"""The wire comparison of issue 9: before / after at every level, loss, wall time, targets.

Reads the figures.json of several run-payload-bench outputs (one per loss rate, each with the
same profiles: the first is "before", the others "after") and, optionally, the wall-time
table written by run-wire-comparison, and writes one report.md. Python standard library only.

  usage: wire_comparison.py --out DIR --bench DIR [--bench DIR ...] [--wall FILE] [--command TEXT]
"""
import argparse
import csv
import json
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from payload_tables import levels_table, md_table, ratio  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
STEP_COLUMNS = ("step", "actor_row", "actor_col", "theta", "k", "bits")


def same_results(a_dir, b_dir):
    """(identical?, detail): steps.csv columns STEP_COLUMNS, estimate.csv byte for byte, accumulated_cost."""
    def steps(d):
        try:
            with open(os.path.join(d, "steps.csv"), newline="") as f:
                return [tuple(r[c] for c in STEP_COLUMNS) for r in csv.DictReader(f)]
        except OSError:
            return None

    def raw(d, name):
        try:
            with open(os.path.join(d, name), "rb") as f:
                return f.read()
        except OSError:
            return None
    sa, sb = steps(a_dir), steps(b_dir)
    ea, eb = raw(a_dir, "estimate.csv"), raw(b_dir, "estimate.csv")
    ca = json.loads(raw(a_dir, "summary.json") or b"{}").get("accumulated_cost")
    cb = json.loads(raw(b_dir, "summary.json") or b"{}").get("accumulated_cost")
    problems = []
    if sa is None or sb is None or sa != sb:
        first = next((i for i, (x, y) in enumerate(zip(sa or [], sb or [])) if x != y), min(len(sa or []), len(sb or [])))
        problems.append(f"steps.csv differs ({len(sa or [])} / {len(sb or [])} rows, first difference at row {first})")
    if ea is None or ea != eb:
        problems.append("estimate.csv differs")
    if ca is None or ca != cb:
        problems.append(f"accumulated_cost {ca} / {cb}")
    return not problems, "; ".join(problems) or "steps, templates, bits, estimate and cost identical"


def load(bench_dirs):
    runs = []
    for d in bench_dirs:
        with open(os.path.join(d, "figures.json")) as f:
            doc = json.load(f)
        for r in doc["runs"]:
            r["bench"] = d
            r["bench_command"] = doc.get("command", "")
            runs.append(r)
    return runs


def shown(path):
    p = os.path.abspath(path)
    return os.path.relpath(p, REPO) if os.path.commonpath([REPO, p]) == REPO else path


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--bench", action="append", required=True)
    ap.add_argument("--wall")
    ap.add_argument("--command", default="")
    ap.add_argument("--name", default="")
    args = ap.parse_args()
    runs = load(args.bench)
    labels = []
    for r in runs:
        if r["label"] not in labels:
            labels.append(r["label"])
    before, after = labels[0], labels[-1]
    base = {(r["label"], r["framework"]): r for r in runs if r["loss"] == 0}

    L = [f"# The wire before and after the lean protocol{': ' + args.name if args.name else ''}\n"]
    if args.command:
        L.append(f"Made by `{args.command}`. Each part below names the run-payload-bench command that measured it.\n")
    L.append(f"- before = profile `{before}`, after = profile `{after}` "
             f"({', '.join(f'`{shown(r)}`' for r in sorted({x['profile'] for x in runs}))})")
    L.append("- bytes are IP datagram bytes (IPv4 + UDP + RTPS) of every datagram of the run's DDS domain, captured "
             "on `lo`; under loss the capture sees every datagram sent, the dropped ones included.\n")

    # ---- targets
    a0, f0 = base.get((after, "as")), base.get((after, "fi"))
    tl = []

    def target(name, value, limit, ok, unit=""):
        tl.append([name, value, limit, "**met**" if ok else "**not met**"])
    if a0 and f0:
        q = ratio(a0["total"], f0["total"])
        target("AS/FI, all bytes of the whole run", "%.3f" % q, "<= 0.50", q <= 0.50)
        target("AS bytes per Actor step", "%.1f" % a0["per_actor_step"], "<= 300", a0["per_actor_step"] <= 300)
        target("mean AS abstraction DATA datagram", "%.1f B" % a0["abst_mean_datagram"], "<= 125 B",
               a0["abst_mean_datagram"] <= 125)
        ctl = {fw: base[(after, fw)]["ctl_abstraction"] + base[(after, fw)]["ctl_plan"] for fw in ("as", "fi")}
        target("separate HEARTBEAT/ACKNACK datagrams on plan + abstraction topics, no loss",
               f"AS {ctl['as']}, FI {ctl['fi']}", "0", ctl["as"] == ctl["fi"] == 0)
        dh = max(a0["discovery_hello"], f0["discovery_hello"])
        target("discovery + hello per run (the larger of AS, FI)", f"{dh:,} B", "<= 10 KB (10,240 B)", dh <= 10240)
    loss_rows, same_rows = [], []
    for r in sorted(runs, key=lambda r: (labels.index(r["label"]), r["framework"], r["loss"])):
        b = base.get((r["label"], r["framework"]))
        ok, detail = same_results(b["dir"], r["dir"]) if b else (False, "no loss-free run")
        if r["loss"] > 0:
            same_rows.append((r, ok, detail))
        loss_rows.append([r["label"], r["framework"].upper(), r["loss"], f"{r['total']:,}",
                          "%.3f" % ratio(r["total"], b["total"]) if b else "", r["total_datagrams"],
                          r["wire_abstractions"] - r["wire_abstraction_steps"], r["wire_plans"] - r["wire_plan_steps"],
                          r["sensor_timeouts"], r["informed"], r["actor_steps"],
                          "yes" if r["reached_goal"] is True else "no", "%.1f" % r["seconds"],
                          ("yes" if ok else "**no**: " + detail) if r["loss"] > 0 else "(reference)"])
    for r, ok, detail in same_rows:
        if r["label"] == after and r["framework"] == "as":
            target(f"AS at {r['loss']} % loss ends with the loss-free run's steps, templates, bits, cost, estimate",
                   "identical" if ok else detail, "identical", ok)
    for r in runs:
        b = base.get((r["label"], r["framework"]))
        if r["label"] == after and r["framework"] == "as" and r["loss"] == 20 and b:
            q = ratio(r["total"], b["total"])
            target("AS wire bytes at 20 % loss / loss-free", "%.3f" % q, "<= 1.5 (ideal ARQ 1.25)", q <= 1.5)
    wall = []
    if args.wall and os.path.exists(args.wall):
        with open(args.wall, newline="") as f:
            wall = list(csv.DictReader(f, delimiter="\t"))
    wall_by = {}
    for w in wall:
        if w["rc"] in ("0", "4"):
            wall_by.setdefault(w["label"], []).append(float(w["seconds"]))
    if before in wall_by and after in wall_by:
        q = statistics.mean(wall_by[after]) / statistics.mean(wall_by[before])
        target("wall time of the two-process AS run, lean / reliable (mean)", "%.3f" % q, "<= 1.10", q <= 1.10)
    L.append("## Targets of issue 9\n")
    L.append(md_table(["target", "measured", "limit", "result"], tl))
    L.append("")

    # ---- before / after at every level
    for loss in sorted({r["loss"] for r in runs}):
        figs = {(r["label"], r["framework"]): r for r in runs if r["loss"] == loss}
        cmd = next((r["bench_command"] for r in runs if r["loss"] == loss), "")
        L.append(f"## Every level, {loss} % loss: AS / FI, before / after\n")
        L.append(f"`{cmd}`\n")
        L.append(levels_table(figs, labels))
        L.append("")

    L.append("## Loss: wire bytes and results against the loss-free run\n")
    L.append("'ratio' = wire bytes / the same profile and framework at 0 % loss. 'resent' = samples on the wire "
             "minus the distinct steps they carry. 'same results' compares steps.csv columns "
             f"{', '.join(STEP_COLUMNS)}, estimate.csv byte for byte and summary.json accumulated_cost with the "
             "loss-free run of the same profile and framework.\n")
    L.append(md_table(["profile", "framework", "loss %", "wire bytes", "ratio", "datagrams", "abstractions resent",
                       "plans resent", "sensor timeouts", "abstractions applied", "Actor steps", "goal", "run s",
                       "same results"], loss_rows))
    L.append("")
    cross = []
    for fw in ("as", "fi"):
        x, y = base.get((before, fw)), base.get((after, fw))
        if x and y:
            ok, detail = same_results(x["dir"], y["dir"])
            cross.append(f"- {fw.upper()}, 0 % loss, `{before}` against `{after}`: {detail}.")
    if cross:
        L.append("Across profiles:\n")
        L.extend(cross)
        L.append("")

    if wall:
        L.append("## Wall time (two-process Mars run, 0 % loss, no capture)\n")
        L.append("Alternating runs in one sitting; seconds from mapcomm-run's start to its exit.\n")
        L.append(md_table(["run", "profile", "seconds", "exit", "load average (1 min)"],
                          [[w["run"], w["label"], w["seconds"], w["rc"], w.get("load1", "")] for w in wall]))
        L.append("")
        rows = [[label, len(v), "%.3f" % statistics.mean(v), "%.3f" % statistics.median(v), "%.3f" % min(v),
                 "%.3f" % max(v)] for label, v in wall_by.items()]
        L.append(md_table(["profile", "runs", "mean s", "median s", "min s", "max s"], rows))
        turns = [[r["label"], r["framework"].upper(), "%.2f" % r["seconds"], "%.2f" % r["loop_seconds"],
                  "%.1f / %.1f" % (r["sensor_turn_ms_p50"], r["sensor_turn_ms_p90"]),
                  "%.1f / %.1f" % (r["actor_turn_ms_p50"], r["actor_turn_ms_p90"])]
                 for r in runs if r["loss"] == 0 and "sensor_turn_ms_p50" in r]
        if turns:
            L.append("\nThe same runs' loops in the captured 0 % loss benchmark (turn = from a plan datagram to the "
                     "next abstraction datagram, Sensor, or from an abstraction to the next plan, Actor; from the "
                     "capture's time stamps): the medians show what the protocol costs, the 90th percentiles what "
                     "the other processes on the host cost.\n")
            L.append(md_table(["profile", "framework", "run s", "loop s", "Sensor turn ms p50 / p90",
                               "Actor turn ms p50 / p90"], turns))
        if before in wall_by and after in wall_by:
            pairs = {}
            for w in wall:
                pairs.setdefault(w["run"], {})[w["label"]] = float(w["seconds"])
            pr = [p[after] / p[before] for p in pairs.values() if before in p and after in p]
            L.append(f"\n{after} / {before}: mean {statistics.mean(wall_by[after]) / statistics.mean(wall_by[before]):.3f}, "
                     f"median {statistics.median(wall_by[after]) / statistics.median(wall_by[before]):.3f}; per "
                     f"alternating pair: median {statistics.median(pr):.3f} (from {min(pr):.3f} to {max(pr):.3f}). "
                     f"The load average shows what else ran on the host's cores.")
        L.append("")
    L.append("The full reports (every table, the per-message breakdown, the checks): "
             + ", ".join(f"`{os.path.basename(os.path.normpath(d))}/report.md`" for d in args.bench) + ".\n")
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "report.md"), "w") as f:
        f.write("\n".join(L))
    print(f"wire_comparison: {os.path.join(args.out, 'report.md')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

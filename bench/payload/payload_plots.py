"""Plots of the payload benchmark (python3-matplotlib). Called by payload_report.py."""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SEGMENTS = [("ip_udp", "IP/UDP headers", "#7f7f7f"), ("rtps_header", "RTPS header", "#bcbd22"),
            ("info_dst", "INFO_DST", "#17becf"), ("info_ts", "INFO_TS", "#9467bd"),
            ("data_header", "DATA header", "#8c564b"), ("serialized_payload", "serialized payload (CDR)", "#2ca02c"),
            ("cdr_padding", "CDR padding", "#98df8a"), ("heartbeat", "HEARTBEAT piggy-backed", "#ff7f0e"),
            ("vendor", "vendor 0x80 (statistics)", "#d62728")]


def _template_key(t):
    if t.startswith("theta="):
        return (0, int(t.split("=")[1]))
    return (1, 0)


def make_plots(out, runs_rows, labels, parts):
    made = []
    # 1. bits per step: the paper's n and what goes on the wire for the same abstraction
    fig, ax = plt.subplots(figsize=(9, 4.8))
    colours = {"as": "#1f77b4", "fi": "#d62728"}
    styles = ["--", ":", "-."]
    drawn_bits = set()
    for run, _ in runs_rows:
        s = [r for r in run.series if r["bits"] != ""]
        if not s:
            continue
        fw = run.framework
        if fw not in drawn_bits:
            ax.step([r["step"] for r in s], [r["bits"] for r in s], where="mid", color=colours.get(fw, "k"),
                    linewidth=1.4, label=f"{fw.upper()}: paper bits n")
            drawn_bits.add(fw)
        w = [r for r in run.series if r["wire_bytes"]]
        ls = styles[labels.index(run.label) % len(styles)]
        ax.step([r["step"] for r in w], [8 * r["wire_bytes"] for r in w], where="mid", linestyle=ls,
                color=colours.get(fw, "k"), linewidth=1.0, alpha=0.8,
                label=f"{fw.upper()}: wire bits of its datagram ({run.label})")
    ax.set_yscale("log")
    ax.set_xlabel("step t")
    ax.set_ylabel("bits per step (log)")
    ax.set_title("Abstraction bits per step: AS against FI, paper bits and bits on the wire")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="center right")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "bits_per_step.png"), dpi=110)
    plt.close(fig)
    made.append(("bits_per_step.png", "bits per step, AS against FI"))

    # 2. where each abstraction message's bytes go
    bars = []
    for run, rows in runs_rows:
        ctl = [r for r in rows if r["traffic"] == "abstraction" and r["kind"] == "control" and r["aggregate"] == 0]
        allrow = [r for r in rows if r["traffic"] == "abstraction" and r["kind"] == "data" and r["aggregate"] == 1]
        msgs = allrow[0]["datagrams"] if allrow else 0
        ctl_per = (sum(r["wire_bytes"] for r in ctl) / msgs) if msgs else 0.0
        data = [r for r in rows if r["traffic"] == "abstraction" and r["kind"] == "data" and r["aggregate"] == 0
                and r["datagrams"]]
        data.sort(key=lambda r: _template_key(r["template"]))
        for r in data:
            n = r["datagrams"]
            seg = {k: r[k] / n for k, _, _ in SEGMENTS}
            seg["other"] = r["wire_bytes"] / n - sum(seg.values())
            t = r["template"].replace("theta=", "θ=")
            prefix = f"{run.label}: " if len(labels) > 1 else ""
            bars.append((f"{prefix}{run.framework.upper()} {t} ({n})", seg, ctl_per))
    if bars:
        fig, ax = plt.subplots(figsize=(max(7, 0.55 * len(bars) + 3), 5.5))
        x = range(len(bars))
        bottom = [0.0] * len(bars)
        for key, title, colour in SEGMENTS + [("other", "other submessages", "#e377c2")]:
            vals = [b[1][key] for b in bars]
            if not any(v > 0.005 for v in vals):
                continue
            ax.bar(x, vals, bottom=bottom, color=colour, label=title, width=0.7)
            bottom = [a + v for a, v in zip(bottom, vals)]
        ctl = [b[2] for b in bars]
        ax.bar(x, ctl, bottom=bottom, color="white", edgecolor="#444444", hatch="//", width=0.7,
               label="topic control per message\n(separate HEARTBEAT/ACKNACK/GAP)")
        for i, (b, c) in enumerate(zip(bottom, ctl)):
            ax.text(i, b + c + 4, f"{b:.0f}", ha="center", fontsize=7)
        ax.set_xticks(list(x))
        ax.set_xticklabels([b[0] for b in bars], fontsize=7, rotation=35, ha="right")
        ax.set_ylabel("bytes per abstraction message")
        ax.set_title("Bytes per abstraction message (mean; in brackets: messages)")
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0))
        ax.grid(True, axis="y", alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "abstraction_bytes.png"), dpi=110)
        plt.close(fig)
        made.append(("abstraction_bytes.png", "where each abstraction message's bytes go"))
    return made

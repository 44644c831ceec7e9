"""RTPS datagrams as tshark's PDML shows them: submessages, endpoint ids, the layout of DATA.

Part of the payload benchmark (payload_report.py). Python standard library only.
"""
import re
import subprocess

SM_DATA, SM_DATA_FRAG, SM_HEARTBEAT, SM_ACKNACK, SM_GAP = 0x15, 0x16, 0x07, 0x06, 0x08
SM_INFO_TS, SM_INFO_DST, SM_NACK_FRAG, SM_HB_FRAG = 0x09, 0x0E, 0x12, 0x13
SM_NAMES = {0x01: "PAD", 0x06: "ACKNACK", 0x07: "HEARTBEAT", 0x08: "GAP", 0x09: "INFO_TS", 0x0C: "INFO_SRC",
            0x0D: "INFO_REPLY_IP4", 0x0E: "INFO_DST", 0x0F: "INFO_REPLY", 0x12: "NACK_FRAG",
            0x13: "HEARTBEAT_FRAG", 0x15: "DATA", 0x16: "DATA_FRAG"}
WRITER_SIDE = (SM_DATA, SM_DATA_FRAG, SM_HEARTBEAT, SM_GAP, SM_HB_FRAG)  # submessages of a writer
READER_SIDE = (SM_ACKNACK, SM_NACK_FRAG)                                # submessages of a reader

# Builtin entity ids (RTPS 2.3 table 9.2 and Fast DDS).
BUILTIN = {
    "000100c2": "spdp", "000100c7": "spdp",
    "000003c2": "sedp", "000003c7": "sedp", "000004c2": "sedp", "000004c7": "sedp",
    "000200c2": "wlp", "000200c7": "wlp",
    "000300c3": "typelookup", "000300c4": "typelookup", "000301c3": "typelookup", "000301c4": "typelookup",
}
SEDP_WRITERS = ("000003c2", "000004c2")


def u16(b, o, le):
    return int.from_bytes(b[o:o + 2], "little" if le else "big")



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
                props = static_endpoint_properties(f)
                if props:
                    sm["static_endpoints"] = props
            d["sms"].append(sm)
    return d


def static_endpoint_properties(elem):
    """Fast DDS static discovery's endpoint properties in a DATA(p) (short format, "v1_Reduced"):
    [(kind "W" or "R", userDefinedID, entity id hex)], e.g. EDS_WA_1 = "3.3" -> ("W", 1, "00000303")."""
    out = []
    for f in elem.iter("field"):
        if f.get("name") != "rtps.property_name":
            continue
        name = f.get("show") or ""
        m = re.fullmatch(r"EDS_([WR])A_(\d+)", name)
        value = next((v.get("show") for v in f.iter("field") if v.get("name") == "rtps.property_value"), None)
        if not m or value is None:
            continue
        parts = [int(x) for x in value.split(".") if x.isdigit()]
        if not parts or len(parts) > 4:
            continue
        entity = bytes([0] * (4 - len(parts)) + parts).hex()
        out.append((m.group(1), int(m.group(2)), entity))
    return out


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


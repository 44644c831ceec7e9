#!/usr/bin/env python3
"""Reads a pcap of RTPS over UDP (dumpcap -P -i lo) and walks each datagram's submessage
chain (never guessing by offset). Used by the security system tests and measurements.

  rtps_capture.py samples PCAP        hex of every plain user sample (DATA with a CDR
                                      payload, encapsulation CDR_LE/CDR_BE, not a Hello), less
                                      its first 8 bytes (encapsulation, session id): the part a
                                      rerun with the same seed repeats byte for byte
  rtps_capture.py search PCAP HEXFILE  how many of the byte strings in HEXFILE (one a line)
                                      occur anywhere in the capture's UDP payloads
  rtps_capture.py sizes PCAP [ROLE]    the data datagrams that ROLE's participant (default
                                      sensor; found from its plain Hello) sends to user ports:
                                      count and median/mean UDP payload bytes of those carrying
                                      a user sample that is not a Hello (plain DATA or SEC_BODY)
  rtps_capture.py ipv4 PCAP           "datagrams N bytes B": the capture's IPv4/UDP packets and
                                      their IPv4 bytes (the IP header's total length: IP + UDP
                                      headers + RTPS message)
  rtps_capture.py kinds PCAP          count of each submessage kind
  rtps_capture.py endpoints PCAP      count of DATA / HEARTBEAT / ACKNACK / GAP submessages per
                                      class of the endpoint pair they name: spdp, sedp (the
                                      builtin publications and subscriptions endpoints), user
"""
import statistics
import struct
import sys

DATA, SEC_BODY, SEC_PREFIX, SEC_POSTFIX, SRTPS_PREFIX = 0x15, 0x30, 0x31, 0x32, 0x33
NAMES = {0x01: "PAD", 0x06: "ACKNACK", 0x07: "HEARTBEAT", 0x09: "INFO_TS", 0x0C: "INFO_SRC", 0x0E: "INFO_DST",
         0x15: "DATA", 0x16: "DATA_FRAG", 0x12: "NACK_FRAG", 0x13: "HEARTBEAT_FRAG", 0x08: "GAP",
         0x30: "SEC_BODY", 0x31: "SEC_PREFIX", 0x32: "SEC_POSTFIX", 0x33: "SRTPS_PREFIX", 0x34: "SRTPS_POSTFIX",
         0x80: "VENDOR_0x80"}


def udp_payloads(path):
    """Yields (udp payload bytes) of each IPv4/UDP packet of a classic pcap file."""
    for _, payload in udp_datagrams(path):
        yield payload


def udp_datagrams(path):
    """Yields (destination port, udp payload bytes) of each IPv4/UDP packet of a classic pcap file."""
    for _, port, payload in ipv4_udp_datagrams(path):
        yield port, payload


def ipv4_udp_datagrams(path):
    """Yields (IPv4 total length, destination port, udp payload bytes) of each IPv4/UDP packet of a
    classic pcap file."""
    with open(path, "rb") as f:
        head = f.read(24)
        if len(head) < 24:
            return
        magic = struct.unpack("<I", head[:4])[0]
        endian = "<" if magic in (0xA1B2C3D4, 0xA1B23C4D) else ">"
        linktype = struct.unpack(endian + "I", head[20:24])[0]
        while True:
            rec = f.read(16)
            if len(rec) < 16:
                return
            caplen = struct.unpack(endian + "IIII", rec)[2]
            frame = f.read(caplen)
            if linktype == 1:          # Ethernet (Linux lo)
                if frame[12:14] != b"\x08\x00":
                    continue
                ip = frame[14:]
            elif linktype == 113:      # Linux cooked
                ip = frame[16:]
            elif linktype == 276:      # Linux cooked v2
                ip = frame[20:]
            elif linktype in (0, 108):  # BSD loopback
                ip = frame[4:]
            elif linktype == 101:      # raw IP
                ip = frame
            else:
                raise SystemExit(f"unsupported link type {linktype}")
            if len(ip) < 20 or ip[0] >> 4 != 4 or ip[9] != 17:
                continue
            ihl = (ip[0] & 0x0F) * 4
            udp = ip[ihl:]
            yield struct.unpack(">H", ip[2:4])[0], struct.unpack(">H", udp[2:4])[0], udp[8:]


def submessages(payload):
    """Yields (id, flags, body) of an RTPS message; nothing for another protocol."""
    if len(payload) < 20 or payload[:4] != b"RTPS":
        return
    pos = 20
    while pos + 4 <= len(payload):
        sid, flags = payload[pos], payload[pos + 1]
        size = struct.unpack(("<" if flags & 1 else ">") + "H", payload[pos + 2:pos + 4])[0]
        end = len(payload) if size == 0 and sid not in (0x01, 0x09) else pos + 4 + size
        yield sid, flags, payload[pos + 4:end]
        pos = end


def data_payload(flags, body):
    """The serialized payload of a DATA submessage body, or None."""
    if not flags & 0x04 or len(body) < 20:
        return None
    e = "<" if flags & 1 else ">"
    to_qos = struct.unpack(e + "H", body[2:4])[0]
    pos = 4 + to_qos
    if flags & 0x02:  # inline QoS: a parameter list up to PID_SENTINEL
        while pos + 4 <= len(body):
            pid, plen = struct.unpack(e + "HH", body[pos:pos + 4])
            pos += 4 + plen
            if pid == 0x0001:
                break
    return body[pos:]


def is_user_cdr(sample):
    return sample is not None and len(sample) >= 8 and sample[:2] in (b"\x00\x01", b"\x00\x00")


def is_hello(sample):
    return b"actor\x00" in sample or b"sensor\x00" in sample


# Entity ids of the builtin endpoints (RTPS 2.3, table 9.2): writer / reader ids in submessages.
SPDP_ENTITIES = {bytes.fromhex("000100c2"), bytes.fromhex("000100c7")}
SEDP_ENTITIES = {bytes.fromhex(x) for x in ("000003c2", "000003c7", "000004c2", "000004c7")}


def endpoint_class(sid, body):
    """spdp / sedp / user / other for a submessage that names a reader and a writer, else None."""
    if sid in (DATA, 0x16):
        ids = body[4:8], body[8:12]
    elif sid in (0x06, 0x07, 0x08):
        ids = body[0:4], body[4:8]
    else:
        return None
    if any(i in SEDP_ENTITIES for i in ids):
        return "sedp"
    if any(i in SPDP_ENTITIES for i in ids):
        return "spdp"
    return "user" if ids[1][3] & 0xC0 == 0 or ids[0][3] & 0xC0 == 0 else "other"


def main():
    mode, path = sys.argv[1], sys.argv[2]
    if mode == "samples":
        seen = set()
        for p in udp_payloads(path):
            for sid, flags, body in submessages(p):
                s = data_payload(flags, body) if sid == DATA else None
                if is_user_cdr(s) and not is_hello(s) and len(s) > 8 + 8 and s[8:] not in seen:
                    seen.add(s[8:])
                    print(s[8:].hex())
    elif mode == "search":
        patterns = [bytes.fromhex(line.strip()) for line in open(sys.argv[3]) if line.strip()]
        blob = b"\n--\n".join(udp_payloads(path))
        print(sum(1 for x in patterns if x in blob))
    elif mode == "ipv4":
        lengths = [length for length, _, _ in ipv4_udp_datagrams(path)]
        print(f"datagrams {len(lengths)} bytes {sum(lengths)}")
    elif mode == "kinds":
        counts = {}
        for p in udp_payloads(path):
            for sid, _, _ in submessages(p):
                counts[NAMES.get(sid, hex(sid))] = counts.get(NAMES.get(sid, hex(sid)), 0) + 1
        for k, v in sorted(counts.items()):
            print(f"{k} {v}")
    elif mode == "endpoints":
        counts = {"spdp": 0, "sedp": 0, "user": 0, "other": 0}
        for p in udp_payloads(path):
            for sid, _, body in submessages(p):
                c = endpoint_class(sid, body)
                if c:
                    counts[c] += 1
        for k, v in counts.items():
            print(f"{k} {v}")
    elif mode == "sizes":
        role = (sys.argv[3] if len(sys.argv) > 3 else "sensor").encode() + b"\x00"
        datagrams = list(udp_datagrams(path))
        prefix = None
        for _, p in datagrams:  # the Hello names its role in plain text in both modes
            for sid, flags, body in submessages(p):
                s = data_payload(flags, body) if sid == DATA else None
                if is_user_cdr(s) and role in s and (b"actor\x00" in s) != (b"sensor\x00" in s):
                    prefix = p[8:20]
            if prefix:
                break
        if prefix is None:
            raise SystemExit("no Hello of that role in the capture")
        sizes = []
        for port, p in datagrams:
            # Only user traffic: Fast DDS's user unicast ports are the odd offsets of a domain's port
            # range (7400 + 250 domain + 11 + 2 participant), the discovery (metatraffic) ones even.
            if p[8:20] != prefix or (port - 7400) % 250 % 2 == 0:
                continue
            kinds = [(sid, data_payload(flags, body) if sid == DATA else None) for sid, flags, body in submessages(p)]
            plain = any(sid == DATA and is_user_cdr(s) and not is_hello(s) for sid, s in kinds)
            # An encrypted user sample (SEC_PREFIX, SEC_BODY, SEC_POSTFIX); the Hello is only signed,
            # so its DATA and HEARTBEATs stay plain between SEC_PREFIX and SEC_POSTFIX.
            secured = any(sid == SEC_BODY for sid, _ in kinds)
            if plain or secured:
                sizes.append(len(p))
        if not sizes:
            raise SystemExit("no data datagram from that participant")
        print(f"datagrams {len(sizes)} median {statistics.median(sizes)} mean {statistics.mean(sizes):.1f} "
              f"min {min(sizes)} max {max(sizes)}")
    else:
        raise SystemExit(__doc__)


if __name__ == "__main__":
    main()

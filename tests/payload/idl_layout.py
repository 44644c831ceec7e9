#!/usr/bin/env python3
"""The payload benchmark decodes samples with the layout it parses from idl/mapcomm.idl
(bench/payload/idl_cdr.py). Checks, without a network: the parser reads every struct of the IDL
and round-trips a sample of each; the data samples' CDR size is 16 + N bytes for N payload bytes
(the IDL's own claim, as tests/transport/WireCodecTest.cpp checks for the C++ side); the fields
the benchmark relies on exist; an unsupported type or an unparsable field is an error.
  usage: idl_layout.py SOURCE_DIR"""
import os
import sys
import tempfile

SRC = sys.argv[1]
sys.path.insert(0, os.path.join(SRC, "bench", "payload"))
import idl_cdr  # noqa: E402
import payload_report  # noqa: E402

bad = []
IDL = os.path.join(SRC, "idl", "mapcomm.idl")
structs = idl_cdr.parse_idl(IDL)
print("\n".join(idl_cdr.self_test(IDL)))
for topic, (cls, struct) in payload_report.TOPICS.items():
    if struct not in structs:
        bad.append(f"{topic}: struct {struct} is not in {IDL}")
    elif payload_report.LAYOUT[cls] != structs[struct]:
        bad.append(f"{cls}: the benchmark's layout is not the IDL's")
for cls in ("abstraction", "plan"):
    fields = payload_report.LAYOUT[cls]
    names = [n for _, n in fields]
    if "step" not in names or "session" not in names:
        bad.append(f"{cls}: no step / session field ({names})")
    octets = [n for t, n in fields if t == "sequence<octet>"]
    if len(octets) != 1:
        bad.append(f"{cls}: expected one octet sequence, found {octets}")
        continue
    for n in range(0, 40):
        values = {name: (bytes(n) if name in octets else 7) for _, name in fields}
        raw = idl_cdr.encode(fields, values)
        cdr, info = payload_report.decode_user_sample(cls, raw + b"\0" * (-len(raw) % 4))  # with Fast DDS's padding
        if cdr != 16 + n or len(raw) != 16 + n or info["packed_bytes"] != n or info["step"] != 7:
            bad.append(f"{cls} with {n} payload bytes: CDR {cdr} / {len(raw)} bytes, info {info}")
            break
        if cls == "abstraction" and info["bye"] != (n == 0):
            bad.append(f"abstraction with {n} payload bytes: bye = {info['bye']}")
    cdr, err = payload_report.decode_user_sample(cls, idl_cdr.encode(fields, {name: (bytes(5) if name in octets else 1)
                                                                          for _, name in fields})[:-1])
    if cdr is not None:
        bad.append(f"{cls}: a truncated sample decoded ({cdr} bytes)")
hello = [n for _, n in payload_report.LAYOUT["hello"]]
for name in ("nonce", "partner_nonce", "role", "framework"):
    if name not in hello:
        bad.append(f"Hello has no field {name}: {hello}")
for text, what in (("struct A { float128 x; };", "unsupported type"), ("struct A { uint32; };", "unparsable field"),
                   ("struct A { sequence<string> x; };", "unsupported sequence"), ("module m {};", "no struct")):
    with tempfile.NamedTemporaryFile("w", suffix=".idl", delete=False) as f:
        f.write(text)
    try:
        idl_cdr.parse_idl(f.name)
        bad.append(f"{what}: '{text}' parsed without an error")
    except ValueError as e:
        print(f"{what}: rejected ({e})")
    finally:
        os.unlink(f.name)
if bad:
    print("\n".join("FAIL: " + b for b in bad), file=sys.stderr)
    sys.exit(1)
print("the payload benchmark's sample layout is idl/mapcomm.idl's")

"""The wire types of idl/mapcomm.idl, read from the IDL itself, and a plain-CDR reader for them.

The payload benchmark decodes every captured user sample with the layout parsed here, so the
benchmark cannot drift from the IDL: a field added, removed or retyped in idl/mapcomm.idl changes
the decoder, and a type this parser does not know is an error, not a silent misreading.

Supported IDL (what mapcomm.idl uses): modules, annotations (@final, ...), `struct Name { ... };`
with fields of the types in PRIMITIVES, `string`, `sequence<octet>` and `sequence<uint32>`
(any primitive element type). Fast CDR 1.x plain CDR: each primitive aligned to its size, counted
from the byte after the 4-byte encapsulation header; a sequence or string is a uint32 length,
then its elements (a string's length includes its NUL).

Standalone use (the self-test of tests/payload): python3 idl_cdr.py idl/mapcomm.idl
prints every struct's fields and decodes a sample of each built from the layout.
"""
import re
import sys

PRIMITIVES = {"octet": 1, "uint8": 1, "int8": 1, "char": 1, "boolean": 1, "uint16": 2, "int16": 2, "short": 2,
              "unsigned short": 2, "uint32": 4, "int32": 4, "long": 4, "unsigned long": 4, "float": 4,
              "uint64": 8, "int64": 8, "long long": 8, "unsigned long long": 8, "double": 8}


def _strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def parse_idl(path):
    """{struct name: [(type, field name), ...]} of every struct in the IDL file, in order."""
    text = _strip_comments(open(path).read())
    text = re.sub(r"@\w+(\([^)]*\))?", " ", text)  # annotations
    structs = {}
    for m in re.finditer(r"\bstruct\s+(\w+)\s*\{([^}]*)\}\s*;", text):
        fields = []
        for decl in m.group(2).split(";"):
            decl = " ".join(decl.split())
            if not decl:
                continue
            fm = re.fullmatch(r"(.+?)\s*\b(\w+)", decl)
            if not fm:
                raise ValueError(f"{path}: struct {m.group(1)}: cannot parse the field '{decl}'")
            ftype = re.sub(r"\s*([<>])\s*", r"\1", fm.group(1).strip())
            check_type(ftype, f"{path}: struct {m.group(1)}, field {fm.group(2)}")
            fields.append((ftype, fm.group(2)))
        structs[m.group(1)] = fields
    if not structs:
        raise ValueError(f"{path}: no struct found")
    return structs


def check_type(ftype, where):
    if ftype in PRIMITIVES or ftype == "string":
        return
    sm = re.fullmatch(r"sequence<(.+)>", ftype)
    if sm and sm.group(1) in PRIMITIVES:
        return
    raise ValueError(f"{where}: type '{ftype}' is not supported by bench/payload/idl_cdr.py")


class CdrReader:
    """Walks plain (final) CDR after the 4-byte encapsulation header (Fast CDR 1.x alignment)."""

    def __init__(self, payload):
        if len(payload) < 4:
            raise ValueError("no encapsulation header")
        self.b = payload[4:]
        self.le = payload[1] in (1, 3)  # CDR_LE, PL_CDR_LE
        self.o = 0

    def _take(self, n, al):
        self.o = (self.o + al - 1) // al * al
        if self.o + n > len(self.b):
            raise ValueError("truncated")
        v = self.b[self.o:self.o + n]
        self.o += n
        return v

    def uint(self, n):
        return int.from_bytes(self._take(n, n), "little" if self.le else "big")

    def value(self, ftype):
        if ftype in PRIMITIVES:
            return self.uint(PRIMITIVES[ftype])
        count = self.uint(4)
        if ftype == "string":
            return self._take(count, 1).rstrip(b"\0").decode("utf-8", "replace")
        elem = ftype[len("sequence<"):-1]
        if PRIMITIVES[elem] == 1:
            return bytes(self._take(count, 1))
        return [self.uint(PRIMITIVES[elem]) for _ in range(count)]

    def size(self):
        return 4 + self.o  # with the encapsulation header, as serializedSize() counts it


def _decode(r, fields):
    values = {name: r.value(ftype) for ftype, name in fields}
    return r.size(), values


def decode_sample(fields, payload):
    """(cdr_size, values) for a sample with this layout, or (None, error text)."""
    try:
        return _decode(CdrReader(payload), fields)
    except (ValueError, KeyError) as e:
        return None, str(e)


def encode(fields, values):
    """Plain CDR, little endian, with the encapsulation header: the inverse of decode_sample."""
    out = bytearray()

    def put(n, v):
        while len(out) % n:
            out.append(0)
        out.extend(int(v).to_bytes(n, "little"))
    for ftype, name in fields:
        v = values[name]
        if ftype in PRIMITIVES:
            put(PRIMITIVES[ftype], v)
        elif ftype == "string":
            raw = v.encode() + b"\0"
            put(4, len(raw))
            out.extend(raw)
        else:
            n = PRIMITIVES[ftype[len("sequence<"):-1]]
            put(4, len(v))
            for x in v:
                put(n, x)
    return bytes([0, 1, 0, 0]) + bytes(out)


def self_test(path):
    """Round-trips one sample of every struct; returns the lines it prints."""
    lines = []
    for name, fields in parse_idl(path).items():
        sample = {}
        for i, (ftype, fname) in enumerate(fields):
            if ftype == "string":
                sample[fname] = "x" * (i + 1)
            elif ftype in PRIMITIVES:
                sample[fname] = (i + 1) % (1 << (8 * PRIMITIVES[ftype]))
            else:
                sample[fname] = bytes(range(i + 3)) if PRIMITIVES[ftype[9:-1]] == 1 else list(range(i + 3))
        raw = encode(fields, sample)
        size, back = decode_sample(fields, raw)
        if size != len(raw) or back != sample:
            raise AssertionError(f"{name}: round trip failed: {sample} -> {back} ({size} of {len(raw)} bytes)")
        lines.append(f"{name}: " + ", ".join(f"{t} {f}" for t, f in fields) + f"; sample of {len(raw)} CDR bytes ok")
    return lines


if __name__ == "__main__":
    print("\n".join(self_test(sys.argv[1] if len(sys.argv) > 1 else "idl/mapcomm.idl")))

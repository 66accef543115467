#!/usr/bin/env python3
"""topspin-tm: decode a Topspin downlink (CCSDS space packets back to back, e.g. tm.bin).

  topspin-tm decode tm.bin --csv [--packet NAME] [-o FILE]
      one CSV row per packet: index, apid, seq, service, subtype, msg_count, dest_id, t_us,
      packet (definition name or "unknown"), id, data_len, crc_ok, then either `params`
      ("name=value" pairs separated by spaces) or, with --packet NAME, one column per parameter
      of that packet (only its packets are written).
  topspin-tm decode tm.bin --summary
      packets per definition, CRC errors, sequence gaps per APID.
Exit status: 0, 1 when a packet is malformed or a CRC fails, 2 usage.
The definitions come from tools/tmtc/packets.yaml (docs/ground.md)."""
import argparse
import csv
import os
import struct
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tmtc  # noqa: E402


class Packet:
    __slots__ = ("index", "apid", "seq", "service", "subtype", "msg_count", "dest_id", "t_us",
                 "defn", "id", "data", "crc_ok", "raw")


def split(buf):
    """Yield the raw packets of a downlink; raises ValueError on a truncated one."""
    k = 0
    while k < len(buf):
        if len(buf) - k < tmtc.PRIMARY:
            raise ValueError(f"offset {k}: {len(buf) - k} bytes left, shorter than a header")
        n = tmtc.PRIMARY + 1 + struct.unpack_from(">H", buf, k + 4)[0]
        if k + n > len(buf):
            raise ValueError(f"offset {k}: packet of {n} bytes runs past the end")
        yield buf[k:k + n]
        k += n


def decode(buf, table=None):
    table = table or tmtc.Table()
    by_key = table.tm_by_key()
    for i, raw in enumerate(split(buf)):
        p = Packet()
        p.index, p.raw = i, raw
        w0, w1 = struct.unpack_from(">HH", raw, 0)
        p.apid, p.seq = w0 & 0x7FF, w1 & 0x3FFF
        if (w0 >> 11) != 1 or len(raw) < tmtc.TM_HDR + 2:
            raise ValueError(f"packet {i}: not a TM packet with a secondary header")
        p.service, p.subtype = raw[7], raw[8]
        p.msg_count, p.dest_id = struct.unpack_from(">HH", raw, 9)
        coarse = struct.unpack_from(">I", raw, 13)[0]
        fine = int.from_bytes(raw[17:20], "big")
        p.t_us = tmtc.cuc_to_us(coarse, fine)
        p.crc_ok = tmtc.crc16(raw[:-2]) == struct.unpack_from(">H", raw, len(raw) - 2)[0]
        body = raw[tmtc.TM_HDR:-2]
        p.id = struct.unpack_from(">H", body, 0)[0] if len(body) >= 2 else None
        d = by_key.get((p.apid, p.service, p.subtype, p.id, len(body) - 2)) or \
            by_key.get((p.apid, p.service, p.subtype, None, len(body)))
        if d is None:  # a definition of another length (values() then gives None)
            d = next((t for k, t in by_key.items() if k[:3] == (p.apid, p.service, p.subtype)
                      and k[3] in (p.id, None)), None)
        p.defn = d
        if d is not None and d.id is None:
            p.id = None
        p.data = body[2:] if d is not None and d.id is not None else body
        yield p


def values(p):
    if p.defn is None or len(p.data) != p.defn.data_len:
        return None
    return p.defn.decode(p.data)


def fmt(v):
    return repr(v) if isinstance(v, float) else str(v)


def cmd_decode(a):
    buf = open(a.file, "rb").read()
    table = tmtc.Table()
    out = open(a.output, "w", newline="") if a.output else sys.stdout
    bad = 0
    if a.summary:
        counts, last, gaps = {}, {}, {}
        for p in decode(buf, table):
            name = p.defn.name if p.defn else "unknown"
            counts[name] = counts.get(name, 0) + 1
            bad += not p.crc_ok
            if p.apid in last and (last[p.apid] + 1) % 16384 != p.seq:
                gaps[p.apid] = gaps.get(p.apid, 0) + 1
            last[p.apid] = p.seq
        for k in sorted(counts):
            print(f"{k}={counts[k]}", file=out)
        print(f"crc_errors={bad}", file=out)
        print(f"sequence_gaps={sum(gaps.values())}", file=out)
        return 1 if bad else 0
    w = csv.writer(out, lineterminator="\n")
    fixed = ["index", "apid", "seq", "service", "subtype", "msg_count", "dest_id", "t_us",
             "packet", "id", "data_len", "crc_ok"]
    sel = None
    if a.packet:
        sel = {t.name: t for t in table.tm}.get(a.packet)
        if sel is None:
            print(f"topspin-tm: --packet {a.packet}: not in packets.yaml", file=sys.stderr)
            return 2
        w.writerow(fixed + [n for n, _ in sel.params])
    else:
        w.writerow(fixed + ["params"])
    for p in decode(buf, table):
        bad += not p.crc_ok
        if sel is not None and p.defn is not sel:
            continue
        row = [p.index, p.apid, p.seq, p.service, p.subtype, p.msg_count, p.dest_id, p.t_us,
               p.defn.name if p.defn else "unknown", "" if p.id is None else p.id, len(p.data),
               int(p.crc_ok)]
        vals = values(p)
        if sel is not None:
            row += [fmt(v) for _, v in vals] if vals else [""] * len(sel.params)
        else:
            row.append(" ".join(f"{n}={fmt(v)}" for n, v in vals) if vals else p.data.hex())
        w.writerow(row)
    return 1 if bad else 0


def main(argv=None):
    ap = argparse.ArgumentParser(prog="topspin-tm", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    d = sub.add_parser("decode", help="decode a downlink file")
    d.add_argument("file")
    g = d.add_mutually_exclusive_group(required=True)
    g.add_argument("--csv", action="store_true", help="per-packet CSV")
    g.add_argument("--summary", action="store_true", help="counts, CRC errors, sequence gaps")
    d.add_argument("--packet", help="only this packet definition, one column per parameter")
    d.add_argument("-o", "--output", help="write to FILE (default stdout)")
    a = ap.parse_args(argv)
    try:
        return cmd_decode(a)
    except (OSError, ValueError) as e:
        print(f"topspin-tm: {a.file}: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())

"""The packet definition table (tools/tmtc/packets.yaml) as Python objects, shared by the
generator (gen.py), the downlink decoder (topspin_tm.py) and the tests."""
import math
import os
import struct

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
TABLE = os.path.join(HERE, "packets.yaml")

# type -> (struct code, bytes, XTCE kind)
TYPES = {
    "u8": ("B", 1), "u16": ("H", 2), "u32": ("I", 4), "i8": ("b", 1), "i64": ("q", 8),
    "f32": ("f", 4), "f64": ("d", 8), "cuc": ("7s", 7),
}
PRIMARY = 6
TM_SEC = 14
TC_SEC = 5
TM_HDR = PRIMARY + TM_SEC
TAI58_MINUS_TT2000_US = 1325419167816000


def field_param(name):
    return name.replace(".", "_")


class TmDef:
    def __init__(self, d, index):
        self.name = d["name"]
        self.type = d["type"]
        self.subtype = d["subtype"]
        self.apid = d["apid"]
        self.service, self.msg_subtype = d["service"]
        self.id = d.get("id")
        self.doc = d.get("doc", "")
        self.params = [tuple(p) for p in d.get("params", [])]
        self.index = index
        self.app = d.get("app")
        for n, t in self.params:
            if t not in TYPES:
                raise ValueError(f"packets.yaml: tm {self.name}: param {n}: type {t} unknown")

    @property
    def data_len(self):
        return sum(TYPES[t][1] for _, t in self.params)

    @property
    def fmt(self):
        return ">" + "".join(TYPES[t][0] for _, t in self.params)

    def decode(self, data):
        """Source data after the ID -> list of (name, value)."""
        vals = [cuc_to_us(int.from_bytes(v[:4], "big"), int.from_bytes(v[4:], "big"))
                if t == "cuc" else v for v, (_, t) in zip(struct.unpack(self.fmt, data), self.params)]
        return list(zip([n for n, _ in self.params], vals))


class TcDef:
    def __init__(self, d):
        self.name = d["name"]
        self.apid = d["apid"]
        self.service, self.subtype = d["service"]
        self.args = [tuple(a) for a in d.get("args", [])]
        self.doc = d.get("doc", "")
        self.variable = any(t in ("bytes",) for _, t in self.args)
        self.min_data = d.get("min_data")  # shortest application data, when below the args'

    @property
    def min_len(self):
        if self.min_data is not None:
            return self.min_data
        return sum(7 if t == "cuc" else TYPES[t][1] for _, t in self.args if t != "bytes")


SCALES = {"deg2rad": math.pi / 180.0}


# ST[20] value types on the wire -> (wire code of pus_gen.h, struct code); stored types -> code
PARAM_TYPES = {"f64": (0, "d"), "u8": (1, "B"), "bool": (1, "B"), "enum": (1, "B")}
PARAM_STORES = {"f64": 0, "u8": 1, "u32": 2, "bool": 3}
PARAM_STORE_BYTES = {"f64": 8, "u8": 1, "u32": 4, "bool": 1}


class ParamDef:
    """One ST[20] parameter: wire value (`type`, `unit`) * scale = the stored field (`store`)."""

    def __init__(self, d):
        self.id = d["id"]
        self.name = d["name"]
        self.app = d["app"]
        self.field = d["field"]
        self.unit = d.get("unit", "")
        self.type = d.get("type", "f64")
        self.store = d.get("store", {"f64": "f64", "u8": "u8", "bool": "bool"}.get(self.type))
        self.values = dict(d.get("values", {}))
        sc = d.get("scale", 1.0)
        self.scale_name = sc if isinstance(sc, str) else None
        self.scale = SCALES[sc] if isinstance(sc, str) else float(sc)
        self.min = float(d["min"])
        self.max = float(d["max"])
        self.doc = d.get("doc", "")

    @property
    def integer(self):
        return self.type != "f64"

    @property
    def wire_fmt(self):
        return PARAM_TYPES[self.type][1]


class Table:
    def __init__(self, path=TABLE):
        with open(path) as f:
            y = yaml.safe_load(f)
        self.mission = y["mission"]
        self.families = {int(k): v for k, v in y["mission"]["tc_apid_families"].items()}
        self.tm = [TmDef(d, i) for i, d in enumerate(y["tm"])]
        self.app_hk = []
        for a in y["app_hk"]:
            params = [(field_param(f), "f64") for f in a["fields"]]
            d = {"name": f"{a['app']}_fields", "type": a["type"], "subtype": a["subtype"],
                 "apid": a["apid"], "service": [3, 25], "id": a["id"], "app": a["app"],
                 "doc": f"{a['app']} application telemetry fields (fsw.csv columns)",
                 "params": [list(p) for p in params]}
            t = TmDef(d, len(self.tm))
            t.fields = list(a["fields"])
            self.tm.append(t)
            self.app_hk.append(t)
        self.tc = [TcDef(d) for d in y["tc"]]
        self.param_structs = y.get("param_structs", {})
        self.params = [ParamDef(d) for d in y.get("parameters", [])]
        self.check()

    def check(self):
        seen, keys, names = {}, set(), set()
        for t in self.tm:
            k = (t.type, t.subtype)
            if k in seen:
                raise ValueError(f"packets.yaml: tm {t.name}: type/subtype {k} used twice")
            seen[k] = t
            k2 = (t.apid, t.service, t.msg_subtype, t.id, t.data_len)
            if k2 in keys:
                raise ValueError(f"packets.yaml: tm {t.name}: apid/service/id/length {k2} used twice")
            keys.add(k2)
            if t.name in names:
                raise ValueError(f"packets.yaml: tm name {t.name} used twice")
            names.add(t.name)
            if not 0 <= t.apid < 0x7FF:
                raise ValueError(f"packets.yaml: tm {t.name}: apid 0..0x7FE")
            if (t.service in (3, 5)) != (t.id is not None):
                raise ValueError(f"packets.yaml: tm {t.name}: ST[03]/ST[05] need an id, others none")
        ptypes = {}
        for t in self.tm:
            for n, ty in t.params:
                if ptypes.setdefault(n, ty) != ty:
                    raise ValueError(f"packets.yaml: parameter {n} has two types")
        tck = set()
        for c in self.tc:
            k = (c.apid, c.service, c.subtype)
            if k in tck:
                raise ValueError(f"packets.yaml: tc {c.name}: {k} used twice")
            tck.add(k)
            if c.apid not in self.families:
                raise ValueError(f"packets.yaml: tc {c.name}: apid {c.apid:#x} not in tc_apid_families")

        pid, pname = set(), set()
        for p in self.params:
            where = f"packets.yaml: parameter {p.name}"
            if not 0 < p.id <= 0xFFFF or p.id in pid:
                raise ValueError(f"{where}: id {p.id} used twice or outside 1..65535")
            if p.name in pname or "." not in p.name:
                raise ValueError(f"{where}: name used twice or not <module>.<key>")
            if p.app not in self.param_structs:
                raise ValueError(f"{where}: app {p.app} not in param_structs")
            if not (math.isfinite(p.min) and math.isfinite(p.max) and p.min <= p.max and p.scale > 0):
                raise ValueError(f"{where}: needs finite min <= max and scale > 0")
            if p.scale_name not in (None, "deg2rad") or (p.scale_name is None and p.scale != 1.0):
                raise ValueError(f"{where}: scale 1 or deg2rad (the flight table has a flag)")
            if p.type not in PARAM_TYPES or p.store not in PARAM_STORES:
                raise ValueError(f"{where}: type {p.type} / store {p.store}: type one of "
                                 f"{', '.join(PARAM_TYPES)}, store one of {', '.join(PARAM_STORES)}")
            if p.integer and (p.scale != 1.0 or p.store == "f64" or p.min != int(p.min) or
                              p.max != int(p.max) or p.min < 0 or p.max > 255):
                raise ValueError(f"{where}: an integer type needs an integer store, scale 1 and "
                                 "integer min/max within 0 .. 255")
            if (p.type == "f64") != (p.store == "f64"):
                raise ValueError(f"{where}: f64 values are stored as f64 only")
            if p.type == "bool" and (p.min, p.max) != (0, 1):
                raise ValueError(f"{where}: bool needs min 0, max 1")
            if (p.type == "enum") != bool(p.values) or (p.values and sorted(p.values.values()) !=
                                                        list(range(int(p.min), int(p.max) + 1))):
                raise ValueError(f"{where}: enum needs values numbered min .. max (and only enum)")
            pid.add(p.id)
            pname.add(p.name)

    def tm_apids(self):
        return sorted({t.apid for t in self.tm})

    def tm_by_key(self):
        """(apid, service, subtype, id, source data bytes after the ID) -> definition."""
        return {(t.apid, t.service, t.msg_subtype, t.id, t.data_len): t for t in self.tm}

    def param_by_id(self):
        return {p.id: p for p in self.params}

    def tc_by_name(self):
        return {c.name: c for c in self.tc}

    def opcode(self, c):
        return (self.families[c.apid] << 8) | c.subtype if c.service == 128 else 0


def cuc_to_us(coarse, fine):
    """CUC 4+3 (TAI since 1958) -> onboard TT microseconds since J2000 (exact for whole us)."""
    us = coarse * 1000000 + (fine * 1000000 + (1 << 24) - 1) // (1 << 24)
    return us - TAI58_MINUS_TT2000_US


def us_to_cuc(t_us):
    tai = t_us + TAI58_MINUS_TT2000_US
    coarse, rem = divmod(tai, 1000000)
    return coarse, (rem << 24) // 1000000


def crc16(data, crc=0xFFFF):
    for b in data:
        crc ^= b << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) & 0xFFFF if crc & 0x8000 else (crc << 1) & 0xFFFF
    return crc

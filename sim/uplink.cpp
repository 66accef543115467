// [uplink] telecommands of a scenario (sim/uplink.hpp).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "uplink.hpp"

extern "C" {
#include "topspin/pus.h"
}

namespace tsim
{

namespace
{

bool parse_hex_bytes(const std::string &hex, ts_tc_t &tc)
{
    if (hex == "-")
        return true;
    if (hex.size() % 2 != 0 || hex.size() / 2 > TS_TC_MAX_DATA)
        return false;
    for (size_t i = 0; i < hex.size(); i += 2) {
        char *end = nullptr;
        const std::string byte = hex.substr(i, 2);
        const unsigned long v = std::strtoul(byte.c_str(), &end, 16);
        if (*end != '\0' || !std::isxdigit(static_cast<unsigned char>(byte[0])))
            return false;
        tc.data[tc.len++] = static_cast<uint8_t>(v);
    }
    return true;
}

bool parse_number(const std::string &s, double &v)
{
    char *end = nullptr;
    v = std::strtod(s.c_str(), &end);
    return !s.empty() && *end == '\0' && std::isfinite(v);
}

Uplink parse_one(const Scenario::TextEntry &e, ts_time_us_t t0_us)
{
    const std::string where = e.origin + ": key 'uplink." + e.key + "': ";
    std::istringstream in(e.value);
    std::vector<std::string> w;
    for (std::string t; in >> t;)
        w.push_back(t);
    Uplink u;
    u.key = e.key;
    if (w.size() < 2 || w.size() > 4)
        throw ConfigError(where + "expected 'SEND_S OPCODE [DATA_HEX|-] [@TAG_S]', got '" +
                          e.value + "'");
    if (!parse_number(w[0], u.send_s) || u.send_s < 0.0)
        throw ConfigError(where + "bad send time '" + w[0] + "' (seconds >= 0)");
    char *end = nullptr;
    const unsigned long op = std::strtoul(w[1].c_str(), &end, 0);
    if (*end != '\0' || op > 0xFFFFu)
        throw ConfigError(where + "bad opcode '" + w[1] + "' (0..0xFFFF)");
    u.tc.opcode = static_cast<uint16_t>(op);
    size_t k = 2;
    if (k < w.size() && w[k][0] != '@' && !parse_hex_bytes(w[k++], u.tc))
        throw ConfigError(where + "bad data '" + w[k - 1] + "' (hex bytes, at most " +
                          std::to_string(TS_TC_MAX_DATA) + ", or -)");
    if (k < w.size()) {
        double tag = 0.0;
        if (w[k][0] != '@' || !parse_number(w[k].substr(1), tag) || k + 1 != w.size())
            throw ConfigError(where + "bad time tag '" + w[k] + "' (@seconds after the epoch)");
        u.timetag = true;
        u.tc.t_us = t0_us + static_cast<ts_time_us_t>(std::llround(tag * 1e6));
    }
    return u;
}

} // namespace

std::vector<Uplink> parse_uplinks(const Scenario &sc, ts_time_us_t t0_us)
{
    std::vector<Uplink> out;
    for (const auto &e : sc.text_entries("uplink"))
        out.push_back(parse_one(e, t0_us));
    std::stable_sort(out.begin(), out.end(),
                     [](const Uplink &a, const Uplink &b) { return a.send_s < b.send_s; });
    return out;
}

std::vector<uint8_t> UplinkPackets::encode(uint16_t apid, uint8_t service, uint8_t subtype,
                                           const uint8_t *data, size_t len)
{
    uint16_t &seq = seq_[apid];
    std::vector<uint8_t> p(TS_PUS_TC_MAX_BYTES);
    p.resize(ts_pus_tc_encode(p.data(), p.size(), apid, seq, service, subtype, kSourceId, data, len));
    seq = static_cast<uint16_t>((seq + 1u) & TS_PUS_SEQ_MASK);
    return p;
}

std::vector<uint8_t> UplinkPackets::packet(const ts_tc_t &tc, bool timetag)
{
    const ts_pus_tc_def_t *d = ts_pus_tc_opcode_def(tc.opcode);
    const unsigned family = tc.opcode >> 8;
    const uint16_t apid =
        d ? d->apid : static_cast<uint16_t>(family == 0u ? 0x010u : (family << 4) & 0x7FFu);
    std::vector<uint8_t> m = encode(apid, 128, static_cast<uint8_t>(tc.opcode & 0xFFu), tc.data,
                                    tc.len);
    if (!timetag)
        return m;
    std::vector<uint8_t> ins(TS_PUS_CUC_BYTES);
    ts_pus_cuc_put(ins.data(), tc.t_us);
    ins.insert(ins.end(), m.begin(), m.end());
    return encode(TS_PUS_APID_TC_00, 11, 4, ins.data(), ins.size());
}

} // namespace tsim

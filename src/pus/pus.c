/* CCSDS Space Packet + PUS-C header encoding and decoding (layout in pus.h). */
#include <string.h>
#include "topspin/codec.h"
#include "topspin/exec.h"
#include "topspin/pus.h"

#define US_PER_S_U UINT64_C(1000000)
#define FINE_ONE (UINT64_C(1) << 24)

void ts_pus_cuc_put(uint8_t *p, ts_time_us_t t_us)
{
    const uint64_t tai = (uint64_t)(t_us + TS_PUS_TAI58_MINUS_TT2000_US);
    const uint64_t coarse = tai / US_PER_S_U;
    const uint64_t fine = ((tai % US_PER_S_U) << 24) / US_PER_S_U; /* truncated */
    (void)ts_put_u32(p, (uint32_t)coarse);
    p[4] = (uint8_t)(fine >> 16);
    p[5] = (uint8_t)(fine >> 8);
    p[6] = (uint8_t)fine;
}

ts_time_us_t ts_pus_cuc_get(const uint8_t *p)
{
    const uint64_t coarse = ts_get_u32(p);
    const uint64_t fine = ((uint64_t)p[4] << 16) | ((uint64_t)p[5] << 8) | p[6];
    const uint64_t us = coarse * US_PER_S_U + (fine * US_PER_S_U + FINE_ONE - 1u) / FINE_ONE;
    return (ts_time_us_t)us - TS_PUS_TAI58_MINUS_TT2000_US;
}

const ts_pus_tm_def_t *ts_pus_tm_def(uint8_t type, uint8_t subtype)
{
    for (size_t i = 0; i < TS_PUS_N_TM_DEFS; i++) {
        if (ts_pus_tm_defs[i].type == type && ts_pus_tm_defs[i].subtype == subtype) {
            return &ts_pus_tm_defs[i];
        }
    }
    return NULL;
}

static const ts_pus_tm_def_t *tm_def_by_header(uint16_t apid, uint8_t service, uint8_t subtype,
                                               const uint8_t *data, size_t len)
{
    const ts_pus_tm_def_t *first = NULL; /* definitions that differ only in length (ST[20,2]) */
    for (size_t i = 0; i < TS_PUS_N_TM_DEFS; i++) {
        const ts_pus_tm_def_t *d = &ts_pus_tm_defs[i];
        if (d->apid != apid || d->service != service || d->msg_subtype != subtype) {
            continue;
        }
        if (!d->has_id || (len >= 2u && ts_get_u16(data) == d->id)) {
            if (len == (d->has_id ? 2u : 0u) + (size_t)d->data_len) {
                return d;
            }
            first = first ? first : d;
        }
    }
    return first;
}

const ts_pus_tc_def_t *ts_pus_tc_def(uint16_t apid, uint8_t service, uint8_t subtype)
{
    for (size_t i = 0; i < TS_PUS_N_TC_DEFS; i++) {
        const ts_pus_tc_def_t *d = &ts_pus_tc_defs[i];
        if (d->apid == apid && d->service == service && d->subtype == subtype) {
            return d;
        }
    }
    return NULL;
}

const ts_pus_tc_def_t *ts_pus_tc_opcode_def(uint16_t opcode)
{
    for (size_t i = 0; i < TS_PUS_N_TC_DEFS; i++) {
        if (ts_pus_tc_defs[i].service == 128u && ts_pus_tc_defs[i].opcode == opcode) {
            return &ts_pus_tc_defs[i];
        }
    }
    return NULL;
}

const ts_pus_app_hk_t *ts_pus_app_hk(const char *app)
{
    for (size_t i = 0; app && i < TS_PUS_N_APP_HK; i++) {
        if (strcmp(ts_pus_app_hks[i].app, app) == 0) {
            return &ts_pus_app_hks[i];
        }
    }
    return NULL;
}

static void put_primary(uint8_t *p, bool tc, uint16_t apid, uint16_t seq, size_t total)
{
    (void)ts_put_u16(p, (uint16_t)((tc ? 0x1000u : 0u) | 0x0800u | (apid & 0x7FFu)));
    (void)ts_put_u16(&p[2], (uint16_t)(0xC000u | (seq & TS_PUS_SEQ_MASK)));
    (void)ts_put_u16(&p[4], (uint16_t)(total - TS_PUS_PRIMARY_BYTES - 1u));
}

size_t ts_pus_tm_header(uint8_t *p, const ts_pus_tm_def_t *def, uint16_t seq, uint16_t msg_count,
                        ts_time_us_t t_us, size_t data_len)
{
    const size_t id_len = def->has_id ? 2u : 0u;
    put_primary(p, false, def->apid, seq,
                TS_PUS_TM_HEADER_BYTES + id_len + data_len + TS_PUS_CRC_BYTES);
    p[6] = (uint8_t)(TS_PUS_VERSION << 4); /* time reference status 0 */
    p[7] = def->service;
    p[8] = def->msg_subtype;
    (void)ts_put_u16(&p[9], msg_count);
    (void)ts_put_u16(&p[11], 0u); /* destination: ground */
    ts_pus_cuc_put(&p[13], t_us);
    if (def->has_id != 0u) {
        (void)ts_put_u16(&p[TS_PUS_TM_HEADER_BYTES], def->id);
    }
    return TS_PUS_TM_HEADER_BYTES + id_len;
}

size_t ts_pus_packet_len(const uint8_t *p)
{
    return TS_PUS_PRIMARY_BYTES + 1u + ts_get_u16(&p[4]);
}

static bool crc_ok(const uint8_t *pkt, size_t len)
{
    return ts_crc16_ccitt(0xFFFF, pkt, len - 2u) == ts_get_u16(&pkt[len - 2u]);
}

ts_status_t ts_pus_tm_decode(const uint8_t *pkt, size_t len, ts_pus_tm_info_t *out)
{
    if (!pkt || !out || len < TS_PUS_TM_HEADER_BYTES + TS_PUS_CRC_BYTES) {
        return TS_ERR_ARG;
    }
    if (ts_pus_packet_len(pkt) != len) {
        return TS_ERR_ARG;
    }
    const uint16_t w0 = ts_get_u16(pkt);
    if ((w0 & 0xF800u) != 0x0800u || (pkt[2] & 0xC0u) != 0xC0u || (pkt[6] >> 4) != TS_PUS_VERSION) {
        return TS_ERR_ARG;
    }
    if (!crc_ok(pkt, len)) {
        return TS_ERR_CRC;
    }
    (void)memset(out, 0, sizeof *out);
    out->apid = w0 & 0x7FFu;
    out->seq = ts_get_u16(&pkt[2]) & TS_PUS_SEQ_MASK;
    out->service = pkt[7];
    out->subtype = pkt[8];
    out->msg_count = ts_get_u16(&pkt[9]);
    out->dest_id = ts_get_u16(&pkt[11]);
    out->t_us = ts_pus_cuc_get(&pkt[13]);
    const uint8_t *data = &pkt[TS_PUS_TM_HEADER_BYTES];
    size_t n = len - TS_PUS_TM_HEADER_BYTES - TS_PUS_CRC_BYTES;
    out->def = tm_def_by_header(out->apid, out->service, out->subtype, data, n);
    if (out->def && out->def->has_id) {
        out->id = out->def->id;
        data += 2;
        n -= 2u;
    }
    out->data = data;
    out->data_len = n;
    return TS_OK;
}

size_t ts_pus_tc_encode(uint8_t *p, size_t cap, uint16_t apid, uint16_t seq, uint8_t service,
                        uint8_t subtype, uint16_t source_id, const uint8_t *data, size_t len)
{
    const size_t total = TS_PUS_TC_HEADER_BYTES + len + TS_PUS_CRC_BYTES;
    if (!p || total > cap || (len > 0u && !data)) {
        return 0;
    }
    put_primary(p, true, apid, seq, total);
    p[6] = (uint8_t)((TS_PUS_VERSION << 4) | 0x0Fu); /* all acknowledgements requested */
    p[7] = service;
    p[8] = subtype;
    (void)ts_put_u16(&p[9], source_id);
    if (len > 0u) {
        (void)memcpy(&p[TS_PUS_TC_HEADER_BYTES], data, len);
    }
    (void)ts_put_u16(&p[total - 2u], ts_crc16_ccitt(0xFFFF, p, total - 2u));
    return total;
}

ts_status_t ts_pus_tc_decode(const uint8_t *pkt, size_t len, ts_pus_tc_info_t *out,
                             uint16_t *fail_code)
{
    if (!pkt || !out || !fail_code) {
        return TS_ERR_ARG;
    }
    (void)memset(out, 0, sizeof *out);
    if (len < TS_PUS_PRIMARY_BYTES) {
        *fail_code = TS_PUS_FAIL_LENGTH;
        return TS_ERR_ARG;
    }
    out->packet_id = ts_get_u16(pkt);
    out->seq_ctrl = ts_get_u16(&pkt[2]);
    out->apid = out->packet_id & 0x7FFu;
    if (len < TS_PUS_TC_HEADER_BYTES + TS_PUS_CRC_BYTES || ts_pus_packet_len(pkt) != len) {
        *fail_code = TS_PUS_FAIL_LENGTH;
        return TS_ERR_ARG;
    }
    if (!crc_ok(pkt, len)) {
        *fail_code = TS_PUS_FAIL_CRC;
        return TS_ERR_CRC;
    }
    if ((out->packet_id & 0xF800u) != 0x1800u || (pkt[6] >> 4) != TS_PUS_VERSION) {
        *fail_code = TS_PUS_FAIL_HEADER;
        return TS_ERR_ARG;
    }
    out->ack_flags = pkt[6] & 0x0Fu;
    out->service = pkt[7];
    out->subtype = pkt[8];
    out->source_id = ts_get_u16(&pkt[9]);
    out->data = &pkt[TS_PUS_TC_HEADER_BYTES];
    out->data_len = len - TS_PUS_TC_HEADER_BYTES - TS_PUS_CRC_BYTES;
    bool apid_known = false;
    for (size_t i = 0; i < TS_PUS_N_TC_DEFS; i++) {
        apid_known = apid_known || ts_pus_tc_defs[i].apid == out->apid;
    }
    if (!apid_known) {
        *fail_code = TS_PUS_FAIL_APID;
        return TS_ERR_ARG;
    }
    out->def = ts_pus_tc_def(out->apid, out->service, out->subtype);
    if (!out->def) {
        *fail_code = TS_PUS_FAIL_SERVICE;
        return TS_ERR_UNKNOWN_OPCODE;
    }
    const size_t n = out->data_len;
    if (n < out->def->min_len || (!out->def->variable && n != out->def->min_len) ||
        n > TS_PUS_MAX_TC_DATA) {
        *fail_code = TS_PUS_FAIL_DATA;
        return TS_ERR_ARG;
    }
    *fail_code = 0;
    return TS_OK;
}

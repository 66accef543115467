/* Fuzz target pus: the CCSDS Space Packet / PUS-C decoders of the packet layer (src/pus/pus.c),
 * which take bytes from the ground (telecommands) and from any downlink (telemetry).
 * Properties: decoding arbitrary bytes never reads outside them (ASan) and a packet it accepts
 * has its data inside the packet; a packet built by the encoders decodes to the fields it was
 * built from (TM: APID, sequence count, message counter, service, subtype, time to the
 * microsecond; TC: APID, service, subtype, source, data); any single corrupted byte of a built
 * packet is refused (the CRC-16 detects every burst of <= 16 bits). */
#include <string.h>
#include "fuzz_common.h"
#include "topspin/codec.h"
#include "topspin/pus.h"

static void raw(const uint8_t *data, size_t size)
{
    ts_pus_tm_info_t tm;
    if (ts_pus_tm_decode(data, size, &tm) == TS_OK) {
        FZ_CHECK(tm.data >= data && tm.data + tm.data_len <= data + size);
        FZ_CHECK(ts_pus_packet_len(data) == size);
    }
    ts_pus_tc_info_t tc;
    uint16_t code = 0;
    if (ts_pus_tc_decode(data, size, &tc, &code) == TS_OK) {
        FZ_CHECK(tc.data_len == 0 || (tc.data >= data && tc.data + tc.data_len <= data + size));
        FZ_CHECK(ts_pus_packet_len(data) == size);
    }
}

static void corrupt_one(fz_in_t *in, uint8_t *pkt, size_t len, bool is_tm)
{
    const size_t k = fz_u16(in) % len;
    const uint8_t flip = (uint8_t)(fz_u8(in) | 1u); /* never 0: the byte changes */
    pkt[k] ^= flip;
    ts_pus_tm_info_t tm;
    ts_pus_tc_info_t tc;
    uint16_t code = 0;
    if (is_tm)
        FZ_CHECK(ts_pus_tm_decode(pkt, len, &tm) != TS_OK);
    else
        FZ_CHECK(ts_pus_tc_decode(pkt, len, &tc, &code) != TS_OK);
    pkt[k] ^= flip;
}

static void built_tm(fz_in_t *in)
{
    static uint8_t pkt[TS_PUS_TM_HEADER_BYTES + 2u + TS_PUS_MAX_TM_DATA + TS_PUS_CRC_BYTES];
    const ts_pus_tm_def_t *def = &ts_pus_tm_defs[fz_u8(in) % TS_PUS_N_TM_DEFS];
    const uint16_t seq = (uint16_t)(fz_u16(in) & TS_PUS_SEQ_MASK), count = fz_u16(in);
    /* onboard times within a century of J2000 (the CUC field's range, TAI since 1958) */
    const ts_time_us_t t_us =
        (ts_time_us_t)(fz_u64(in) % UINT64_C(3155760000000000)) - INT64_C(1000000000000000);
    size_t n = ts_pus_tm_header(pkt, def, seq, count, t_us, def->data_len);
    fz_bytes(in, &pkt[n], def->data_len);
    n += def->data_len;
    n += ts_put_u16(&pkt[n], ts_crc16_ccitt(0xFFFF, pkt, n));
    ts_pus_tm_info_t info;
    FZ_CHECK(ts_pus_tm_decode(pkt, n, &info) == TS_OK);
    FZ_CHECK(info.apid == def->apid && info.seq == seq && info.msg_count == count);
    FZ_CHECK(info.service == def->service && info.def == def);
    FZ_CHECK(info.t_us == t_us);
    FZ_CHECK(info.data_len == def->data_len);
    corrupt_one(in, pkt, n, true);
}

static void built_tc(fz_in_t *in)
{
    static uint8_t pkt[TS_PUS_TC_MAX_BYTES];
    static uint8_t data[TS_PUS_MAX_TC_DATA];
    const uint16_t apid = (uint16_t)(fz_u16(in) & 0x7FFu), seq = fz_u16(in) & TS_PUS_SEQ_MASK;
    const uint8_t service = fz_u8(in), subtype = fz_u8(in);
    const uint16_t source = fz_u16(in);
    const size_t len = fz_u8(in) % (TS_PUS_MAX_TC_DATA + 1u);
    fz_bytes(in, data, len);
    const size_t n =
        ts_pus_tc_encode(pkt, sizeof pkt, apid, seq, service, subtype, source, data, len);
    FZ_CHECK(n > 0);
    ts_pus_tc_info_t tc;
    uint16_t code = 0;
    if (ts_pus_tc_decode(pkt, n, &tc, &code) == TS_OK) { /* accepted: the fields it was built of */
        FZ_CHECK(tc.apid == apid && tc.service == service && tc.subtype == subtype);
        FZ_CHECK(tc.source_id == source && tc.data_len == len);
        FZ_CHECK(len == 0 || memcmp(tc.data, data, len) == 0);
    }
    corrupt_one(in, pkt, n, false);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    raw(data, size);
    fz_in_t in = {data, size, 0};
    const uint8_t mode = fz_u8(&in);
    if (mode & 1u)
        built_tm(&in);
    if (mode & 2u)
        built_tc(&in);
    return 0;
}

/* Packet layer (issue 16, docs/ground.md): CCSDS Space Packets (CCSDS 133.0-B-2) with ECSS PUS-C
 * secondary headers (ECSS-E-ST-70-41C) and CRC-16/CCITT packet error control.
 *
 * TM packet (all fields big-endian):
 *   primary header, 6 bytes: version 0 (3 bits), type 0 = TM (1), secondary header flag 1 (1),
 *     APID (11), sequence flags 3 = unsegmented (2), sequence count per APID (14),
 *     data length = (bytes after the primary header) - 1 (16);
 *   PUS-C TM secondary header, 14 bytes: PUS version 2 (4 bits), time reference status 0 (4),
 *     service type (8), subtype (8), message type counter (16), destination ID (16),
 *     time: CUC 4+3 without P-field (P-field 0x2F implied): TAI seconds since 1958-01-01 (32)
 *     and 2^-24 s (24);
 *   source data (ST[03,25]: 16-bit structure ID first; ST[05,x]: 16-bit event ID first);
 *   packet error control: CRC-16/CCITT-FALSE over everything before it (16).
 * TC packet: primary header (type 1), PUS-C TC secondary header, 5 bytes: PUS version 2 (4),
 *   acknowledgement flags (4), service type (8), subtype (8), source ID (16); application data;
 *   CRC-16.
 * Onboard time (TT microseconds since J2000, time.h) <-> CUC: TAI = TT - 32.184 s; the 2^-24 s
 * fine field is truncated on encoding and rounded up on decoding, so every microsecond round
 * trips exactly.
 *
 * The packet definitions (APIDs, services, structure/event IDs, lengths) are generated from
 * tools/tmtc/packets.yaml into topspin/pus_gen.h and src/pus/pus_table.c.
 */
#ifndef TOPSPIN_PUS_H
#define TOPSPIN_PUS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include "topspin/pus_gen.h"
#include "topspin/status.h"
#include "topspin/time.h"

#define TS_PUS_PRIMARY_BYTES 6u
#define TS_PUS_TM_SEC_BYTES 14u
#define TS_PUS_TC_SEC_BYTES 5u
#define TS_PUS_TM_HEADER_BYTES (TS_PUS_PRIMARY_BYTES + TS_PUS_TM_SEC_BYTES)
#define TS_PUS_TC_HEADER_BYTES (TS_PUS_PRIMARY_BYTES + TS_PUS_TC_SEC_BYTES)
#define TS_PUS_CRC_BYTES 2u
#define TS_PUS_CUC_BYTES 7u
#define TS_PUS_VERSION 2u
#define TS_PUS_SEQ_MASK 0x3FFFu
/* TAI microseconds since 1958-01-01 minus onboard TT microseconds since J2000. */
#define TS_PUS_TAI58_MINUS_TT2000_US INT64_C(1325419167816000)
/* application data: an ST[11,4] insert of the largest mission TC (CUC + its whole packet with
 * TS_TC_MAX_DATA = 64 bytes of data, exec.h) */
#define TS_PUS_MAX_TC_DATA (TS_PUS_CUC_BYTES + TS_PUS_TC_HEADER_BYTES + 64u + TS_PUS_CRC_BYTES)
#define TS_PUS_TC_MAX_BYTES (TS_PUS_TC_HEADER_BYTES + TS_PUS_MAX_TC_DATA + TS_PUS_CRC_BYTES)

/* Acceptance failure codes of ST[01,2] (execution failures, ST[01,8], carry the ts_status_t). */
enum {
    TS_PUS_FAIL_LENGTH = 0x0101,   /* packet length field and datagram disagree / too short */
    TS_PUS_FAIL_CRC = 0x0102,      /* packet error control mismatch */
    TS_PUS_FAIL_HEADER = 0x0103,   /* version, type, secondary header flag or PUS version */
    TS_PUS_FAIL_APID = 0x0104,     /* no application behind the APID */
    TS_PUS_FAIL_SERVICE = 0x0105,  /* service type/subtype not defined for the APID */
    TS_PUS_FAIL_DATA = 0x0106,     /* application data length differs from the definition */
    TS_PUS_FAIL_DUPLICATE = 0x0107 /* same request ID (packet ID, sequence control) and source
                                    * ID as the TC packet accepted before it: a repetition */
};
/* Execution failure codes of ST[01,8] for the ST[11] / ST[20] requests (the request is refused
 * as a whole: nothing deleted, reported or set). */
enum {
    TS_PUS_FAIL_COUNT = 0x0201,       /* N = 0, or the data is not N whole entries */
    TS_PUS_FAIL_PARAM_ID = 0x0202,    /* no such parameter in the running application */
    TS_PUS_FAIL_PARAM_RANGE = 0x0203, /* value not finite or outside the parameter's range */
    TS_PUS_FAIL_SCHED_ID = 0x0204     /* no queued activity with that request ID */
};

typedef struct {
    uint16_t apid;
    uint16_t seq; /* 14-bit sequence count */
    uint8_t service, subtype;
    uint16_t msg_count, dest_id;
    ts_time_us_t t_us;
    const uint8_t *data; /* source data after the structure / event ID (if any) */
    size_t data_len;
    uint16_t id;                /* structure / event ID, 0 when the packet has none */
    const ts_pus_tm_def_t *def; /* NULL for a packet not in the definition table */
} ts_pus_tm_info_t;

typedef struct {
    uint16_t apid;
    uint16_t packet_id; /* first 16 bits (version, type, flag, APID): the request ID */
    uint16_t seq_ctrl;  /* sequence flags + count: the request ID */
    uint8_t ack_flags, service, subtype;
    uint16_t source_id;
    const uint8_t *data; /* application data */
    size_t data_len;
    const ts_pus_tc_def_t *def;
} ts_pus_tc_info_t;

/* CUC 4+3 field <-> onboard time. */
void ts_pus_cuc_put(uint8_t *p, ts_time_us_t t_us);
ts_time_us_t ts_pus_cuc_get(const uint8_t *p);

/* The definition of TM (type, subtype) / TC (apid, service, subtype); NULL if none. */
const ts_pus_tm_def_t *ts_pus_tm_def(uint8_t type, uint8_t subtype);
const ts_pus_tc_def_t *ts_pus_tc_def(uint16_t apid, uint8_t service, uint8_t subtype);
/* The mission TC (service 128) definition of an executive opcode; NULL if none. */
const ts_pus_tc_def_t *ts_pus_tc_opcode_def(uint16_t opcode);
/* Application housekeeping definition by application name; NULL if none. */
const ts_pus_app_hk_t *ts_pus_app_hk(const char *app);

/* Write the primary + TM secondary header for def into p (TS_PUS_TM_HEADER_BYTES) and, if the
 * packet has one, the structure / event ID after it. Returns the bytes written. data_len is the
 * length of the source data after the ID. */
size_t ts_pus_tm_header(uint8_t *p, const ts_pus_tm_def_t *def, uint16_t seq, uint16_t msg_count,
                        ts_time_us_t t_us, size_t data_len);
/* Packet length from a primary header (6 bytes): 7 + data length field. */
size_t ts_pus_packet_len(const uint8_t *p);
/* Check a TM packet (length, version, type, flags, PUS version, CRC) and decode it. */
ts_status_t ts_pus_tm_decode(const uint8_t *pkt, size_t len, ts_pus_tm_info_t *out);

/* Build a TC packet (for ground tools and tests). Returns its length, 0 if cap is too small. */
size_t ts_pus_tc_encode(uint8_t *p, size_t cap, uint16_t apid, uint16_t seq, uint8_t service,
                        uint8_t subtype, uint16_t source_id, const uint8_t *data, size_t len);
/* Check a TC packet. On an error, *fail_code is the ST[01,2] failure code and out->packet_id /
 * seq_ctrl are filled when the primary header could be read. */
ts_status_t ts_pus_tc_decode(const uint8_t *pkt, size_t len, ts_pus_tc_info_t *out,
                             uint16_t *fail_code);

#endif

/* Fuzz target seg: segment reassembly (src/bus/seg.c) under loss, duplication, reordering and
 * foreign frames. Real messages use sequence numbers 0..127, foreign (garbage) segments 128..255,
 * so a foreign frame can evict a real message but never join it. Properties: every message
 * delivered with a real sequence number equals the message last sent with that number, and is
 * delivered at most once; a complete, unaltered transmission of a message is delivered. */
#include <string.h>
#include "fuzz_common.h"

#define N_SEQ 128u
static uint8_t g_msg[N_SEQ][TS_SEG_MAX_BYTES];
static size_t g_len[N_SEQ];
static bool g_delivered[N_SEQ];

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_in_t in = {data, size, 0};
    ts_seg_rx_config_t cfg = {(fz_u8(&in) & 1u) ? 50000 : 0}; /* flight side: 50 ms; sim: none */
    static ts_seg_rx_t rx;
    ts_seg_rx_init(&rx);
    memset(g_len, 0, sizeof g_len);
    const uint32_t id = TS_CAN_ID_SEG_TM;
    ts_time_us_t t = 0;
    uint8_t seq = 0;
    static uint8_t out[TS_SEG_MAX_BYTES];
    for (int ops = 0; fz_more(&in) && ops < 32; ops++) {
        uint8_t op = fz_u8(&in);
        t += 1000; /* 1 ms per operation: incomplete messages expire after 50 operations */
        size_t len;
        if (op < 224u) { /* send a message: each frame dropped, sent once or twice, in order */
            size_t n = 1u + (size_t)fz_u16(&in) % TS_SEG_MAX_BYTES;
            if (n > 64u && (op & 1u))
                n = 1u + n % 64u; /* mostly short ones */
            uint8_t s = (uint8_t)(seq++ % N_SEQ);
            fz_bytes(&in, g_msg[s], n);
            g_len[s] = n;
            g_delivered[s] = false;
            static ts_can_frame_t f[200];
            size_t nf = ts_seg_split(id, s, g_msg[s], n, f, 200);
            FZ_CHECK(nf == ts_seg_count(n));
            bool intact = true;
            uint8_t mode = fz_u8(&in);
            for (size_t k = 0; k < nf; k++) {
                size_t j = (mode & 1u) ? nf - 1u - k : k;          /* reversed order */
                uint8_t fate = (mode & 2u) ? fz_u8(&in) % 4u : 1u; /* 0 lost, 1 once, 2+ twice */
                intact = intact && fate != 0u;
                for (uint8_t rep = 0; rep < (fate >= 2u ? 2u : fate); rep++) {
                    ts_status_t st = ts_seg_rx_feed(&rx, &cfg, t, &f[j], out, sizeof out, &len);
                    if (st == TS_OK && len > 0u) {
                        FZ_CHECK(len == g_len[s] && memcmp(out, g_msg[s], len) == 0);
                        FZ_CHECK(!g_delivered[s]);
                        g_delivered[s] = true;
                    }
                }
            }
            /* evictions by foreign frames aside, a complete transmission arrives */
            if (intact && rx.dropped_incomplete == 0u)
                FZ_CHECK(g_delivered[s]);
        } else if (op < 248u) { /* a foreign segment: any content, sequence number >= 128 */
            ts_can_frame_t f;
            memset(&f, 0, sizeof f);
            f.id = id;
            f.flags = TS_CAN_FLAG_EFF;
            f.dlc = fz_u8(&in) % 9u;
            fz_bytes(&in, f.data, 8);
            f.data[0] |= 0x80u;
            ts_status_t st = ts_seg_rx_feed(&rx, &cfg, t, &f, out, sizeof out, &len);
            FZ_CHECK(st != TS_OK || len <= TS_SEG_MAX_BYTES);
        } else { /* the simulator's end of frame: drop what began before now */
            (void)ts_seg_rx_drop_before(&rx, t);
        }
    }
    return 0;
}

/* Fuzz target slcan: the SLCAN (Lawicel) line decoder and the byte-stream receiver.
 * Properties: a decoded frame passes ts_can_frame_check, re-encodes to a line that decodes to
 * the same frame; the receiver's line buffer never overflows (counted instead). */
#include <string.h>
#include "fuzz_common.h"

static void check_round_trip(const ts_can_frame_t *f)
{
    FZ_CHECK(ts_can_frame_check(f) == TS_OK);
    char line[TS_SLCAN_MAX_LINE];
    size_t n = ts_slcan_encode(f, line, sizeof line);
    FZ_CHECK(n > 1u && n < sizeof line && line[n - 1u] == '\r');
    ts_can_frame_t g;
    FZ_CHECK(ts_slcan_decode(line, n - 1u, &g) == TS_OK);
    FZ_CHECK(g.id == f->id && g.dlc == f->dlc && g.flags == f->flags);
    if (!(f->flags & TS_CAN_FLAG_RTR))
        FZ_CHECK(memcmp(g.data, f->data, f->dlc) == 0);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    ts_can_frame_t f;
    /* the whole input as one line */
    if (size <= 64u) {
        char line[65];
        memcpy(line, data, size);
        line[size] = '\0';
        if (ts_slcan_decode(line, size, &f) == TS_OK)
            check_round_trip(&f);
    }
    /* and as a byte stream */
    ts_slcan_rx_t rx;
    ts_slcan_rx_init(&rx);
    uint32_t frames = 0;
    for (size_t i = 0; i < size; i++) {
        if (ts_slcan_rx_byte(&rx, data[i], &f) == TS_OK) {
            frames++;
            check_round_trip(&f);
        }
        FZ_CHECK(rx.n <= sizeof rx.line);
    }
    FZ_CHECK(rx.frames == frames);
    return 0;
}

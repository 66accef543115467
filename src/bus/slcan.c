/* SLCAN (Lawicel CAN232/CANUSB ASCII protocol) line codec, shared by the host transports and the
 * target UART. Data frames: "tIIIL<data>\r" (11-bit) and "TIIIIIIIIL<data>\r" (29-bit), remote
 * frames "r"/"R" without data; identifiers and data in upper-case hex (lower case accepted).
 * Lines starting with any other letter are adapter commands (O open, C close, S6 bit rate, V
 * version, ...): they are skipped and counted, as are malformed lines. */
#include <string.h>
#include "topspin/bus.h"

static const char HEX[] = "0123456789ABCDEF";

int ts_hex_digit(char c)
{
    if (c >= '0' && c <= '9') {
        return c - '0';
    }
    if (c >= 'A' && c <= 'F') {
        return c - 'A' + 10;
    }
    if (c >= 'a' && c <= 'f') {
        return c - 'a' + 10;
    }
    return -1;
}

static void put_hex(char *out, uint32_t v, unsigned digits)
{
    for (unsigned k = 0; k < digits; k++) {
        const unsigned i = digits - 1u - k;
        out[i] = HEX[v & 0xFu];
        v >>= 4;
    }
}

size_t ts_slcan_encode(const ts_can_frame_t *f, char *out, size_t cap)
{
    if (!f || !out || ts_can_frame_check(f) != TS_OK) {
        return 0;
    }
    bool eff = (f->flags & TS_CAN_FLAG_EFF) != 0u, rtr = (f->flags & TS_CAN_FLAG_RTR) != 0u;
    unsigned id_digits = 3u;
    if (eff) {
        id_digits = 8u;
    }
    size_t n = 1u + id_digits + 1u + (rtr ? 0u : 2u * f->dlc) + 1u;
    if (cap < n + 1u) {
        return 0;
    }
    static const char KIND[2][2] = {{'t', 'T'}, {'r', 'R'}}; /* [rtr][eff] */
    out[0] = KIND[rtr][eff];
    put_hex(&out[1], f->id, id_digits);
    out[1u + id_digits] = HEX[f->dlc];
    size_t k = 2u + (size_t)id_digits;
    for (unsigned i = 0; !rtr && i < f->dlc; i++, k += 2u) {
        put_hex(&out[k], f->data[i], 2u);
    }
    out[k++] = '\r';
    out[k] = '\0';
    return k;
}

static ts_status_t parse_hex(const char *s, size_t n, uint32_t *v)
{
    uint32_t x = 0;
    for (size_t i = 0; i < n; i++) {
        int h = ts_hex_digit(s[i]);
        if (h < 0) {
            return TS_ERR_ARG;
        }
        x = (x << 4) | (uint32_t)h;
    }
    *v = x;
    return TS_OK;
}

ts_status_t ts_slcan_decode(const char *line, size_t n, ts_can_frame_t *f)
{
    if (!line || !f || n == 0u) {
        return TS_ERR_ARG;
    }
    char k = line[0];
    if (k != 't' && k != 'T' && k != 'r' && k != 'R') {
        return TS_ERR_EMPTY;
    }
    bool eff = k == 'T' || k == 'R', rtr = k == 'r' || k == 'R';
    size_t id_digits = 3u;
    if (eff) {
        id_digits = 8u;
    }
    uint32_t id, dlc;
    if (n < 2u + id_digits || parse_hex(&line[1], id_digits, &id) != TS_OK ||
        parse_hex(&line[1u + id_digits], 1u, &dlc) != TS_OK || dlc > 8u) {
        return TS_ERR_ARG;
    }
    size_t want = 2u + id_digits + (rtr ? 0u : 2u * dlc);
    /* a 4-digit timestamp may follow when the adapter has them enabled (Z1) */
    if (n != want && n != want + 4u) {
        return TS_ERR_ARG;
    }
    ts_can_frame_t g;
    (void)memset(&g, 0, sizeof g);
    g.id = id;
    g.dlc = (uint8_t)dlc;
    g.flags = (uint8_t)((eff ? TS_CAN_FLAG_EFF : 0u) | (rtr ? TS_CAN_FLAG_RTR : 0u));
    for (size_t i = 0; !rtr && i < dlc; i++) {
        uint32_t b;
        if (parse_hex(&line[2u + id_digits + 2u * i], 2u, &b) != TS_OK) {
            return TS_ERR_ARG;
        }
        g.data[i] = (uint8_t)b;
    }
    if (ts_can_frame_check(&g) != TS_OK) {
        return TS_ERR_ARG;
    }
    *f = g;
    return TS_OK;
}

void ts_slcan_rx_init(ts_slcan_rx_t *rx)
{
    if (rx != NULL) {
        (void)memset(rx, 0, sizeof *rx);
    }
}

ts_status_t ts_slcan_rx_byte(ts_slcan_rx_t *rx, uint8_t c, ts_can_frame_t *f)
{
    if (!rx || !f) {
        return TS_ERR_ARG;
    }
    if (c == (uint8_t)'\n' && rx->n == 0u) {
        return TS_ERR_EMPTY; /* tolerate CR LF line ends */
    }
    if (c != (uint8_t)'\r' && c != (uint8_t)'\n') {
        if (rx->n < sizeof rx->line) {
            rx->line[rx->n++] = (char)c;
        } else {
            rx->overflow = true;
        }
        return TS_ERR_EMPTY;
    }
    size_t n = rx->n;
    bool over = rx->overflow;
    rx->n = 0;
    rx->overflow = false;
    if (n == 0u) {
        return TS_ERR_EMPTY;
    }
    ts_status_t st = over ? TS_ERR_ARG : ts_slcan_decode(rx->line, n, f);
    if (st == TS_OK) {
        rx->frames++;
        return TS_OK;
    }
    if (st == TS_ERR_EMPTY) {
        rx->commands++;
    } else {
        rx->errors++;
    }
    return TS_ERR_EMPTY;
}

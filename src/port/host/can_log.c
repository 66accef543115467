/* candump log format ("(1700000000.123456) vcan0 01000010#0011223344556677"), the format of
 * can-utils candump -l / -L and canplayer: writer, parser, replay transport, recording tap. */
#include <inttypes.h>
#include <string.h>
#include "topspin/port_host.h"

int ts_canlog_write(FILE *fp, int64_t t_us, const char *iface, const ts_can_frame_t *f)
{
    if (!fp || !f || ts_can_frame_check(f) != TS_OK) {
        return -1;
    }
    char id[12];
    if ((f->flags & TS_CAN_FLAG_EFF) != 0) {
        (void)snprintf(id, sizeof id, "%08" PRIX32, f->id);
    } else {
        (void)snprintf(id, sizeof id, "%03" PRIX32, f->id);
    }
    int n = fprintf(fp, "(%" PRId64 ".%06" PRId64 ") %s %s#", t_us / 1000000, t_us % 1000000,
                    iface ? iface : "can0", id);
    if ((f->flags & TS_CAN_FLAG_RTR) != 0) {
        n += fprintf(fp, "R");
    } else {
        for (unsigned i = 0; i < f->dlc; i++) {
            n += fprintf(fp, "%02X", f->data[i]);
        }
    }
    n += fprintf(fp, "\n");
    return n;
}

static ts_status_t parse_frame(const char *p, ts_can_frame_t *f)
{
    const char *hash = strchr(p, '#');
    if (!hash) {
        return TS_ERR_ARG;
    }
    size_t nid = (size_t)(hash - p);
    if (nid != 3u && nid != 8u) {
        return TS_ERR_ARG;
    }
    (void)memset(f, 0, sizeof *f);
    for (size_t i = 0; i < nid; i++) {
        int h = ts_hex_digit(p[i]);
        if (h < 0) {
            return TS_ERR_ARG;
        }
        f->id = (f->id << 4) | (uint32_t)h;
    }
    f->flags = nid == 8u ? TS_CAN_FLAG_EFF : 0u;
    const char *d = hash + 1;
    if (*d == 'R') {
        f->flags |= TS_CAN_FLAG_RTR;
        return ts_can_frame_check(f);
    }
    while (ts_hex_digit(d[0]) >= 0 && ts_hex_digit(d[1]) >= 0 && f->dlc < 8u) {
        const uint32_t hi = (uint32_t)ts_hex_digit(d[0]), lo = (uint32_t)ts_hex_digit(d[1]);
        f->data[f->dlc++] = (uint8_t)((hi * 16u) + lo);
        d += 2;
    }
    if (*d && *d != '\n' && *d != '\r' && *d != ' ') {
        return TS_ERR_ARG;
    }
    return ts_can_frame_check(f);
}

ts_status_t ts_canlog_parse(const char *line, int64_t *t_us, char *iface, size_t iface_cap,
                            ts_can_frame_t *f)
{
    if (!line || !f) {
        return TS_ERR_ARG;
    }
    long long sec, usec;
    char ifn[32], fr[64];
    /* seconds: 0 .. 9.2e12 (t_us fits int64; issue 15: a larger value overflowed) */
    if (sscanf(line, " (%lld.%lld) %31s %63s", &sec, &usec, ifn, fr) != 4 || usec < 0 ||
        usec > 999999 || sec < 0 || sec > INT64_MAX / 1000000 - 1) {
        return TS_ERR_ARG;
    }
    if (t_us != NULL) {
        *t_us = (int64_t)sec * 1000000 + usec;
    }
    if (iface && iface_cap) {
        (void)strncpy(iface, ifn, iface_cap - 1u);
        iface[iface_cap - 1u] = '\0';
    }
    return parse_frame(fr, f);
}

static ts_status_t reader_send(void *ctx, const ts_can_frame_t *f)
{
    (void)f;
    ((ts_canlog_reader_t *)ctx)->stats.tx_frames++;
    return TS_OK;
}

static ts_status_t reader_recv(void *ctx, ts_can_frame_t *f, int64_t timeout_us)
{
    ts_canlog_reader_t *r = (ts_canlog_reader_t *)ctx;
    char line[256];
    (void)timeout_us;
    while (fgets(line, sizeof line, r->fp) != NULL) {
        if (ts_canlog_parse(line, NULL, NULL, 0, f) == TS_OK) {
            r->stats.rx_frames++;
            return TS_OK;
        }
        r->stats.rx_errors++;
    }
    r->stats.timeouts++;
    return TS_ERR_EMPTY;
}

ts_can_transport_t ts_canlog_reader_transport(ts_canlog_reader_t *r, FILE *fp)
{
    (void)memset(r, 0, sizeof *r);
    r->fp = fp;
    ts_can_transport_t t = {r, reader_send, reader_recv, &r->stats};
    return t;
}

static ts_status_t tap_send(void *ctx, const ts_can_frame_t *f)
{
    ts_canlog_tap_t *t = (ts_canlog_tap_t *)ctx;
    ts_status_t st = t->inner.send(t->inner.ctx, f);
    if (st == TS_OK) {
        (void)ts_canlog_write(t->fp, ts_host_realtime_us(), t->iface, f);
    }
    return st;
}

static ts_status_t tap_recv(void *ctx, ts_can_frame_t *f, int64_t timeout_us)
{
    ts_canlog_tap_t *t = (ts_canlog_tap_t *)ctx;
    ts_status_t st = t->inner.recv(t->inner.ctx, f, timeout_us);
    if (st == TS_OK) {
        (void)ts_canlog_write(t->fp, ts_host_realtime_us(), t->iface, f);
    }
    return st;
}

ts_can_transport_t ts_canlog_tap_transport(ts_canlog_tap_t *t, ts_can_transport_t inner, FILE *fp,
                                           const char *iface)
{
    t->inner = inner;
    t->fp = fp;
    t->iface = iface ? iface : "can0";
    ts_can_transport_t out = {t, tap_send, tap_recv, inner.stats};
    return out;
}

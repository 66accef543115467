/* Bulk SLCAN link over semihosting host files (include/topspin/port_shlink.h, docs/pil.md). */
#include <string.h>
#include "topspin/port_shlink.h"

enum { SYS_OPEN = 0x01, SYS_WRITE = 0x05, SYS_READ = 0x06, SYS_GET_CMDLINE = 0x15 };

static uint32_t sh_call(uint32_t op, volatile uint32_t *blk)
{
    register uint32_t r0 __asm("r0") = op;
    register volatile uint32_t *r1 __asm("r1") = blk;
    __asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

ts_status_t tsp_cmdline(char *buf, size_t cap)
{
    if (!buf || cap < 2u) {
        return TS_ERR_ARG;
    }
    volatile uint32_t blk[2] = {(uint32_t)(uintptr_t)buf, (uint32_t)(cap - 1u)};
    (void)memset(buf, 0, cap);
    if (sh_call(SYS_GET_CMDLINE, blk) != 0u) {
        return TS_ERR_STATE;
    }
    buf[cap - 1u] = '\0';
    return TS_OK;
}

static int32_t sh_open(const char *path, uint32_t mode)
{
    volatile uint32_t blk[3] = {(uint32_t)(uintptr_t)path, mode, (uint32_t)strlen(path)};
    return (int32_t)sh_call(SYS_OPEN, blk);
}

ts_status_t tsp_shlink_open(tsp_shlink_t *l, const char *rx_path, const char *tx_path)
{
    if (!l || !rx_path || !tx_path) {
        return TS_ERR_ARG;
    }
    (void)memset(l, 0, sizeof *l);
    ts_slcan_rx_init(&l->rx);
    l->rx_fd = sh_open(rx_path, 1u); /* "rb" */
    l->tx_fd = sh_open(tx_path, 5u); /* "wb" */
    l->closed = l->rx_fd < 0 || l->tx_fd < 0;
    return l->closed ? TS_ERR_STATE : TS_OK;
}

void tsp_shlink_flush(tsp_shlink_t *l)
{
    uint32_t done = 0;
    while (!l->closed && done < l->tx_len) {
        volatile uint32_t blk[3] = {(uint32_t)l->tx_fd, (uint32_t)(uintptr_t)&l->tx_buf[done],
                                    l->tx_len - done};
        const uint32_t left = sh_call(SYS_WRITE, blk); /* bytes not written */
        l->writes++;
        if (left >= l->tx_len - done) {
            l->closed = true;
        } else {
            done = l->tx_len - left;
        }
    }
    l->tx_len = 0;
}

static ts_status_t link_send(void *ctx, const ts_can_frame_t *f)
{
    tsp_shlink_t *l = (tsp_shlink_t *)ctx;
    char line[TS_SLCAN_MAX_LINE];
    size_t n = ts_slcan_encode(f, line, sizeof line);
    if (n == 0u) {
        l->stats.tx_errors++;
        return TS_ERR_ARG;
    }
    if (l->tx_len + n > sizeof l->tx_buf) {
        tsp_shlink_flush(l);
    }
    if (l->closed) {
        l->stats.dropped++;
        return TS_ERR_FULL;
    }
    (void)memcpy(&l->tx_buf[l->tx_len], line, n);
    l->tx_len += (uint32_t)n;
    l->stats.tx_frames++;
    return TS_OK;
}

static ts_status_t link_recv(void *ctx, ts_can_frame_t *f, int64_t timeout_us)
{
    tsp_shlink_t *l = (tsp_shlink_t *)ctx;
    (void)timeout_us;
    for (;;) {
        while (l->rx_pos < l->rx_len) {
            if (ts_slcan_rx_byte(&l->rx, l->rx_buf[l->rx_pos++], f) == TS_OK) {
                l->stats.rx_frames++;
                return TS_OK;
            }
        }
        tsp_shlink_flush(
            l); /* everything of this frame goes out before waiting for the next input */
        if (l->closed) {
            return TS_ERR_STATE;
        }
        volatile uint32_t blk[3] = {(uint32_t)l->rx_fd, (uint32_t)(uintptr_t)l->rx_buf,
                                    (uint32_t)sizeof l->rx_buf};
        const uint32_t left = sh_call(SYS_READ, blk); /* bytes not read; all: end of file */
        l->reads++;
        if (left >= sizeof l->rx_buf) {
            l->closed = true;
            return TS_ERR_STATE;
        }
        l->rx_pos = 0;
        l->rx_len = (uint32_t)sizeof l->rx_buf - left;
    }
}

ts_can_transport_t tsp_shlink_transport(tsp_shlink_t *l)
{
    ts_can_transport_t t = {l, link_send, link_recv, &l->stats};
    return t;
}

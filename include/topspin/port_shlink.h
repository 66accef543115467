/* Bulk host link of the PIL image (docs/pil.md): the same SLCAN (Lawicel ASCII) byte stream as on
 * UART0, carried by semihosting SYS_READ / SYS_WRITE on two host FIFOs instead of the CMSDK UART,
 * whose QEMU model moves one received byte per emulator main-loop iteration (~40 us per byte
 * here). tools/pil.py bridges the FIFOs to the simulator's SLCAN Unix socket.
 * Platform code (src/port/cortex-m): no heap, no interrupts. */
#ifndef TOPSPIN_PORT_SHLINK_H
#define TOPSPIN_PORT_SHLINK_H

#include <stdbool.h>
#include "topspin/bus.h"

#define TSP_SHLINK_RX_BYTES 128u
#define TSP_SHLINK_TX_BYTES 256u

typedef struct {
    int32_t rx_fd, tx_fd;
    ts_slcan_rx_t rx;
    ts_can_stats_t stats;
    uint32_t rx_len, rx_pos, tx_len;
    uint32_t reads, writes; /* semihosting calls made */
    bool closed;            /* the host closed the link, or a call failed */
    uint8_t rx_buf[TSP_SHLINK_RX_BYTES];
    char tx_buf[TSP_SHLINK_TX_BYTES];
} tsp_shlink_t;

/* The image's command line (SYS_GET_CMDLINE, "-semihosting-config ...,arg=..." words separated by
 * spaces) into buf; TS_ERR_STATE when the host gives none. */
ts_status_t tsp_cmdline(char *buf, size_t cap);
/* Open the host FIFOs (receive path, transmit path). */
ts_status_t tsp_shlink_open(tsp_shlink_t *l, const char *rx_path, const char *tx_path);
/* SLCAN transport on the link. Frames sent are buffered and written in one call when the buffer
 * is full or before the next receive blocks (one write per lockstep frame). A receive waits until
 * bytes arrive (the timeout is not used: the host side detects a silent target); TS_ERR_STATE once
 * the host closed the link. */
ts_can_transport_t tsp_shlink_transport(tsp_shlink_t *l);
/* Write out the buffered frames now. */
void tsp_shlink_flush(tsp_shlink_t *l);

#endif

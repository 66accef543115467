/* CMSDK APB UART0 of the QEMU mps2 boards (0x40004000) carrying SLCAN (Lawicel ASCII) frames:
 * the CAN transport of the flight image in processor-in-the-loop runs (QEMU -serial chardev).
 * Platform code (src/port/cortex-m): polled, no interrupts, no heap. */
#ifndef TOPSPIN_PORT_UART_H
#define TOPSPIN_PORT_UART_H

#include "topspin/bus.h"

typedef struct {
    ts_slcan_rx_t rx;
    ts_can_stats_t stats;
    uint32_t polls_per_us; /* busy-wait calibration for receive timeouts */
} tsp_uart_can_t;

/* Enable UART0 transmit and receive. */
void tsp_uart_init(void);
void tsp_uart_putc(char c);
/* One received byte, or -1 when none is waiting. */
int tsp_uart_getc(void);

/* SLCAN transport on UART0 (receive timeout counted in polling loops, approximate). */
ts_can_transport_t tsp_uart_can_transport(tsp_uart_can_t *u);

#endif

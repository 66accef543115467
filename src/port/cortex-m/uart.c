/* CMSDK APB UART0 (mps2 boards in QEMU) and the SLCAN transport on top of it. Register map:
 * DATA +0x00, STATE +0x04 (bit 0 TX full, bit 1 RX full), CTRL +0x08 (bit 0 TX enable, bit 1 RX
 * enable), BAUDDIV +0x10 (QEMU ignores the rate but wants a divider >= 16). Recipe:
 * feasibility.md s2.6. */
#include <string.h>
#include "topspin/port_uart.h"

#define UART0_BASE 0x40004000u
#define U_DATA (*(volatile uint32_t *)(UART0_BASE + 0x00u))
#define U_STATE (*(volatile uint32_t *)(UART0_BASE + 0x04u))
#define U_CTRL (*(volatile uint32_t *)(UART0_BASE + 0x08u))
#define U_BAUD (*(volatile uint32_t *)(UART0_BASE + 0x10u))

/* CMSDK APB timer 0: free running, 1 ms period, no interrupt. QEMU 7.2 delivers UART input only
 * when its main loop wakes up; a periodic device timer wakes it every millisecond, otherwise input
 * can wait up to its 1 s poll timeout (feasibility.md s2.6 pitfall). SysTick stays free for the
 * instruction counter. */
#define TIMER0_BASE 0x40000000u
#define T_CTRL (*(volatile uint32_t *)(TIMER0_BASE + 0x00u))
#define T_RELOAD (*(volatile uint32_t *)(TIMER0_BASE + 0x08u))

void tsp_uart_init(void)
{
    U_BAUD = 16u;
    U_CTRL = 3u;
    T_RELOAD = 25000u - 1u; /* 25 MHz peripheral clock */
    T_CTRL = 1u;
}

void tsp_uart_putc(char c)
{
    while ((U_STATE & 1u) != 0u) {
    }
    U_DATA = (uint8_t)c;
}

int tsp_uart_getc(void)
{
    if (!(U_STATE & 2u)) {
        return -1;
    }
    const uint32_t d = U_DATA & 0xFFu;
    return (int)d;
}

static ts_status_t uart_send(void *ctx, const ts_can_frame_t *f)
{
    tsp_uart_can_t *u = (tsp_uart_can_t *)ctx;
    char line[TS_SLCAN_MAX_LINE];
    size_t n = ts_slcan_encode(f, line, sizeof line);
    if (n == 0u) {
        u->stats.tx_errors++;
        return TS_ERR_ARG;
    }
    for (size_t i = 0; i < n; i++) {
        tsp_uart_putc(line[i]);
    }
    u->stats.tx_frames++;
    return TS_OK;
}

static ts_status_t uart_recv(void *ctx, ts_can_frame_t *f, int64_t timeout_us)
{
    tsp_uart_can_t *u = (tsp_uart_can_t *)ctx;
    uint64_t polls = 0,
             limit = timeout_us < 0 ? UINT64_MAX : (uint64_t)timeout_us * u->polls_per_us;
    for (;;) {
        int c = tsp_uart_getc();
        if (c >= 0) {
            if (ts_slcan_rx_byte(&u->rx, (uint8_t)c, f) == TS_OK) {
                u->stats.rx_frames++;
                return TS_OK;
            }
            continue;
        }
        if (++polls >= limit) {
            u->stats.timeouts++;
            return TS_ERR_EMPTY;
        }
    }
}

ts_can_transport_t tsp_uart_can_transport(tsp_uart_can_t *u)
{
    (void)memset(u, 0, sizeof *u);
    ts_slcan_rx_init(&u->rx);
    u->polls_per_us = 20u;
    ts_can_transport_t t = {u, uart_send, uart_recv, &u->stats};
    return t;
}

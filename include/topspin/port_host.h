/* Host (POSIX / Linux) CAN transports behind ts_can_transport_t (include/topspin/bus.h):
 * - SocketCAN raw sockets (can0, vcan0): acceptance filters, error frames counted and skipped,
 *   ENOBUFS retried a bounded number of times and counted, receive timeouts counted;
 * - SLCAN (Lawicel ASCII) over a byte stream: a serial port ("serial:/dev/ttyUSB0", sends the
 *   adapter set-up C / S8 / O), a tty or pty path ("/dev/pts/3"), a new pty ("pty", its slave
 *   path is in .pty_name), or a Unix socket ("unix:/path", connect as client);
 * - candump log files ("(sec.usec) iface ID#DATA"), read and written, and a recording wrapper
 *   that logs every frame sent and received through another transport.
 * Platform code: reads clocks and files, never linked into the flight library. */
#ifndef TOPSPIN_PORT_HOST_H
#define TOPSPIN_PORT_HOST_H

#include <stdio.h>
#include "topspin/bus.h"

typedef struct {
    uint32_t id, mask; /* accept when (frame id & mask) == (id & mask), 29-bit */
} ts_can_filter_t;

/* Acceptance filters of the two ends of the lockstep link. */
extern const ts_can_filter_t ts_can_filters_fsw[];
extern const size_t ts_can_n_filters_fsw;
extern const ts_can_filter_t ts_can_filters_sim[];
extern const size_t ts_can_n_filters_sim;

#define TS_HOST_RXBUF 512

typedef struct {
    int fd;
    int kind; /* 1 SocketCAN, 2 SLCAN stream */
    ts_can_stats_t stats;
    ts_slcan_rx_t slcan;
    uint8_t rxbuf[TS_HOST_RXBUF];
    size_t rx_pos, rx_len;
    char pty_name[64];
    int enobufs_retries; /* attempts before a frame is given up (default 50, 0.1 ms apart) */
} ts_host_can_t;

/* SocketCAN on iface with the given filters (NULL/0: accept all). TS_ERR_STATE with errno set
 * when the kernel has no CAN support or the interface does not exist. */
ts_status_t ts_socketcan_open(ts_host_can_t *h, const char *iface, const ts_can_filter_t *filt,
                              size_t n_filt);
/* SLCAN on a stream: see the path forms above. */
ts_status_t ts_slcan_open(ts_host_can_t *h, const char *path);
void ts_host_can_close(ts_host_can_t *h);
ts_can_transport_t ts_host_can_transport(ts_host_can_t *h);

/* ---- candump log ---- */
/* Write "(sec.usec) iface ID#DATA\n" (ID: 8 hex digits for 29-bit, 3 for 11-bit; R for RTR). */
int ts_canlog_write(FILE *fp, int64_t t_us, const char *iface, const ts_can_frame_t *f);
/* Parse one log line; iface may be NULL. TS_ERR_ARG when malformed. */
ts_status_t ts_canlog_parse(const char *line, int64_t *t_us, char *iface, size_t iface_cap,
                            ts_can_frame_t *f);

/* Transport that replays a candump log (recv returns its frames in order, then TS_ERR_EMPTY;
 * send discards and counts). */
typedef struct {
    FILE *fp;
    ts_can_stats_t stats;
} ts_canlog_reader_t;
ts_can_transport_t ts_canlog_reader_transport(ts_canlog_reader_t *r, FILE *fp);

/* Recording wrapper: every frame that goes through inner is also written to fp (wall time). */
typedef struct {
    ts_can_transport_t inner;
    FILE *fp;
    const char *iface;
} ts_canlog_tap_t;
ts_can_transport_t ts_canlog_tap_transport(ts_canlog_tap_t *t, ts_can_transport_t inner, FILE *fp,
                                           const char *iface);

/* Wall-clock helpers for the host programs. */
int64_t ts_host_monotonic_us(void);
int64_t ts_host_realtime_us(void);

#endif

/* ---- command-line helpers shared by topspin-fsw and topspin-busdrv ---- */
typedef struct {
    const char *can_iface;  /* --can IFACE */
    const char *slcan_path; /* --slcan PATH */
    const char *log_path;   /* --log FILE (candump log of all traffic) */
} ts_host_link_args_t;

typedef struct {
    ts_host_can_t dev;
    ts_canlog_tap_t tap;
    FILE *log;
    ts_can_transport_t tp;
} ts_host_link_t;

/* If argv[*i] is one of the link options, consume it (and its value) and return 1; 0 if it is
 * not a link option; -1 (message on stderr) when its value is missing. */
int ts_host_link_arg(ts_host_link_args_t *a, int argc, char **argv, int *i);
/* Open the link for one end (fsw: true selects the flight-side filters). Prints why on failure. */
ts_status_t ts_host_link_open(ts_host_link_t *l, const ts_host_link_args_t *a, bool fsw,
                              const char *prog);
void ts_host_link_close(ts_host_link_t *l);
/* Print the transport counters as key=value lines (prefix "can."). */
void ts_host_link_print_stats(const ts_can_stats_t *st, FILE *fp);

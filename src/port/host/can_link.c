/* Command-line link set-up shared by the host programs (topspin-fsw, topspin-busdrv). */
#include <errno.h>
#include <inttypes.h>
#include <string.h>
#include "topspin/port_host.h"

int ts_host_link_arg(ts_host_link_args_t *a, int argc, char **argv, int *i)
{
    const char *opt = argv[*i];
    const char **dst = NULL;
    if (strcmp(opt, "--can") == 0) {
        dst = &a->can_iface;
    } else if (strcmp(opt, "--slcan") == 0) {
        dst = &a->slcan_path;
    } else if (strcmp(opt, "--log") == 0) {
        dst = &a->log_path;
    } else {
        /* no other case: nothing to do */
    }
    if (!dst) {
        return 0;
    }
    if (*i + 1 >= argc) {
        (void)fprintf(stderr, "%s needs a value\n", opt);
        return -1;
    }
    *dst = argv[++*i];
    return 1;
}

ts_status_t ts_host_link_open(ts_host_link_t *l, const ts_host_link_args_t *a, bool fsw,
                              const char *prog)
{
    (void)memset(l, 0, sizeof *l);
    ts_status_t st;
    if (a->can_iface != NULL) {
        st =
            fsw ? ts_socketcan_open(&l->dev, a->can_iface, ts_can_filters_fsw, ts_can_n_filters_fsw)
                : ts_socketcan_open(&l->dev, a->can_iface, ts_can_filters_sim,
                                    ts_can_n_filters_sim);
        if (st != TS_OK) {
            (void)fprintf(stderr, "%s: cannot open SocketCAN interface %s: %s\n", prog,
                          a->can_iface, strerror(errno));
        }
    } else if (a->slcan_path != NULL) {
        st = ts_slcan_open(&l->dev, a->slcan_path);
        if (st != TS_OK) {
            (void)fprintf(stderr, "%s: cannot open SLCAN link %s: %s\n", prog, a->slcan_path,
                          strerror(errno));
        } else if (l->dev.pty_name[0] != 0) {
            (void)fprintf(stderr, "%s: SLCAN pty %s\n", prog, l->dev.pty_name);
        } else {
            /* no other case: nothing to do */
        }
    } else {
        (void)fprintf(stderr, "%s: give --can IFACE or --slcan PATH\n", prog);
        return TS_ERR_ARG;
    }
    if (st != TS_OK) {
        return st;
    }
    l->tp = ts_host_can_transport(&l->dev);
    if (a->log_path != NULL) {
        l->log = fopen(a->log_path, "w");
        if (!l->log) {
            (void)fprintf(stderr, "%s: cannot write %s: %s\n", prog, a->log_path, strerror(errno));
            ts_host_can_close(&l->dev);
            return TS_ERR_ARG;
        }
        l->tp =
            ts_canlog_tap_transport(&l->tap, l->tp, l->log, a->can_iface ? a->can_iface : "slcan0");
    }
    return TS_OK;
}

void ts_host_link_close(ts_host_link_t *l)
{
    if (l->log && fclose(l->log) != 0) { /* the candump log's last buffered frames are lost */
        (void)fprintf(stderr, "can log: closing failed: %s\n", strerror(errno));
    }
    l->log = NULL;
    ts_host_can_close(&l->dev);
}

void ts_host_link_print_stats(const ts_can_stats_t *st, FILE *fp)
{
    if (!st) {
        return;
    }
    (void)fprintf(fp,
                  "can.tx_frames=%" PRIu32 "\ncan.rx_frames=%" PRIu32 "\ncan.tx_errors=%" PRIu32
                  "\ncan.rx_errors=%" PRIu32 "\ncan.timeouts=%" PRIu32 "\ncan.enobufs=%" PRIu32
                  "\ncan.error_frames=%" PRIu32 "\ncan.dropped=%" PRIu32 "\n",
                  st->tx_frames, st->rx_frames, st->tx_errors, st->rx_errors, st->timeouts,
                  st->enobufs, st->error_frames, st->dropped);
}

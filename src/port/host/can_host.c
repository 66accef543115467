/* Host CAN transports: SocketCAN raw sockets and SLCAN over serial ports, ptys and Unix sockets
 * (see include/topspin/port_host.h). */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <net/if.h>
#include <poll.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include "topspin/port_host.h"

enum { KIND_SOCKETCAN = 1, KIND_SLCAN = 2 };

/* fsw receives time, step, telecommands and sensors; the simulator the rest */
const ts_can_filter_t ts_can_filters_fsw[] = {
    {TS_CAN_ID_TIME, 0x1FFFFFFE}, /* TIME, STEP */
    {TS_CAN_ID_END, 0x1FFFFFFF},        {TS_CAN_ID_TC, 0x1FFFFFFF},
    {0x04000000, 0x1F000000},                                               /* sensors */
    {TS_CAN_ID_SEG_TC, 0x1FFFFFFF},     {TS_CAN_ID_SEG_PARAMS, 0x1FFFFFFF}, /* run configuration */
    {TS_CAN_ID_SEG_TC_PKT, 0x1FFFFFFF},
};
const size_t ts_can_n_filters_fsw = sizeof ts_can_filters_fsw / sizeof ts_can_filters_fsw[0];
const ts_can_filter_t ts_can_filters_sim[] = {
    {TS_CAN_ID_DONE, 0x1FFFFFFF},
    {0x05000000, 0x1F000000},
    {TS_CAN_ID_SEG_TM, 0x1FFFFFFF},
    {TS_CAN_ID_SEG_FIELDS, 0x1FFFFFFE}, /* FIELDS, NAMES */
};
const size_t ts_can_n_filters_sim = sizeof ts_can_filters_sim / sizeof ts_can_filters_sim[0];

int64_t ts_host_monotonic_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000 + ts.tv_nsec / 1000;
}

int64_t ts_host_realtime_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    return (int64_t)ts.tv_sec * 1000000 + ts.tv_nsec / 1000;
}

/* Wait until fd is readable; timeout_us < 0 waits forever. 1 readable, 0 timeout, -1 error. */
static int wait_readable(int fd, int64_t deadline_us, int64_t timeout_us)
{
    for (;;) {
        int ms = -1;
        if (timeout_us >= 0) {
            int64_t left = deadline_us - ts_host_monotonic_us();
            if (left < 0) {
                left = 0;
            }
            ms = (int)((left + 999) / 1000);
        }
        struct pollfd p = {fd, POLLIN, 0};
        int r = poll(&p, 1, ms);
        if (r < 0 && errno == EINTR) {
            continue;
        }
        if (r > 0 && (p.revents & (POLLERR | POLLHUP | POLLNVAL)) && !(p.revents & POLLIN)) {
            return -1;
        }
        return r;
    }
}

/* Acceptance filters (29-bit data and remote frames with the given id/mask); none = accept all. */
static int set_filters(int fd, const ts_can_filter_t *filt, size_t n_filt)
{
    struct can_filter cf[16];
    if (!filt || n_filt == 0u) {
        return 0;
    }
    if (n_filt > 16u) {
        return -1;
    }
    for (size_t i = 0; i < n_filt; i++) {
        cf[i].can_id = filt[i].id | CAN_EFF_FLAG;
        cf[i].can_mask = (filt[i].mask & CAN_EFF_MASK) | CAN_EFF_FLAG;
    }
    return setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, cf, (socklen_t)(n_filt * sizeof cf[0]));
}

ts_status_t ts_socketcan_open(ts_host_can_t *h, const char *iface, const ts_can_filter_t *filt,
                              size_t n_filt)
{
    if (!h || !iface) {
        return TS_ERR_ARG;
    }
    (void)memset(h, 0, sizeof *h);
    h->enobufs_retries = 50;
    h->fd = socket(PF_CAN, SOCK_RAW, CAN_RAW);
    if (h->fd < 0) {
        return TS_ERR_STATE;
    }
    h->kind = KIND_SOCKETCAN;
    can_err_mask_t em = CAN_ERR_MASK; /* all error classes: counted, never delivered */
    unsigned idx = if_nametoindex(iface);
    struct sockaddr_can a;
    (void)memset(&a, 0, sizeof a);
    a.can_family = AF_CAN;
    a.can_ifindex = (int)idx;
    if (!idx || set_filters(h->fd, filt, n_filt) < 0 ||
        setsockopt(h->fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &em, sizeof em) < 0 ||
        bind(h->fd, (struct sockaddr *)&a, sizeof a) < 0) {
        int e = errno;
        close(h->fd);
        h->fd = -1;
        errno = e;
        return TS_ERR_STATE;
    }
    return TS_OK;
}

static ts_status_t open_unix(ts_host_can_t *h, const char *path)
{
    struct sockaddr_un a;
    (void)memset(&a, 0, sizeof a);
    a.sun_family = AF_UNIX;
    if (strlen(path) >= sizeof a.sun_path) {
        return TS_ERR_ARG;
    }
    (void)strcpy(a.sun_path, path);
    h->fd = socket(AF_UNIX, SOCK_STREAM, 0);
    if (h->fd < 0) {
        return TS_ERR_STATE;
    }
    if (connect(h->fd, (struct sockaddr *)&a, sizeof a) < 0) {
        close(h->fd);
        h->fd = -1;
        return TS_ERR_STATE;
    }
    return TS_OK;
}

static void make_raw(int fd, bool set_speed)
{
    struct termios t;
    if (tcgetattr(fd, &t) != 0) {
        return;
    }
    cfmakeraw(&t);
    if (set_speed) {
        cfsetispeed(&t, B115200);
        cfsetospeed(&t, B115200);
    }
    (void)tcsetattr(fd, TCSANOW, &t);
}

static ts_status_t open_pty(ts_host_can_t *h)
{
    h->fd = posix_openpt(O_RDWR | O_NOCTTY);
    if (h->fd < 0 || grantpt(h->fd) != 0 || unlockpt(h->fd) != 0 ||
        ptsname_r(h->fd, h->pty_name, sizeof h->pty_name) != 0) {
        if (h->fd >= 0) {
            close(h->fd);
        }
        h->fd = -1;
        return TS_ERR_STATE;
    }
    make_raw(h->fd, false);
    return TS_OK;
}

static ssize_t write_all(int fd, const char *p, size_t n)
{
    size_t done = 0;
    while (done < n) {
        ssize_t w = write(fd, p + done, n - done);
        if (w < 0 && (errno == EINTR || errno == EAGAIN)) {
            struct pollfd pf = {fd, POLLOUT, 0};
            (void)poll(&pf, 1, 10);
            continue;
        }
        if (w <= 0) {
            return -1;
        }
        done += (size_t)w;
    }
    return (ssize_t)done;
}

ts_status_t ts_slcan_open(ts_host_can_t *h, const char *path)
{
    if (!h || !path) {
        return TS_ERR_ARG;
    }
    (void)memset(h, 0, sizeof *h);
    h->kind = KIND_SLCAN;
    ts_slcan_rx_init(&h->slcan);
    ts_status_t st;
    if (strncmp(path, "unix:", 5) == 0) {
        st = open_unix(h, path + 5);
    } else if (strcmp(path, "pty") == 0) {
        st = open_pty(h);
    } else {
        bool serial = strncmp(path, "serial:", 7) == 0;
        h->fd = open(serial ? path + 7 : path, O_RDWR | O_NOCTTY);
        st = h->fd < 0 ? TS_ERR_STATE : TS_OK;
        if (st == TS_OK && isatty(h->fd)) {
            make_raw(h->fd, serial);
        }
        /* adapter set-up: close, 1 Mbit/s, open (answers are empty lines, skipped) */
        if (st == TS_OK && serial && write_all(h->fd, "C\rS8\rO\r", 7) < 0) {
            st = TS_ERR_STATE;
        }
    }
    return st;
}

void ts_host_can_close(ts_host_can_t *h)
{
    if (h && h->fd > 0) {
        close(h->fd);
        h->fd = -1;
    }
}

static ts_status_t sock_send(ts_host_can_t *h, const ts_can_frame_t *f)
{
    struct can_frame cf;
    (void)memset(&cf, 0, sizeof cf);
    cf.can_id = f->id | ((f->flags & TS_CAN_FLAG_EFF) ? CAN_EFF_FLAG : 0u) |
                ((f->flags & TS_CAN_FLAG_RTR) ? CAN_RTR_FLAG : 0u);
    cf.can_dlc = f->dlc;
    (void)memcpy(cf.data, f->data, 8);
    for (int attempt = 0;; attempt++) {
        ssize_t w = write(h->fd, &cf, sizeof cf);
        if (w == (ssize_t)sizeof cf) {
            return TS_OK;
        }
        if (w < 0 && errno == ENOBUFS && attempt < h->enobufs_retries) {
            h->stats.enobufs++; /* queue full: wait for the controller to drain it */
            struct timespec ts = {0, 100000};
            nanosleep(&ts, NULL);
            continue;
        }
        if (w < 0 && errno == EINTR) {
            continue;
        }
        h->stats.dropped++;
        return TS_ERR_FULL;
    }
}

static ts_status_t sock_recv(ts_host_can_t *h, ts_can_frame_t *f, int64_t deadline,
                             int64_t timeout_us)
{
    for (;;) {
        int r = wait_readable(h->fd, deadline, timeout_us);
        if (r <= 0) {
            h->stats.timeouts +=
                (r == 0 && timeout_us != 0) ? 1u : 0u; /* a poll finding nothing is none */
            h->stats.rx_errors += (r < 0) ? 1u : 0u;
            return TS_ERR_EMPTY;
        }
        struct can_frame cf;
        ssize_t n = read(h->fd, &cf, sizeof cf);
        if (n < 0 && (errno == EINTR || errno == EAGAIN)) {
            continue;
        }
        if (n <= 0) { /* interface gone / socket error: report, never spin on it */
            h->stats.rx_errors++;
            return TS_ERR_EMPTY;
        }
        if (n != (ssize_t)sizeof cf) { /* not a classic CAN frame: skipped */
            h->stats.rx_errors++;
            continue;
        }
        if ((cf.can_id & CAN_ERR_FLAG) != 0u) {
            h->stats.error_frames++;
            if ((cf.can_id & CAN_ERR_CRTL) && (cf.data[1] & CAN_ERR_CRTL_RX_OVERFLOW)) {
                h->stats.dropped++;
            }
            continue;
        }
        (void)memset(f, 0, sizeof *f);
        f->flags = (uint8_t)(((cf.can_id & CAN_EFF_FLAG) ? TS_CAN_FLAG_EFF : 0u) |
                             ((cf.can_id & CAN_RTR_FLAG) ? TS_CAN_FLAG_RTR : 0u));
        f->id = cf.can_id & ((cf.can_id & CAN_EFF_FLAG) ? CAN_EFF_MASK : CAN_SFF_MASK);
        f->dlc = cf.can_dlc > 8 ? 8 : cf.can_dlc;
        (void)memcpy(f->data, cf.data, 8);
        return TS_OK;
    }
}

static ts_status_t slcan_send(ts_host_can_t *h, const ts_can_frame_t *f)
{
    char line[TS_SLCAN_MAX_LINE];
    size_t n = ts_slcan_encode(f, line, sizeof line);
    if (n == 0u) {
        return TS_ERR_ARG;
    }
    if (write_all(h->fd, line, n) < 0) {
        h->stats.dropped++;
        return TS_ERR_FULL;
    }
    return TS_OK;
}

static ts_status_t slcan_recv(ts_host_can_t *h, ts_can_frame_t *f, int64_t deadline,
                              int64_t timeout_us)
{
    for (;;) {
        const uint32_t e0 = h->slcan.errors; /* malformed lines are rx errors of the link */
        ts_status_t st = TS_ERR_EMPTY;
        while (st != TS_OK && h->rx_pos < h->rx_len) {
            st = ts_slcan_rx_byte(&h->slcan, h->rxbuf[h->rx_pos++], f);
        }
        h->stats.rx_errors += h->slcan.errors - e0;
        if (st == TS_OK) {
            return TS_OK;
        }
        int r = wait_readable(h->fd, deadline, timeout_us);
        ssize_t n = r > 0 ? read(h->fd, h->rxbuf, sizeof h->rxbuf) : 0;
        if (r > 0 && n < 0 && errno == EINTR) {
            continue;
        }
        if (r <= 0 || n <= 0) {
            h->stats.timeouts += (r == 0 && timeout_us != 0) ? 1u : 0u;
            h->stats.rx_errors += (r != 0) ? 1u : 0u;
            return TS_ERR_EMPTY; /* timeout, or the peer went away */
        }
        h->rx_pos = 0;
        h->rx_len = (size_t)n;
    }
}

static ts_status_t host_send(void *ctx, const ts_can_frame_t *f)
{
    ts_host_can_t *h = (ts_host_can_t *)ctx;
    if (ts_can_frame_check(f) != TS_OK) {
        h->stats.tx_errors++;
        return TS_ERR_ARG;
    }
    ts_status_t st = h->kind == KIND_SOCKETCAN ? sock_send(h, f) : slcan_send(h, f);
    if (st == TS_OK) {
        h->stats.tx_frames++;
    } else {
        h->stats.tx_errors++;
    }
    return st;
}

static ts_status_t host_recv(void *ctx, ts_can_frame_t *f, int64_t timeout_us)
{
    ts_host_can_t *h = (ts_host_can_t *)ctx;
    int64_t deadline = ts_host_monotonic_us() + (timeout_us > 0 ? timeout_us : 0);
    ts_status_t st = h->kind == KIND_SOCKETCAN ? sock_recv(h, f, deadline, timeout_us)
                                               : slcan_recv(h, f, deadline, timeout_us);
    if (st == TS_OK) {
        h->stats.rx_frames++;
    }
    return st;
}

ts_can_transport_t ts_host_can_transport(ts_host_can_t *h)
{
    ts_can_transport_t t = {h, host_send, host_recv, h ? &h->stats : NULL};
    return t;
}

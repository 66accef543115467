/* SocketCAN transport (src/port/host/can_host.c) without a CAN-capable kernel: the system calls
 * it makes are wrapped at link time (-Wl,--wrap=..., mk/bus.mk). socket(PF_CAN) hands out one
 * end of an AF_UNIX SOCK_SEQPACKET pair (one struct can_frame per datagram, like a raw CAN
 * socket), so the real send / receive code runs against a peer that this test reads and writes.
 * Faults are injected per call: write() failing with ENOBUFS / EIO / EINTR, poll() interrupted
 * by a signal; receive timeouts are real (short) ones. The assertions are on the transport
 * counters and on the frames that reach the peer. The acceptance filters handed to the kernel
 * are checked against the direction of every identifier of the frame table (written out here
 * from docs/bus.md, not taken from the code under test). */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <net/if.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include "topspin/port_host.h"
#include "ts_test.h"

/* ---- wrapped system calls (test state; this is a test program, not flight code) ---- */
ssize_t __real_write(int fd, const void *buf, size_t n);
ssize_t __real_read(int fd, void *buf, size_t n);
int __real_poll(struct pollfd *fds, nfds_t nfds, int timeout);

static int g_pair[2] = {-1, -1}; /* [0]: the "CAN socket" handed to can_host.c, [1]: the peer */
static int g_write_fail_n;       /* next writes on g_pair[0] that fail ... */
static int g_write_errno;        /* ... with this errno */
static int g_write_calls;        /* writes on g_pair[0] attempted */
static int g_poll_eintr_n;       /* next polls that are interrupted (EINTR) */
static int g_sleeps;             /* nanosleep calls */
static long g_sleep_ns;          /* their total requested time */
static struct can_filter g_filters[32];
static size_t g_n_filters;
static bool g_filters_set;
static can_err_mask_t g_err_mask;
static int g_bound_ifindex;

ssize_t __wrap_write(int fd, const void *buf, size_t n);
ssize_t __wrap_write(int fd, const void *buf, size_t n)
{
    if (fd == g_pair[0]) {
        g_write_calls++;
        if (g_write_fail_n > 0) {
            g_write_fail_n--;
            errno = g_write_errno;
            return -1;
        }
    }
    return __real_write(fd, buf, n);
}

ssize_t __wrap_read(int fd, void *buf, size_t n);
ssize_t __wrap_read(int fd, void *buf, size_t n)
{
    return __real_read(fd, buf, n);
}

int __wrap_poll(struct pollfd *fds, nfds_t nfds, int timeout);
int __wrap_poll(struct pollfd *fds, nfds_t nfds, int timeout)
{
    if (nfds == 1 && fds[0].fd == g_pair[0] && g_poll_eintr_n > 0) {
        g_poll_eintr_n--;
        errno = EINTR;
        return -1;
    }
    return __real_poll(fds, nfds, timeout);
}

int __wrap_nanosleep(const struct timespec *req, struct timespec *rem);
int __wrap_nanosleep(const struct timespec *req, struct timespec *rem)
{
    (void)rem;
    g_sleeps++;
    g_sleep_ns += req->tv_sec * 1000000000L + req->tv_nsec;
    return 0;
}

int __wrap_socket(int domain, int type, int protocol);
int __wrap_socket(int domain, int type, int protocol)
{
    if (domain != PF_CAN || type != SOCK_RAW || protocol != CAN_RAW) {
        errno = EAFNOSUPPORT;
        return -1;
    }
    if (socketpair(AF_UNIX, SOCK_SEQPACKET, 0, g_pair) != 0)
        return -1;
    return g_pair[0];
}

int __wrap_setsockopt(int fd, int level, int name, const void *val, socklen_t len);
int __wrap_setsockopt(int fd, int level, int name, const void *val, socklen_t len)
{
    if (fd != g_pair[0] || level != SOL_CAN_RAW) {
        errno = ENOPROTOOPT;
        return -1;
    }
    if (name == CAN_RAW_FILTER && len % sizeof(struct can_filter) == 0u &&
        len / sizeof(struct can_filter) <= 32u) {
        g_n_filters = len / sizeof(struct can_filter);
        memcpy(g_filters, val, len);
        g_filters_set = true;
        return 0;
    }
    if (name == CAN_RAW_ERR_FILTER && len == sizeof g_err_mask) {
        memcpy(&g_err_mask, val, sizeof g_err_mask);
        return 0;
    }
    errno = EINVAL;
    return -1;
}

int __wrap_bind(int fd, const struct sockaddr *a, socklen_t len);
int __wrap_bind(int fd, const struct sockaddr *a, socklen_t len)
{
    const struct sockaddr_can *ca = (const struct sockaddr_can *)(const void *)a;
    if (fd != g_pair[0] || len < sizeof *ca || ca->can_family != AF_CAN) {
        errno = EINVAL;
        return -1;
    }
    g_bound_ifindex = ca->can_ifindex;
    return 0;
}

unsigned __wrap_if_nametoindex(const char *name);
unsigned __wrap_if_nametoindex(const char *name)
{
    if (strcmp(name, "vcan0") == 0)
        return 7u;
    errno = ENODEV;
    return 0u;
}

/* ---- helpers ---- */
static void reset_faults(void)
{
    g_write_fail_n = 0;
    g_write_errno = 0;
    g_write_calls = 0;
    g_poll_eintr_n = 0;
    g_sleeps = 0;
    g_sleep_ns = 0;
    g_filters_set = false;
    g_n_filters = 0;
    g_err_mask = 0;
    g_bound_ifindex = 0;
}

static void close_pair(void)
{
    if (g_pair[1] >= 0)
        close(g_pair[1]);
    g_pair[0] = g_pair[1] = -1;
}

static ts_can_transport_t open_vcan(ts_host_can_t *h)
{
    reset_faults();
    CU_ASSERT_EQUAL_FATAL(ts_socketcan_open(h, "vcan0", ts_can_filters_fsw, ts_can_n_filters_fsw),
                          TS_OK);
    CU_ASSERT_EQUAL(h->fd, g_pair[0]);
    return ts_host_can_transport(h);
}

static ts_can_frame_t frame(uint32_t id, uint8_t tag)
{
    ts_can_frame_t f;
    memset(&f, 0, sizeof f);
    f.id = id;
    f.flags = TS_CAN_FLAG_EFF;
    f.dlc = 8;
    for (int i = 0; i < 8; i++)
        f.data[i] = (uint8_t)(tag + i);
    return f;
}

/* Frames waiting at the peer end (non-blocking), copied into out (up to max). */
static int peer_drain(struct can_frame *out, int max)
{
    int n = 0;
    struct can_frame cf;
    while (recv(g_pair[1], &cf, sizeof cf, MSG_DONTWAIT) == (ssize_t)sizeof cf) {
        if (n < max)
            out[n] = cf;
        n++;
    }
    return n;
}

static void peer_send(canid_t id, uint8_t dlc, const uint8_t *data)
{
    struct can_frame cf;
    memset(&cf, 0, sizeof cf);
    cf.can_id = id;
    cf.can_dlc = dlc;
    if (data)
        memcpy(cf.data, data, dlc);
    CU_ASSERT_EQUAL(send(g_pair[1], &cf, sizeof cf, 0), (ssize_t)sizeof cf);
}

/* ---- tests ---- */
static void test_open_sets_filters_error_mask_and_binds(void)
{
    ts_host_can_t h;
    (void)open_vcan(&h);
    CU_ASSERT_EQUAL(g_bound_ifindex, 7);
    CU_ASSERT_EQUAL(g_err_mask, CAN_ERR_MASK); /* every error class delivered, then counted */
    CU_ASSERT(g_filters_set);
    CU_ASSERT_EQUAL(g_n_filters, ts_can_n_filters_fsw);
    CU_ASSERT_EQUAL(h.enobufs_retries, 50);
    ts_host_can_close(&h);
    close_pair();

    /* an interface that does not exist: refused, errno says why, no socket left open */
    reset_faults();
    errno = 0;
    CU_ASSERT_EQUAL(ts_socketcan_open(&h, "can9", NULL, 0), TS_ERR_STATE);
    CU_ASSERT_EQUAL(errno, ENODEV);
    CU_ASSERT_EQUAL(h.fd, -1);
    char c;
    CU_ASSERT_EQUAL(recv(g_pair[1], &c, 1, MSG_DONTWAIT), 0); /* peer sees the close (EOF) */
    close_pair();
}

/* kernel acceptance rule: (id & mask) == (filter id & mask), EFF flag included in the mask */
static bool passes(canid_t id)
{
    for (size_t i = 0; i < g_n_filters; i++)
        if ((id & g_filters[i].can_mask) == (g_filters[i].can_id & g_filters[i].can_mask))
            return true;
    return false;
}

static void check_direction(bool fsw_end)
{
    /* docs/bus.md frame table: which end receives what */
    static const uint32_t to_fsw[] = {0x01000000, 0x01000001, 0x01000003, 0x02000000, 0x04000010,
                                      0x04000011, 0x04000012, 0x04000020, 0x04000030, 0x04000040,
                                      0x04000043, 0x04000048, 0x0400004B, 0x04000050, 0x04000060,
                                      0x04000063, 0x04000070, 0x04000071, 0x04000072, 0x04000073,
                                      0x06000001, 0x06000004 /* SEG_PARAMS */};
    static const uint32_t to_sim[] = {0x01000002, 0x05000010, 0x05000011, 0x05000020, 0x05000021,
                                      0x05000030, 0x06000000, 0x06000002, 0x06000003};
    ts_host_can_t h;
    reset_faults();
    CU_ASSERT_EQUAL_FATAL(ts_socketcan_open(&h, "vcan0",
                                            fsw_end ? ts_can_filters_fsw : ts_can_filters_sim,
                                            fsw_end ? ts_can_n_filters_fsw : ts_can_n_filters_sim),
                          TS_OK);
    for (size_t i = 0; i < sizeof to_fsw / sizeof to_fsw[0]; i++) {
        if (passes(to_fsw[i] | CAN_EFF_FLAG) != fsw_end)
            fprintf(stderr, "  %s end: 0x%08x %s\n", fsw_end ? "fsw" : "sim", (unsigned)to_fsw[i],
                    fsw_end ? "filtered out" : "let through");
        CU_ASSERT_EQUAL(passes(to_fsw[i] | CAN_EFF_FLAG), fsw_end);
        /* an 11-bit frame with the same low bits never passes */
        CU_ASSERT(!passes(to_fsw[i] & CAN_SFF_MASK));
    }
    for (size_t i = 0; i < sizeof to_sim / sizeof to_sim[0]; i++) {
        if (passes(to_sim[i] | CAN_EFF_FLAG) == fsw_end)
            fprintf(stderr, "  %s end: 0x%08x %s\n", fsw_end ? "fsw" : "sim", (unsigned)to_sim[i],
                    fsw_end ? "let through" : "filtered out");
        CU_ASSERT_EQUAL(passes(to_sim[i] | CAN_EFF_FLAG), !fsw_end);
    }
    /* identifiers of nobody's frame set stay out on both ends */
    CU_ASSERT(!passes(0x03000000u | CAN_EFF_FLAG));
    CU_ASSERT(!passes(0x07000000u | CAN_EFF_FLAG));
    ts_host_can_close(&h);
    close_pair();
}

static void test_filters_split_the_frame_set_by_direction(void)
{
    check_direction(true);
    check_direction(false);
}

static void test_enobufs_retried_then_sent(void)
{
    ts_host_can_t h;
    ts_can_transport_t tp = open_vcan(&h);
    g_write_fail_n = 3;
    g_write_errno = ENOBUFS;
    ts_can_frame_t f = frame(0x05000010, 0x40);
    CU_ASSERT_EQUAL(tp.send(tp.ctx, &f), TS_OK);
    CU_ASSERT_EQUAL(g_write_calls, 4);
    CU_ASSERT_EQUAL(h.stats.enobufs, 3u);
    CU_ASSERT_EQUAL(g_sleeps, 3); /* waited between attempts, 0.1 ms each */
    CU_ASSERT_EQUAL(g_sleep_ns, 3 * 100000L);
    CU_ASSERT_EQUAL(h.stats.tx_frames, 1u);
    CU_ASSERT_EQUAL(h.stats.dropped, 0u);
    CU_ASSERT_EQUAL(h.stats.tx_errors, 0u);
    struct can_frame got[4];
    CU_ASSERT_EQUAL_FATAL(peer_drain(got, 4), 1); /* exactly one copy reached the bus */
    CU_ASSERT_EQUAL(got[0].can_id, 0x05000010u | CAN_EFF_FLAG);
    CU_ASSERT_EQUAL(got[0].can_dlc, 8);
    CU_ASSERT_EQUAL(memcmp(got[0].data, f.data, 8), 0);
    ts_host_can_close(&h);
    close_pair();
}

static void test_enobufs_persistent_drops_frame(void)
{
    ts_host_can_t h;
    ts_can_transport_t tp = open_vcan(&h);
    h.enobufs_retries = 5;
    g_write_fail_n = 1000;
    g_write_errno = ENOBUFS;
    ts_can_frame_t a = frame(0x05000020, 0x10);
    CU_ASSERT_EQUAL(tp.send(tp.ctx, &a), TS_ERR_FULL);
    CU_ASSERT_EQUAL(g_write_calls, 6); /* first attempt + 5 retries, then given up */
    CU_ASSERT_EQUAL(h.stats.enobufs, 5u);
    CU_ASSERT_EQUAL(h.stats.dropped, 1u);
    CU_ASSERT_EQUAL(h.stats.tx_errors, 1u);
    CU_ASSERT_EQUAL(h.stats.tx_frames, 0u);
    CU_ASSERT_EQUAL(peer_drain(NULL, 0), 0);

    /* the queue drains: the next frame goes out, the dropped one is not resent */
    g_write_fail_n = 0;
    ts_can_frame_t b = frame(0x05000021, 0x20);
    CU_ASSERT_EQUAL(tp.send(tp.ctx, &b), TS_OK);
    struct can_frame got[4];
    CU_ASSERT_EQUAL_FATAL(peer_drain(got, 4), 1);
    CU_ASSERT_EQUAL(got[0].can_id, 0x05000021u | CAN_EFF_FLAG);
    CU_ASSERT_EQUAL(got[0].data[0], 0x20);
    CU_ASSERT_EQUAL(h.stats.tx_frames, 1u);
    CU_ASSERT_EQUAL(h.stats.dropped, 1u);

    /* default budget: 50 retries 0.1 ms apart, then dropped */
    h.enobufs_retries = 50;
    g_write_calls = 0;
    g_sleeps = 0;
    g_write_fail_n = 1000;
    CU_ASSERT_EQUAL(tp.send(tp.ctx, &a), TS_ERR_FULL);
    CU_ASSERT_EQUAL(g_write_calls, 51);
    CU_ASSERT_EQUAL(g_sleeps, 50);
    CU_ASSERT_EQUAL(h.stats.enobufs, 55u);
    CU_ASSERT_EQUAL(h.stats.dropped, 2u);
    CU_ASSERT_EQUAL(peer_drain(NULL, 0), 0);
    ts_host_can_close(&h);
    close_pair();
}

static void test_other_write_errors(void)
{
    ts_host_can_t h;
    ts_can_transport_t tp = open_vcan(&h);
    /* EINTR: retried at once, not an ENOBUFS */
    g_write_fail_n = 2;
    g_write_errno = EINTR;
    ts_can_frame_t f = frame(0x01000002, 0x01);
    CU_ASSERT_EQUAL(tp.send(tp.ctx, &f), TS_OK);
    CU_ASSERT_EQUAL(g_write_calls, 3);
    CU_ASSERT_EQUAL(h.stats.enobufs, 0u);
    CU_ASSERT_EQUAL(g_sleeps, 0);
    CU_ASSERT_EQUAL(peer_drain(NULL, 0), 1);
    /* a hard error (interface down): dropped at once, no retries */
    g_write_calls = 0;
    g_write_fail_n = 1;
    g_write_errno = ENETDOWN;
    CU_ASSERT_EQUAL(tp.send(tp.ctx, &f), TS_ERR_FULL);
    CU_ASSERT_EQUAL(g_write_calls, 1);
    CU_ASSERT_EQUAL(h.stats.dropped, 1u);
    CU_ASSERT_EQUAL(h.stats.enobufs, 0u);
    CU_ASSERT_EQUAL(peer_drain(NULL, 0), 0);
    /* a malformed frame never reaches the socket */
    g_write_calls = 0;
    ts_can_frame_t bad = frame(0x01000002, 0x01);
    bad.dlc = 9;
    CU_ASSERT_EQUAL(tp.send(tp.ctx, &bad), TS_ERR_ARG);
    CU_ASSERT_EQUAL(g_write_calls, 0);
    CU_ASSERT_EQUAL(h.stats.tx_errors, 2u);
    CU_ASSERT_EQUAL(h.stats.tx_frames, 1u);
    ts_host_can_close(&h);
    close_pair();
}

static void test_receive_timeouts_counted(void)
{
    ts_host_can_t h;
    ts_can_transport_t tp = open_vcan(&h);
    ts_can_frame_t f;
    int64_t t0 = ts_host_monotonic_us();
    CU_ASSERT_EQUAL(tp.recv(tp.ctx, &f, 20000), TS_ERR_EMPTY);
    CU_ASSERT(ts_host_monotonic_us() - t0 >= 19000); /* waited (at least) the timeout */
    CU_ASSERT_EQUAL(h.stats.timeouts, 1u);
    CU_ASSERT_EQUAL(tp.recv(tp.ctx, &f, 1000), TS_ERR_EMPTY);
    CU_ASSERT_EQUAL(h.stats.timeouts, 2u);
    /* a poll (timeout 0) that finds nothing is not a timeout */
    CU_ASSERT_EQUAL(tp.recv(tp.ctx, &f, 0), TS_ERR_EMPTY);
    CU_ASSERT_EQUAL(h.stats.timeouts, 2u);
    /* a signal during the wait does not end it */
    g_poll_eintr_n = 3;
    const uint8_t d[8] = {9, 8, 7, 6, 5, 4, 3, 2};
    peer_send(0x01000001u | CAN_EFF_FLAG, 8, d);
    CU_ASSERT_EQUAL(tp.recv(tp.ctx, &f, 100000), TS_OK);
    CU_ASSERT_EQUAL(g_poll_eintr_n, 0);
    CU_ASSERT_EQUAL(f.id, 0x01000001u);
    CU_ASSERT_EQUAL(f.flags, TS_CAN_FLAG_EFF);
    CU_ASSERT_EQUAL(f.dlc, 8);
    CU_ASSERT_EQUAL(memcmp(f.data, d, 8), 0);
    CU_ASSERT_EQUAL(h.stats.rx_frames, 1u);
    CU_ASSERT_EQUAL(h.stats.timeouts, 2u);
    CU_ASSERT_EQUAL(h.stats.rx_errors, 0u);
    ts_host_can_close(&h);
    close_pair();
}

static void test_error_frames_counted_and_skipped(void)
{
    ts_host_can_t h;
    ts_can_transport_t tp = open_vcan(&h);
    uint8_t ovf[8] = {0};
    ovf[1] = CAN_ERR_CRTL_RX_OVERFLOW;
    uint8_t warn[8] = {0};
    warn[1] = CAN_ERR_CRTL_RX_WARNING;
    peer_send(CAN_ERR_FLAG | CAN_ERR_BUSERROR, CAN_ERR_DLC, NULL);
    peer_send(CAN_ERR_FLAG | CAN_ERR_CRTL, CAN_ERR_DLC, ovf);  /* RX overflow: frames lost */
    peer_send(CAN_ERR_FLAG | CAN_ERR_CRTL, CAN_ERR_DLC, warn); /* warning only */
    const uint8_t d[3] = {1, 2, 3};
    peer_send(0x04000030u | CAN_EFF_FLAG, 3, d);
    peer_send(CAN_ERR_FLAG | CAN_ERR_ACK, CAN_ERR_DLC, NULL);
    ts_can_frame_t f;
    CU_ASSERT_EQUAL_FATAL(tp.recv(tp.ctx, &f, 100000), TS_OK);
    CU_ASSERT_EQUAL(f.id, 0x04000030u); /* the data frame, the error frames before it skipped */
    CU_ASSERT_EQUAL(f.dlc, 3);
    CU_ASSERT_EQUAL(f.data[2], 3);
    CU_ASSERT_EQUAL(f.data[3], 0);
    CU_ASSERT_EQUAL(h.stats.error_frames, 3u);
    CU_ASSERT_EQUAL(h.stats.dropped, 1u);
    CU_ASSERT_EQUAL(tp.recv(tp.ctx, &f, 10000), TS_ERR_EMPTY); /* only an error frame left */
    CU_ASSERT_EQUAL(h.stats.error_frames, 4u);
    CU_ASSERT_EQUAL(h.stats.rx_frames, 1u);
    CU_ASSERT_EQUAL(h.stats.timeouts, 1u);
    /* a datagram that is not a whole can_frame is an rx error, not a frame */
    const char junk[5] = "abcd";
    CU_ASSERT_EQUAL(send(g_pair[1], junk, sizeof junk, 0), (ssize_t)sizeof junk);
    CU_ASSERT_EQUAL(tp.recv(tp.ctx, &f, 10000), TS_ERR_EMPTY);
    CU_ASSERT_EQUAL(h.stats.rx_errors, 1u);
    CU_ASSERT_EQUAL(h.stats.rx_frames, 1u);
    /* the peer goes away: reported as an error, at once */
    close(g_pair[1]);
    g_pair[1] = -1;
    int64_t t0 = ts_host_monotonic_us();
    CU_ASSERT_EQUAL(tp.recv(tp.ctx, &f, 2000000), TS_ERR_EMPTY);
    CU_ASSERT(ts_host_monotonic_us() - t0 < 1000000);
    CU_ASSERT(h.stats.rx_errors >= 2u);
    ts_host_can_close(&h);
    close_pair();
}

/* SLCAN on a new pty: frames, malformed lines and timeouts are counted separately, and the
 * counts accumulate (a later timeout or poll error does not reset the malformed-line count). */
static void test_slcan_pty_counters(void)
{
    ts_host_can_t h;
    reset_faults();
    CU_ASSERT_EQUAL_FATAL(ts_slcan_open(&h, "pty"), TS_OK);
    CU_ASSERT_EQUAL_FATAL(strncmp(h.pty_name, "/dev/pts/", 9), 0);
    int peer = open(h.pty_name, O_RDWR | O_NOCTTY);
    CU_ASSERT_FATAL(peer >= 0);
    struct termios t;
    CU_ASSERT_EQUAL(tcgetattr(peer, &t), 0);
    cfmakeraw(&t);
    CU_ASSERT_EQUAL(tcsetattr(peer, TCSANOW, &t), 0);
    ts_can_transport_t tp = ts_host_can_transport(&h);
    /* a short line, a frame, a line with two digits too many, one longer than any frame
     * (overflow), an adapter answer (a command: skipped, no error), a frame */
    static const char in[] = "T12\rT040000303112233\rT040000308112233445566778899\r"
                             "T0400003081122334455667788AABBCCDDEEFF\rV1013\r"
                             "T0100000180102030405060708\r";
    CU_ASSERT_EQUAL(__real_write(peer, in, sizeof in - 1), (ssize_t)(sizeof in - 1));
    ts_can_frame_t f;
    CU_ASSERT_EQUAL_FATAL(tp.recv(tp.ctx, &f, 1000000), TS_OK);
    CU_ASSERT_EQUAL(f.id, 0x04000030u);
    CU_ASSERT_EQUAL(f.dlc, 3);
    CU_ASSERT_EQUAL(f.data[0], 0x11);
    CU_ASSERT_EQUAL(f.data[2], 0x33);
    CU_ASSERT_EQUAL(h.stats.rx_errors, 1u);
    CU_ASSERT_EQUAL_FATAL(tp.recv(tp.ctx, &f, 1000000), TS_OK);
    CU_ASSERT_EQUAL(f.id, 0x01000001u);
    CU_ASSERT_EQUAL(f.data[7], 0x08);
    CU_ASSERT_EQUAL(h.stats.rx_errors, 3u); /* + the two bad lengths */
    CU_ASSERT_EQUAL(h.stats.rx_frames, 2u);
    CU_ASSERT_EQUAL(tp.recv(tp.ctx, &f, 20000), TS_ERR_EMPTY);
    CU_ASSERT_EQUAL(h.stats.timeouts, 1u);
    CU_ASSERT_EQUAL(h.stats.rx_errors, 3u);
    CU_ASSERT_EQUAL(tp.recv(tp.ctx, &f, 0), TS_ERR_EMPTY); /* a poll is no timeout */
    CU_ASSERT_EQUAL(h.stats.timeouts, 1u);
    /* frames sent arrive as Lawicel lines */
    ts_can_frame_t o = frame(0x01000002, 0xA0);
    o.dlc = 2;
    CU_ASSERT_EQUAL(tp.send(tp.ctx, &o), TS_OK);
    char line[64] = {0};
    ssize_t n = 0;
    for (int i = 0; i < 100 && (n == 0 || line[n - 1] != '\r'); i++) {
        struct pollfd p = {peer, POLLIN, 0};
        if (__real_poll(&p, 1, 10) > 0) {
            ssize_t r = __real_read(peer, line + n, sizeof line - 1 - (size_t)n);
            n += r > 0 ? r : 0;
        }
    }
    CU_ASSERT_STRING_EQUAL(line, "T010000022A0A1\r");
    /* the peer goes away: an error, counted on top of the earlier ones */
    close(peer);
    CU_ASSERT_EQUAL(tp.recv(tp.ctx, &f, 1000000), TS_ERR_EMPTY);
    CU_ASSERT_EQUAL(h.stats.rx_errors, 4u);
    CU_ASSERT_EQUAL(tp.recv(tp.ctx, &f, 1000000), TS_ERR_EMPTY);
    CU_ASSERT_EQUAL(h.stats.rx_errors, 5u);
    ts_host_can_close(&h);
}

/* ts_host_link_close: a candump log whose last buffered frames cannot be written (/dev/full:
 * the write happens at fclose) is reported on stderr, not dropped silently (MISRA 17.7 fix). */
static void test_link_close_reports_lost_log(void)
{
    ts_host_link_t l;
    memset(&l, 0, sizeof l);
    l.dev.fd = -1;
    l.log = fopen("/dev/full", "w");
    CU_ASSERT_PTR_NOT_NULL_FATAL(l.log);
    fputs("(0.000000) can0 123#00\n", l.log); /* buffered */
    char path[] = "/tmp/test_can_host_stderr_XXXXXX";
    int fd = mkstemp(path);
    CU_ASSERT_FATAL(fd >= 0);
    fflush(stderr);
    int saved = dup(2);
    dup2(fd, 2);
    ts_host_link_close(&l);
    fflush(stderr);
    dup2(saved, 2);
    close(saved);
    char msg[256] = {0};
    ssize_t n = pread(fd, msg, sizeof msg - 1, 0);
    close(fd);
    unlink(path);
    CU_ASSERT(n > 0 && strstr(msg, "can log: closing failed") != NULL);
    CU_ASSERT_PTR_NULL(l.log);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"open: filters, error mask, bind; missing interface",
         test_open_sets_filters_error_mask_and_binds},
        {"acceptance filters split the frame set by direction",
         test_filters_split_the_frame_set_by_direction},
        {"ENOBUFS retried, then sent once", test_enobufs_retried_then_sent},
        {"ENOBUFS persistent: frame dropped and counted", test_enobufs_persistent_drops_frame},
        {"EINTR, hard write errors, malformed frames", test_other_write_errors},
        {"receive timeouts counted, EINTR survives", test_receive_timeouts_counted},
        {"error frames counted and skipped, short reads, peer gone",
         test_error_frames_counted_and_skipped},
        {"SLCAN pty: frames, malformed lines, timeouts, peer gone", test_slcan_pty_counters},
        {"link close: a lost candump log is reported", test_link_close_reports_lost_log},
    };
    return TS_RUN_SUITE("can_host", cases);
}

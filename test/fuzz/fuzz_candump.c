/* Fuzz target candump: the candump log line parser (src/port/host/can_log.c).
 * Property: a parsed frame passes ts_can_frame_check; written back with ts_canlog_write it parses
 * to the same time, interface and frame. */
#define _POSIX_C_SOURCE 200809L /* fmemopen */
#include <stdio.h>
#include <string.h>
#include "fuzz_common.h"
#include "topspin/port_host.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char line[256];
    if (size >= sizeof line)
        return 0;
    memcpy(line, data, size);
    line[size] = '\0';
    int64_t t;
    char iface[32];
    ts_can_frame_t f;
    if (ts_canlog_parse(line, &t, iface, sizeof iface, &f) != TS_OK)
        return 0;
    FZ_CHECK(ts_can_frame_check(&f) == TS_OK);
    FZ_CHECK(strlen(iface) < sizeof iface);
    if (t < 0)
        return 0; /* negative times are not written by candump */
    char out[256];
    FILE *fp = fmemopen(out, sizeof out, "w");
    FZ_CHECK(fp != NULL);
    FZ_CHECK(ts_canlog_write(fp, t, iface[0] ? iface : "can0", &f) > 0);
    fclose(fp);
    int64_t t2;
    char iface2[32];
    ts_can_frame_t g;
    FZ_CHECK(ts_canlog_parse(out, &t2, iface2, sizeof iface2, &g) == TS_OK);
    FZ_CHECK(t2 == t && g.id == f.id && g.dlc == f.dlc && g.flags == f.flags);
    FZ_CHECK(iface[0] == '\0' || strcmp(iface, iface2) == 0);
    if (!(f.flags & TS_CAN_FLAG_RTR))
        FZ_CHECK(memcmp(g.data, f.data, f.dlc) == 0);
    return 0;
}

/* can_log.c's recording tap stamps frames with the host clock (can_host.c, not linked here: it
 * opens sockets); the parser under test never calls it. */
int64_t ts_host_realtime_us(void)
{
    return 0;
}

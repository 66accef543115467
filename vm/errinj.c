/* errinj IFACE N PERIOD_MS: write N CAN error frames (can_id with CAN_ERR_FLAG) on IFACE, one
 * every PERIOD_MS, cycling through error classes (bus error, protocol violation, controller
 * warning, no ACK, transceiver error, RX overflow). On vcan the CAN core loops them back to the
 * other sockets of the interface, and af_can hands a frame with CAN_ERR_FLAG only to sockets
 * whose CAN_RAW_ERR_FILTER mask matches its class: the SocketCAN system test (vm/init) runs it
 * during a lockstep run to check that both ends count them (can.error_frames) and that the
 * run's result does not change. Prints "errinj.sent=N" (frames the kernel accepted) and
 * "errinj.overflow=M" (how many of them were RX overflows). */
#define _GNU_SOURCE
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: errinj IFACE N PERIOD_MS\n");
        return 2;
    }
    int n = atoi(argv[2]), period_ms = atoi(argv[3]);
    int fd = socket(PF_CAN, SOCK_RAW, CAN_RAW);
    struct sockaddr_can a;
    memset(&a, 0, sizeof a);
    a.can_family = AF_CAN;
    a.can_ifindex = (int)if_nametoindex(argv[1]);
    can_err_mask_t none = 0;
    struct can_filter nothing = {0, 0};
    /* this socket receives nothing: no filters match, no error classes */
    if (fd < 0 || !a.can_ifindex ||
        setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, &nothing, 0) < 0 ||
        setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &none, sizeof none) < 0 ||
        bind(fd, (struct sockaddr *)&a, sizeof a) < 0) {
        perror("errinj");
        return 1;
    }
    /* the 6th kind is a controller RX overflow: the receivers count it also as frames lost */
    static const canid_t classes[] = {CAN_ERR_BUSERROR, CAN_ERR_PROT, CAN_ERR_CRTL,
                                      CAN_ERR_ACK,      CAN_ERR_TRX,  CAN_ERR_CRTL};
    int sent = 0, overflow = 0;
    for (int i = 0; i < n; i++) {
        struct can_frame cf;
        memset(&cf, 0, sizeof cf);
        int k = i % 6;
        cf.can_id = CAN_ERR_FLAG | classes[k];
        cf.can_dlc = CAN_ERR_DLC;
        if (k == 2)
            cf.data[1] = CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING; /* no frame lost */
        if (k == 5)
            cf.data[1] = CAN_ERR_CRTL_RX_OVERFLOW;
        if (k == 1) {
            cf.data[2] = CAN_ERR_PROT_BIT;
            cf.data[3] = CAN_ERR_PROT_LOC_ID28_21;
        }
        if (write(fd, &cf, sizeof cf) == (ssize_t)sizeof cf) {
            sent++;
            overflow += k == 5;
        } else {
            perror("errinj: write");
        }
        struct timespec ts = {period_ms / 1000, (long)(period_ms % 1000) * 1000000L};
        nanosleep(&ts, NULL);
    }
    printf("errinj.sent=%d\nerrinj.overflow=%d\n", sent, overflow);
    close(fd);
    return sent == n ? 0 : 1;
}

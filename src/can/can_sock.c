/*
 * can_sock.c - SocketCAN raw socket (Linux Documentation/networking/can.rst,
 * "RAW protocol sockets with can_filters"; linux/can/error.h for the error
 * frame classes).
 */
#include "can_sock.h"
#include "rwbus_link.h"

#include <errno.h>
#include <fcntl.h>
#include <string.h>
#include <unistd.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>

#ifndef SO_RXQ_OVFL
#define SO_RXQ_OVFL 40
#endif

const char *nadir_can_open_hint(int err)
{
    if (err == -EAFNOSUPPORT || err == -EPROTONOSUPPORT) {
        return " (the kernel has no CAN: modprobe vcan (and can, can_raw), or run "
               "tests/test_can_vcan.sh, which boots a kernel that has it)";
    }
    if (err == -ENODEV) {
        return " (no such interface; a virtual one: modprobe vcan && ip link add dev "
               "vcan0 type vcan && ip link set vcan0 up)";
    }
    return "";
}

int nadir_can_sock_open(nadir_can_sock_t *s, const char *ifname,
                        const nadir_can_filter_t *filt, size_t nfilt,
                        int errors)
{
    struct can_filter kf[NADIR_CAN_MAX_FILTERS];
    struct sockaddr_can addr;
    struct ifreq ifr;
    can_err_mask_t emask;
    int fd, one = 1, fl;
    size_t i;
    if (s == NULL || ifname == NULL || strlen(ifname) >= IFNAMSIZ ||
        ifname[0] == '\0' || nfilt > NADIR_CAN_MAX_FILTERS ||
        (nfilt > 0 && filt == NULL)) {
        return -EINVAL;
    }
    fd = socket(PF_CAN, SOCK_RAW, CAN_RAW);
    if (fd < 0) {
        return -errno;
    }
    memset(&ifr, 0, sizeof ifr);
    memcpy(ifr.ifr_name, ifname, strlen(ifname) + 1u);
    if (ioctl(fd, SIOCGIFINDEX, &ifr) < 0) {
        int e = errno;
        close(fd);
        return e == ENODEV ? -ENODEV : -e;
    }
    for (i = 0; i < nfilt; i++) {
        /* EFF and RTR bits in the mask: only standard data frames match */
        kf[i].can_id = filt[i].id & CAN_SFF_MASK;
        kf[i].can_mask = (filt[i].mask & CAN_SFF_MASK) | CAN_EFF_FLAG |
                         CAN_RTR_FLAG;
    }
    if (nfilt > 0 &&
        setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, kf,
                   (socklen_t)(nfilt * sizeof kf[0])) < 0) {
        int e = errno;
        close(fd);
        return -e;
    }
    emask = errors ? CAN_ERR_MASK : 0;
    if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &emask,
                   sizeof emask) < 0) {
        int e = errno;
        close(fd);
        return -e;
    }
    /* never our own frames back (the default, made explicit: a frame with
     * the master's identifiers that arrives is another master's) */
    {
        int zero = 0;
        if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_RECV_OWN_MSGS, &zero,
                       sizeof zero) < 0) {
            int e = errno;
            close(fd);
            return -e;
        }
    }
    /* the kernel reports frames it dropped for us (receive queue full) */
    (void)setsockopt(fd, SOL_SOCKET, SO_RXQ_OVFL, &one, sizeof one);
    fl = fcntl(fd, F_GETFL, 0);
    if (fl < 0 || fcntl(fd, F_SETFL, fl | O_NONBLOCK) < 0) {
        int e = errno;
        close(fd);
        return -e;
    }
    memset(&addr, 0, sizeof addr);
    addr.can_family = AF_CAN;
    addr.can_ifindex = ifr.ifr_ifindex;
    if (bind(fd, (struct sockaddr *)&addr, sizeof addr) < 0) {
        int e = errno;
        close(fd);
        return -e;
    }
    s->fd = fd;
    s->drops_seen = 0;
    s->rx_dropped = s->rx_frames = s->rx_errors = 0;
    s->tx_frames = s->tx_errors = 0;
    return 0;
}

int nadir_can_sock_send(nadir_can_sock_t *s, const nadir_can_frame_t *f)
{
    struct can_frame kf;
    ssize_t n;
    if (s == NULL || f == NULL || s->fd < 0 || f->dlc > 8u) {
        return -EINVAL;
    }
    memset(&kf, 0, sizeof kf);
    kf.can_id = f->id & ((f->flags & NADIR_CAN_FLAG_EFF) ? CAN_EFF_MASK
                                                          : CAN_SFF_MASK);
    if (f->flags & NADIR_CAN_FLAG_EFF) {
        kf.can_id |= CAN_EFF_FLAG;
    }
    if (f->flags & NADIR_CAN_FLAG_RTR) {
        kf.can_id |= CAN_RTR_FLAG;
    }
    if (f->flags & NADIR_CAN_FLAG_ERR) {
        kf.can_id |= CAN_ERR_FLAG;
    }
    kf.can_dlc = f->dlc;
    memcpy(kf.data, f->data, 8);
    n = write(s->fd, &kf, sizeof kf);
    if (n != (ssize_t)sizeof kf) {
        int e = n < 0 ? errno : EIO;
        s->tx_errors++;
        return -e;
    }
    s->tx_frames++;
    return 0;
}

/* linux/can/error.h classes -> NADIR_RW_BUS_* */
static uint32_t error_flags(const struct can_frame *kf)
{
    uint32_t id = kf->can_id, b = 0;
    if (id & CAN_ERR_BUSOFF) {
        b |= NADIR_RW_BUS_OFF;
    }
    if (id & CAN_ERR_RESTARTED) {
        b |= NADIR_RW_BUS_RESTARTED;
    }
    if (id & CAN_ERR_ACK) {
        b |= NADIR_RW_BUS_NO_ACK;
    }
    if (id & CAN_ERR_TX_TIMEOUT) {
        b |= NADIR_RW_BUS_TX_FAIL;
    }
    if (id & (CAN_ERR_PROT | CAN_ERR_BUSERROR | CAN_ERR_TRX)) {
        b |= NADIR_RW_BUS_PROTOCOL;
    }
    if ((id & CAN_ERR_CRTL) && kf->can_dlc >= 2u) {
        uint8_t c = kf->data[1];
        if (c & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) {
            b |= NADIR_RW_BUS_PASSIVE;
        }
        if (c & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) {
            b |= NADIR_RW_BUS_WARNING;
        }
        if (c & (CAN_ERR_CRTL_RX_OVERFLOW | CAN_ERR_CRTL_TX_OVERFLOW)) {
            b |= NADIR_RW_BUS_RX_OVERFLOW;
        }
    }
    return b;
}

int nadir_can_sock_recv(nadir_can_sock_t *s, nadir_can_frame_t *f,
                        uint32_t *bus)
{
    struct can_frame kf;
    struct iovec iov;
    struct msghdr mh;
    union {
        char buf[CMSG_SPACE(sizeof(uint32_t))];
        struct cmsghdr align;
    } ctl;
    struct cmsghdr *c;
    ssize_t n;
    uint32_t flags = 0;
    if (s == NULL || f == NULL || bus == NULL || s->fd < 0) {
        return -EINVAL;
    }
    *bus = 0;
    iov.iov_base = &kf;
    iov.iov_len = sizeof kf;
    memset(&mh, 0, sizeof mh);
    mh.msg_iov = &iov;
    mh.msg_iovlen = 1;
    mh.msg_control = ctl.buf;
    mh.msg_controllen = sizeof ctl.buf;
    n = recvmsg(s->fd, &mh, MSG_DONTWAIT);
    if (n < 0) {
        if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) {
            return 0;
        }
        return -errno;
    }
    if (n != (ssize_t)sizeof kf) {
        return 0; /* not a classic frame (CAN FD is not enabled): ignore */
    }
    for (c = CMSG_FIRSTHDR(&mh); c != NULL; c = CMSG_NXTHDR(&mh, c)) {
        if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_RXQ_OVFL) {
            uint32_t drops;
            memcpy(&drops, CMSG_DATA(c), sizeof drops);
            if (drops != s->drops_seen) {
                s->rx_dropped += drops - s->drops_seen;
                s->drops_seen = drops;
                flags |= NADIR_RW_BUS_RX_OVERFLOW;
            }
        }
    }
    *bus = flags;
    if (kf.can_id & CAN_ERR_FLAG) {
        s->rx_errors++;
        *bus = flags | error_flags(&kf);
        return 2;
    }
    s->rx_frames++;
    f->flags = 0;
    if (kf.can_id & CAN_EFF_FLAG) {
        f->flags |= NADIR_CAN_FLAG_EFF;
        f->id = kf.can_id & CAN_EFF_MASK;
    } else {
        f->id = kf.can_id & CAN_SFF_MASK;
    }
    if (kf.can_id & CAN_RTR_FLAG) {
        f->flags |= NADIR_CAN_FLAG_RTR;
    }
    f->dlc = kf.can_dlc;
    memcpy(f->data, kf.data, 8);
    return 1;
}

int nadir_can_sock_fd(const nadir_can_sock_t *s)
{
    return s == NULL ? -1 : s->fd;
}

void nadir_can_sock_close(nadir_can_sock_t *s)
{
    if (s != NULL && s->fd >= 0) {
        close(s->fd);
        s->fd = -1;
    }
}

/*
 * can_sock.h - SocketCAN transport (Linux): one raw CAN socket,
 * non-blocking, kernel filters for the bus's identifiers, controller error
 * frames subscribed and translated to NADIR_RW_BUS_* conditions.
 *
 * Nothing here blocks: a send that the kernel cannot queue (-ENOBUFS when
 * the interface queue is full, as on a bus with nobody acknowledging;
 * -EAGAIN when the socket buffer is full; -ENETDOWN after bus-off on some
 * controllers) returns at once with that value and the frame is dropped.
 */
#ifndef NADIR_CAN_SOCK_H
#define NADIR_CAN_SOCK_H

#include <stddef.h>
#include <stdint.h>

#include "rwbus.h"
#include "rwbus_link.h"

#ifdef __cplusplus
extern "C" {
#endif

/** A receive filter on standard (11-bit) data frames: a frame passes if
 *  (id & mask) == (filter.id & mask).  Extended and RTR frames never pass. */
typedef struct {
    uint32_t id;
    uint32_t mask;
} nadir_can_filter_t;

/** Most filters one socket takes. */
#define NADIR_CAN_MAX_FILTERS 8u

/** An open socket (caller-owned). */
typedef struct {
    int fd;                 /**< -1 when closed */
    uint32_t drops_seen;    /**< kernel's cumulative drop count so far */
    uint32_t rx_dropped;    /**< frames the kernel dropped for this socket */
    uint32_t rx_frames;
    uint32_t rx_errors;     /**< error frames received */
    uint32_t tx_frames;
    uint32_t tx_errors;     /**< sends that failed */
} nadir_can_sock_t;

/**
 * Open a raw CAN socket on ifname.
 *
 * Given:   ifname   interface name (vcan0, can0, ...)
 *          filt     nfilt filters (nfilt 0: every standard data frame)
 *          errors   non-zero: also receive controller error frames
 * Returned: s
 * Notes:   The socket never receives the frames it sent itself
 *          (CAN_RAW_RECV_OWN_MSGS is set to 0), but it does receive those
 *          of other sockets on the same interface.
 * Returns: 0; -EINVAL (NULL, name too long, nfilt > NADIR_CAN_MAX_FILTERS);
 *          -ENODEV (no such interface); another negative errno value from
 *          socket/bind/setsockopt (-EAFNOSUPPORT: no CAN in this kernel).
 */
int nadir_can_sock_open(nadir_can_sock_t *s, const char *ifname,
                        const nadir_can_filter_t *filt, size_t nfilt,
                        int errors);

/**
 * What to do about a failed nadir_can_sock_open() (or a driver open that
 * calls it), for its error message: err is its return value (negative).
 * Returns a constant sentence, "" when there is nothing to add.
 * -EAFNOSUPPORT: "the kernel has no CAN: modprobe vcan (and can, can_raw),
 * or run tests/test_can_vcan.sh, which boots a kernel that has it";
 * -ENODEV: how to make a virtual interface.
 */
const char *nadir_can_open_hint(int err);

/** Queue one frame; 0 or a negative errno value (never blocks). */
int nadir_can_sock_send(nadir_can_sock_t *s, const nadir_can_frame_t *f);

/**
 * Take one frame if any.
 *
 * Returned: f        the frame (when 1 is returned)
 *           bus      NADIR_RW_BUS_* conditions carried by an error frame or
 *                    noticed with this frame (receive-queue drops); 0 if none
 * Returns: 1 a data frame in f; 2 an error frame (only bus is meaningful);
 *          0 nothing waiting; a negative errno value (-ENETDOWN, ...).
 */
int nadir_can_sock_recv(nadir_can_sock_t *s, nadir_can_frame_t *f,
                        uint32_t *bus);

/** The file descriptor, for poll()/select(); -1 if closed. */
int nadir_can_sock_fd(const nadir_can_sock_t *s);

/** Close (idempotent). */
void nadir_can_sock_close(nadir_can_sock_t *s);

#ifdef __cplusplus
}
#endif

#endif /* NADIR_CAN_SOCK_H */

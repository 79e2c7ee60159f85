/*
 * rwbus_link.h - what joins a reaction-wheel bus node to its transport:
 * the function that sends a frame, and the bus conditions the transport
 * reports.
 *
 * Both ends of the bus use it: the flight side's master (src/can/
 * rw_master.h, can_sock.h) and the wheel emulator (sim/rw_emu), which is
 * why it lives with the codec and not with either of them.  C99, no OS.
 */
#ifndef NADIR_RWBUS_LINK_H
#define NADIR_RWBUS_LINK_H

#include "rwbus.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Sends one frame; returns 0 or a negative errno value (-ENOBUFS, ...).
 *  Must not block. */
typedef int (*nadir_can_tx_fn)(void *ctx, const nadir_can_frame_t *f);

/** Bus conditions reported by the transport (nadir_rw_master_bus). */
#define NADIR_RW_BUS_OFF         0x01u  /**< controller bus-off */
#define NADIR_RW_BUS_PASSIVE     0x02u  /**< controller error-passive */
#define NADIR_RW_BUS_WARNING     0x04u  /**< error counters above 96 */
#define NADIR_RW_BUS_RESTARTED   0x08u  /**< controller restarted after bus-off */
#define NADIR_RW_BUS_RX_OVERFLOW 0x10u  /**< frames lost in receive queues */
#define NADIR_RW_BUS_TX_FAIL     0x20u  /**< a frame could not be queued */
#define NADIR_RW_BUS_NO_ACK      0x40u  /**< nobody acknowledged a frame */
#define NADIR_RW_BUS_PROTOCOL    0x80u  /**< protocol violation / bus error */

#ifdef __cplusplus
}
#endif

#endif /* NADIR_RWBUS_LINK_H */

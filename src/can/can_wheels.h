/*
 * can_wheels.h - the SocketCAN wheel-bus driver: nadir_wheel_if_t
 * (src/wheel/wheel_if.h) over a CAN interface.
 *
 * It joins the protocol logic (rw_master.h) to a raw CAN socket
 * (can_sock.h).  The caller owns the context struct; nothing is allocated.
 *
 *   nadir_can_wheels_t cw;
 *   nadir_wheel_if_t wif;
 *   if (nadir_can_wheels_open(&cw, "vcan0", 4, &wif) == 0) {
 *       wif.command(wif.ctx, &cmd, now_ns);
 *       wif.poll(wif.ctx, now_ns, st, 4);
 *   }
 *
 * poll() reads at most NADIR_CAN_RX_BATCH frames from the socket, runs the
 * supervision timers and fills the statuses: it never waits.  command()
 * writes at most n + 1 frames: it never waits either.  Both return 0 or a
 * negative errno value.  Supervision time starts at the first command() or
 * poll(); times are the caller's monotonic nanoseconds.
 */
#ifndef NADIR_CAN_WHEELS_H
#define NADIR_CAN_WHEELS_H

#include <stddef.h>
#include <stdint.h>

#include "can_sock.h"
#include "rw_master.h"
#include "wheel_if.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Most frames one poll() takes from the socket (at 100 Hz polling this is
 *  25 600 frames/s, above the 7 400 frames/s a saturated 1 Mbit/s bus of
 *  8-byte frames carries; the rest wait for the next poll). */
#define NADIR_CAN_RX_BATCH 256u

/** The driver (caller-owned). */
typedef struct {
    nadir_can_sock_t sock;
    nadir_rw_master_t m;
    uint8_t started;       /**< supervision clock started */
    uint32_t batch_full;   /**< polls that stopped at NADIR_CAN_RX_BATCH */
} nadir_can_wheels_t;

/**
 * Open the wheel bus on ifname for wheels 1..n with the default
 * supervision settings, and fill the interface.
 *
 * Returns: 0; -EINVAL (NULL); -ERANGE (n = 0 or n > NADIR_MAX_WHEELS);
 *          the negative errno value of nadir_can_sock_open.
 */
int nadir_can_wheels_open(nadir_can_wheels_t *w, const char *ifname,
                          size_t n, nadir_wheel_if_t *out);

/** As nadir_can_wheels_open with settings (NULL: defaults); -EINVAL for
 *  settings nadir_rw_master_init refuses. */
int nadir_can_wheels_open_cfg(nadir_can_wheels_t *w, const char *ifname,
                              size_t n, const nadir_rw_master_cfg_t *cfg,
                              nadir_wheel_if_t *out);

/** The interface functions (also reachable through nadir_wheel_if_t). */
int nadir_can_wheels_command(void *ctx, const nadir_wheel_cmd_t *cmd,
                             uint64_t now_ns);
int nadir_can_wheels_poll(void *ctx, uint64_t now_ns,
                          nadir_wheel_status_t st[], size_t n);

/** NMT to one wheel (1..n) or all (0); see nadir_rw_master_nmt. */
int nadir_can_wheels_nmt(nadir_can_wheels_t *w, unsigned node, unsigned cs,
                         uint64_t now_ns);

/** Drain events (see nadir_rw_master_events). */
size_t nadir_can_wheels_events(nadir_can_wheels_t *w, nadir_rw_event_t ev[],
                               size_t max);

/** Close the socket (idempotent). */
void nadir_can_wheels_close(nadir_can_wheels_t *w);

#ifdef __cplusplus
}
#endif

#endif /* NADIR_CAN_WHEELS_H */

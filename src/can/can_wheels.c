/*
 * can_wheels.c - nadir_wheel_if_t over SocketCAN: rw_master + can_sock.
 */
#include "can_wheels.h"

#include <errno.h>

/* what the flight side listens to: EMCY (and SYNC), status, housekeeping,
 * heartbeat; each function code with node ids 0..15 (others are dropped in
 * the kernel, the codec rejects ids of nodes that are not configured); and
 * the master's own identifiers, NMT and commands, which only another master
 * can have sent (the socket does not receive its own frames,
 * CAN_RAW_RECV_OWN_MSGS off): counted as foreign (rw_master.h) */
static const nadir_can_filter_t RX_FILTERS[] = {
    {NADIR_RWBUS_FC_EMCY, 0x7F0u},
    {NADIR_RWBUS_FC_STATUS, 0x7F0u},
    {NADIR_RWBUS_FC_HK, 0x7F0u},
    {NADIR_RWBUS_FC_HEARTBEAT, 0x7F0u},
    {NADIR_RWBUS_ID_NMT, 0x7FFu},
    {NADIR_RWBUS_FC_CMD, 0x7F0u},
};

static int tx(void *ctx, const nadir_can_frame_t *f)
{
    return nadir_can_sock_send((nadir_can_sock_t *)ctx, f);
}

static void start_clock(nadir_can_wheels_t *w, uint64_t now_ns)
{
    size_t i;
    if (!w->started) {
        w->started = 1;
        w->m.t_open_ns = now_ns;
        for (i = 0; i < NADIR_MAX_WHEELS; i++) {
            w->m.w[i].t_win_ns = now_ns;
        }
    }
}

int nadir_can_wheels_open_cfg(nadir_can_wheels_t *w, const char *ifname,
                              size_t n, const nadir_rw_master_cfg_t *cfg,
                              nadir_wheel_if_t *out)
{
    int rc;
    if (w == NULL || ifname == NULL || out == NULL) {
        return -EINVAL;
    }
    if (n == 0 || n > NADIR_MAX_WHEELS) {
        return -ERANGE;
    }
    w->sock.fd = -1;
    rc = nadir_rw_master_init(&w->m, cfg, n, tx, &w->sock, 0);
    if (rc != 0) {
        return rc;
    }
    rc = nadir_can_sock_open(&w->sock, ifname, RX_FILTERS,
                             sizeof RX_FILTERS / sizeof RX_FILTERS[0], 1);
    if (rc < 0) {
        return rc;
    }
    w->started = 0;
    w->batch_full = 0;
    out->ctx = w;
    out->command = nadir_can_wheels_command;
    out->poll = nadir_can_wheels_poll;
    return 0;
}

int nadir_can_wheels_open(nadir_can_wheels_t *w, const char *ifname,
                          size_t n, nadir_wheel_if_t *out)
{
    return nadir_can_wheels_open_cfg(w, ifname, n, NULL, out);
}

int nadir_can_wheels_command(void *ctx, const nadir_wheel_cmd_t *cmd,
                             uint64_t now_ns)
{
    nadir_can_wheels_t *w = (nadir_can_wheels_t *)ctx;
    if (w == NULL || w->sock.fd < 0) {
        return -EINVAL;
    }
    start_clock(w, now_ns);
    return nadir_rw_master_command(&w->m, cmd, now_ns);
}

int nadir_can_wheels_poll(void *ctx, uint64_t now_ns,
                          nadir_wheel_status_t st[], size_t n)
{
    nadir_can_wheels_t *w = (nadir_can_wheels_t *)ctx;
    nadir_can_frame_t f;
    uint32_t bus;
    unsigned k;
    int rc;
    if (w == NULL || w->sock.fd < 0 || n > w->m.n || (st == NULL && n > 0)) {
        return -EINVAL;
    }
    start_clock(w, now_ns);
    for (k = 0; k < NADIR_CAN_RX_BATCH; k++) {
        rc = nadir_can_sock_recv(&w->sock, &f, &bus);
        if (bus != 0) {
            nadir_rw_master_bus(&w->m, bus, now_ns);
        }
        if (rc == 1) {
            nadir_rw_master_rx(&w->m, &f, now_ns);
        } else if (rc == 0) {
            break;
        } else if (rc < 0) {
            /* interface down or gone: the wheels are out of reach */
            nadir_rw_master_bus(&w->m, NADIR_RW_BUS_OFF, now_ns);
            break;
        }
    }
    if (k == NADIR_CAN_RX_BATCH) {
        w->batch_full++;
    }
    nadir_rw_master_tick(&w->m, now_ns);
    return nadir_rw_master_status(&w->m, now_ns, st, n);
}

int nadir_can_wheels_nmt(nadir_can_wheels_t *w, unsigned node, unsigned cs,
                         uint64_t now_ns)
{
    if (w == NULL || w->sock.fd < 0) {
        return -EINVAL;
    }
    start_clock(w, now_ns);
    return nadir_rw_master_nmt(&w->m, node, cs, now_ns);
}

size_t nadir_can_wheels_events(nadir_can_wheels_t *w, nadir_rw_event_t ev[],
                               size_t max)
{
    return w == NULL ? 0 : nadir_rw_master_events(&w->m, ev, max);
}

void nadir_can_wheels_close(nadir_can_wheels_t *w)
{
    if (w != NULL) {
        nadir_can_sock_close(&w->sock);
    }
}

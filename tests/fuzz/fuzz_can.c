/*
 * fuzz_can.c - libFuzzer target: decoding of reaction-wheel bus frames
 * (nadir_rwbus_decode, src/rwbus/rwbus.c) and the master that consumes them
 * (nadir_rw_master_rx, src/can/rw_master.c).
 *
 * The input is a sequence of 16-byte records: identifier (4 bytes, little
 * endian), DLC, flags, 8 data bytes, and a time step in ms (2 bytes).  Each
 * frame is decoded; an accepted frame must encode again, and that frame
 * must decode and encode once more to the very same frame (the codec is a
 * fixed point after one round).  Every frame, accepted or not, then goes to
 * a master of four wheels, whose tick runs at the record's time.
 */
#include <stdlib.h>
#include <string.h>

#include "rw_master.h"
#include "rwbus.h"

#define RECORD 16
#define N_WHEELS 4

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size);

static int tx_none(void *ctx, const nadir_can_frame_t *f)
{
    (void)ctx;
    (void)f;
    return 0;
}

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size)
{
    static nadir_rw_master_t m;
    nadir_rw_master_cfg_t cfg;
    nadir_rwbus_stats_t stats;
    uint64_t now = 1000000000ull;
    size_t off;
    nadir_rw_master_cfg_default(&cfg);
    if (nadir_rw_master_init(&m, &cfg, N_WHEELS, tx_none, NULL, now) != 0) {
        abort();
    }
    memset(&stats, 0, sizeof stats);
    for (off = 0; off + RECORD <= size; off += RECORD) {
        const unsigned char *r = data + off;
        nadir_can_frame_t f, f2, f3;
        nadir_rwbus_msg_t msg, msg2;
        nadir_rwbus_reject_t why;
        memset(&f, 0, sizeof f);
        f.id = (uint32_t)r[0] | (uint32_t)r[1] << 8 | (uint32_t)r[2] << 16
               | (uint32_t)r[3] << 24;
        f.dlc = r[4];
        f.flags = r[5];
        memcpy(f.data, r + 6, 8);
        now += 1000000ull * ((uint64_t)r[14] | (uint64_t)r[15] << 8);
        if (nadir_rwbus_decode(&f, &msg, &why, &stats) == 0) {
            memset(&f2, 0, sizeof f2);
            memset(&f3, 0, sizeof f3);
            if (nadir_rwbus_encode(&msg, &f2) != 0
                || nadir_rwbus_decode(&f2, &msg2, NULL, NULL) != 0
                || nadir_rwbus_encode(&msg2, &f3) != 0
                || f2.id != f3.id || f2.dlc != f3.dlc || f2.flags != f3.flags
                || memcmp(f2.data, f3.data, sizeof f2.data) != 0) {
                abort();   /* decode and encode disagree */
            }
        }
        nadir_rw_master_rx(&m, &f, now);
        nadir_rw_master_tick(&m, now);
    }
    return 0;
}

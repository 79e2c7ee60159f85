/*
 * bridge.h - the LCM bridge of the flight module.
 *
 * Out: the state (fsw_state_t), the wheels' status (wheel_report_t) and
 * events/health (fsw_event_t), each encoded into a buffer of the bridge
 * (no allocation per message) and published on a configurable channel.
 * In: wheel commands (wheel_command_t).  Every message on the command
 * channel is authenticated and checked (nadir_lcm_cmd_check,
 * docs/security.md) before anything is applied; a
 * message that fails a check is rejected, counted by reason and reported
 * with an event, never applied, and never a crash.  A valid command goes
 * to the wheels through the wheel interface (src/wheel/wheel_if.h).
 *
 * Watchdog: the wheels start in safe mode (every wheel IDLE: zero motor
 * torque).  The first valid command leaves it (event WATCHDOG_CLEAR); when
 * no valid command arrives within the timeout_s of the last one, the
 * bridge commands every wheel IDLE and reports WATCHDOG_TRIP, until the
 * next valid command.
 *
 * Time: the caller sets the flight module's clock (nadir_bridge_set_time,
 * monotonic ns, and the epoch) before it handles messages or ticks the
 * watchdog, so that software-in-the-loop runs faster than real time keep
 * consistent timeouts.  Latency statistics (command utime to applied) use
 * the host's wall clock.
 *
 * One thread: call every function from the thread that owns the bridge
 * (liblcm handlers run inside nadir_bridge_poll).
 *
 * Errors: a function that can fail returns 0 (or the count it states) or a
 * negative errno value (src/adapter/adapter_errno.h, docs/conventions.md
 * "Errors").
 */
#ifndef NADIR_LCM_BRIDGE_H
#define NADIR_LCM_BRIDGE_H

#include <errno.h>
#include <stddef.h>
#include <stdint.h>

#include <lcm/lcm.h>

#include "cmd_auth.h"
#include "nadir/nadir.h"
#include "wheel_if.h"

#if NADIR_MAX_WHEELS != 8
#error "lcmtypes/*.lcm size their wheel arrays 8: change them with NADIR_MAX_WHEELS"
#endif

/** Longest channel name, bytes with the NUL (LCM allows 63 characters). */
#define NADIR_BRIDGE_CHAN_LEN 64
/** Encode buffer: larger than every nadir message (checked at init). */
#define NADIR_BRIDGE_BUF_LEN 4096
/** Rejection reasons counted (index = REJ_* of fsw_event_t). */
#define NADIR_BRIDGE_N_REASONS 16
/** Latency histogram: bins per factor of two, and bins (1 ns .. 2^42 ns =
 *  4398 s: above the hour beyond which a latency is not recorded). */
#define NADIR_BRIDGE_LAT_BINS_PER_OCTAVE 16
#define NADIR_BRIDGE_LAT_BINS (42 * NADIR_BRIDGE_LAT_BINS_PER_OCTAVE)
/** Most rejection events published per second of the flight clock (the
 *  counters still count every rejection; the next event carries them). */
#define NADIR_BRIDGE_MAX_REJECT_EVENTS_PER_S 20
/** Default largest step of seq within a session (the window). */
#define NADIR_BRIDGE_SEQ_WINDOW 100000
/** Default largest |receiver's wall clock - command utime|, s. */
#define NADIR_BRIDGE_MAX_AGE_S 10.0
/** Most messages handled by one nadir_bridge_poll. */
#define NADIR_BRIDGE_MAX_PER_POLL 1000

/** Default channels. */
#define NADIR_CHAN_STATE "NADIR_STATE"
#define NADIR_CHAN_CMD "NADIR_WHEEL_CMD"
#define NADIR_CHAN_STATUS "NADIR_WHEEL_STATUS"
#define NADIR_CHAN_EVENT "NADIR_EVENT"

/** What a command is checked against. */
typedef struct {
    size_t n_wheels;                         /**< configured wheel count */
    double max_torque_N_m[NADIR_MAX_WHEELS]; /**< |setpoint| in TORQUE mode */
    double max_speed_rad_s[NADIR_MAX_WHEELS];/**< |setpoint| in SPEED mode */
    double timeout_max_s;                    /**< largest timeout_s accepted */
    int64_t seq_window;                      /**< largest seq step in a session, >= 1 */
    double max_age_s;                        /**< largest |now - utime|, s, > 0 */
} nadir_cmd_limits_t;

/** What a command is checked against besides the limits: the keys and
 *  what the receiver remembers of the last accepted command. */
typedef struct {
    const nadir_keyring_t *keys;  /**< NULL: insecure, no MAC checked */
    int64_t session;              /**< of the last accepted (0: none yet) */
    int64_t last_seq;             /**< of the last accepted */
    int64_t last_utime_us;        /**< of the last accepted */
    int64_t now_us;               /**< the receiver's wall clock, us since 1970 */
} nadir_cmd_ctx_t;

/** What an accepted command said besides the wheel setpoints. */
typedef struct {
    int64_t seq, session, state_seq, utime_us;
    int32_t key_id;
} nadir_cmd_info_t;

/** Why a command was rejected (fsw_event_t REJ_*). */
typedef struct {
    int reason;      /**< REJ_*, 0 = accepted */
    int wheel;       /**< wheel concerned, -1 none */
    double value;    /**< offending value */
    int64_t seq;     /**< the command's seq when it decoded, else 0 */
} nadir_cmd_verdict_t;

/**
 * Check one raw message from the command channel.
 *
 * Given:   data, size   the message as received
 *          lim          limits
 *          ctx          keys (NULL: insecure) and the last accepted command
 * Returned: out         the command for the wheel interface (only when
 *                       accepted)
 *          info         (may be NULL) seq, session, state_seq, utime,
 *                       key_id of an accepted command
 *          v            verdict: reason 0 when accepted
 * Returns: the reason (0 accepted, else REJ_*).
 * Notes:   order of the checks, the first failure decides:
 *          size (exactly the encoded size of wheel_command_t), decode
 *          (fingerprint); then authentication, before any field is
 *          trusted (unless ctx->keys is NULL): key_id 0 (NO_MAC), key_id
 *          not in the ring (UNKNOWN_KEY), MAC (BAD_MAC); then wheel count,
 *          non-finite timeout or setpoint, mode, setpoint range, timeout
 *          range; then freshness and order: session 0 (REPLAY), utime
 *          <= 0 or |now - utime| > max_age_s (STALE), seq <= 0 (SEQ_STALE);
 *          in the session of the last accepted command: seq equal
 *          (SEQ_REPEATED), below (SEQ_STALE), more than seq_window above
 *          (WINDOW); another session: utime not after that of the last
 *          accepted command (REPLAY), seq above seq_window (WINDOW: a new
 *          session starts at 1).  The first command of all (ctx->session 0)
 *          may have any seq >= 1.  Only the first n_wheels entries are
 *          checked and used.  No integer arithmetic on a received value
 *          can overflow.
 */
int nadir_lcm_cmd_check(const void *data, size_t size,
                        const nadir_cmd_limits_t *lim, const nadir_cmd_ctx_t *ctx,
                        nadir_wheel_cmd_t *out, nadir_cmd_info_t *info,
                        nadir_cmd_verdict_t *v);

/** Short name of a REJ_* reason ("size", "decode", ...). */
const char *nadir_lcm_reject_str(int reason);

/** Configuration of a bridge. */
typedef struct {
    const char *url;   /**< LCM URL; NULL: LCM_DEFAULT_URL or liblcm's
                            default (only when the bridge creates the lcm) */
    char chan_state[NADIR_BRIDGE_CHAN_LEN];
    char chan_cmd[NADIR_BRIDGE_CHAN_LEN];
    char chan_status[NADIR_BRIDGE_CHAN_LEN];
    char chan_event[NADIR_BRIDGE_CHAN_LEN];
    nadir_cmd_limits_t lim;
    nadir_keyring_t keys; /**< pre-shared keys (--key-file); wiped by
                               nadir_bridge_close */
    int insecure;      /**< no keys: accept commands without a MAC, and say
                            so in every state and event (--insecure) */
    int verbose;       /**< print events on stderr */
} nadir_bridge_cfg_t;

/** Counters (also in every fsw_event_t). */
typedef struct {
    int64_t received, accepted, rejected;
    int64_t by_reason[NADIR_BRIDGE_N_REASONS];
    int64_t watchdog_trips;
    int64_t limit_substep, limit_torque, limit_speed;
    int64_t wheel_if_errors;
    int64_t steps;
    int64_t publish_errors;
    int64_t seq_gap;          /**< seq skipped within a session */
    int64_t os_drops;         /**< kernel drops on our UDP sockets (they
                                   are this process's: since start), as
                                   of the last HEALTH/START/STOP event;
                                   -1: cannot tell (memq://, no /proc) */
} nadir_bridge_counters_t;

/** Extra telemetry of a state beyond nadir_state_t. */
typedef struct {
    double mjd_utc;
    double t_s;                      /**< since the start of the run */
    double lat_rad, lon_rad, h_m;
    double pointing_error_rad;
    double density_kg_m3, sun_fraction;
    double torque_gg_body_N_m[3];
    double torque_aero_body_N_m[3];
    double torque_srp_body_N_m[3];
    int32_t faults;                  /**< FAULT_* of fsw_state_t */
} nadir_state_extra_t;

/** The bridge. */
typedef struct {
    lcm_t *lcm;
    int own_lcm;
    lcm_t *log;                      /**< file:// log, or NULL */
    nadir_bridge_cfg_t cfg;
    nadir_wheel_if_t wif;
    lcm_subscription_t *sub;
    /* clock */
    uint64_t now_ns;
    int64_t t_tt_ns;
    /* commands */
    int64_t last_seq;                /**< last accepted (0 none) */
    int64_t session;                 /**< session of the last accepted (0 none) */
    int64_t last_utime_us;           /**< utime of the last accepted */
    int64_t last_state_seq;          /**< state_seq of the last accepted */
    uint64_t t_last_valid_ns;
    double timeout_s;
    int have_cmd;
    int safe;                        /**< wheels held IDLE */
    nadir_wheel_cmd_t applied;       /**< what the wheels were last sent */
    uint64_t t_safe_sent_ns;         /**< when the safe command was last sent */
    uint64_t rej_window_ns;          /**< start of the rejection-event window */
    int rej_in_window;               /**< rejection events in it */
    int64_t rej_events_suppressed;
    /* outputs */
    int64_t seq_state, seq_status, seq_event;
    uint32_t last_flags;             /**< for edge-triggered LIMIT events */
    nadir_bridge_counters_t cnt;
    /* performance */
    double cpu_step_sum_s, cpu_step_max_s;
    uint32_t lat_hist[NADIR_BRIDGE_LAT_BINS];
    int64_t n_lat;
    double lat_max_s;
    uint8_t buf[NADIR_BRIDGE_BUF_LEN];
} nadir_bridge_t;

/** Default channels, no URL, no keys, seq window and maximum age. */
void nadir_bridge_cfg_default(nadir_bridge_cfg_t *cfg);

/**
 * Start a bridge: use lcm (not owned) or, when NULL, create one from
 * cfg->url; subscribe to the command channel; wheels start in safe mode
 * (an IDLE command is sent through wif).  A configuration with no key
 * and not insecure is refused; with insecure, a KIND_INSECURE event is
 * published and every state and event says so.
 * Returns 0; -EINVAL (NULL, a bad configuration, no key and not
 * insecure); -E2BIG (a message type larger than NADIR_BRIDGE_BUF_LEN);
 * -EIO (libsodium, lcm_create or the subscription failed).  Nothing is
 * left open on a refusal.
 */
int nadir_bridge_init(nadir_bridge_t *b, const nadir_bridge_cfg_t *cfg,
                      lcm_t *lcm, nadir_wheel_if_t wif);

/** Also write every message published and received into an LCM log
 *  (file:// provider, mode w).  Returns 0; -EINVAL (NULL or empty path,
 *  or a '?' in it, which liblcm would read as a URL option); -EEXIST (the
 *  path exists and is not a regular file: a link, fifo or device is not
 *  replaced or written through); -EBUSY (a log is open); -ENAMETOOLONG;
 *  -EIO (lcm_create failed). */
int nadir_bridge_open_log(nadir_bridge_t *b, const char *path);

/** Close the log, unsubscribe, destroy an owned lcm. */
void nadir_bridge_close(nadir_bridge_t *b);

/** The flight module's clock for what follows: monotonic ns, epoch. */
void nadir_bridge_set_time(nadir_bridge_t *b, uint64_t now_ns, int64_t t_tt_ns);

/**
 * Handle what arrived: waits up to timeout_ms (0: do not wait) for the
 * first message, then handles every message already queued (at most
 * NADIR_BRIDGE_MAX_PER_POLL).  Returns the number handled, or -EIO when
 * liblcm reports an error.
 */
int nadir_bridge_poll(nadir_bridge_t *b, int timeout_ms);

/** Watchdog: safe mode when the last valid command is older than its
 *  timeout (and, in safe mode, the IDLE command repeated every half
 *  timeout_max_s so that the wheels never time out on their own).
 *  Returns 1 when it tripped now, else 0. */
int nadir_bridge_tick(nadir_bridge_t *b);

/** Account for one propagator step: flags raised (LIMIT events on the
 *  rising edge of each flag) and its CPU time, s. */
void nadir_bridge_note_step(nadir_bridge_t *b, uint32_t flags, double cpu_s);

/** Publish a state.  Returns 0; -E2BIG (n_wheels above NADIR_MAX_WHEELS,
 *  nothing sent); -EINVAL (it did not encode); -EIO (liblcm refused it). */
int nadir_bridge_publish_state(nadir_bridge_t *b, const nadir_state_t *s,
                               size_t n_wheels, const nadir_state_extra_t *x);

/** Publish the wheels' status.  Returns 0; -E2BIG (n above
 *  NADIR_MAX_WHEELS); -EINVAL (st NULL with n > 0); -EIO (liblcm). */
int nadir_bridge_publish_status(nadir_bridge_t *b,
                                const nadir_wheel_status_t st[], size_t n);

/** Publish an event of the given kind with the counters.  Returns 0,
 *  -EINVAL or -EIO as nadir_bridge_publish_state. */
int nadir_bridge_event(nadir_bridge_t *b, int kind, int reason, int64_t seq,
                       int wheel, double value, int32_t flags);

/**
 * Latency percentile (0..1) of the accepted commands, s (0 if none): the
 * geometric centre of the histogram bin that holds it (bins of 1/16
 * octave: within 2.2 % of the exact percentile of the samples), and never
 * above the largest latency recorded, so that p50 <= p99 <= max.
 */
double nadir_bridge_latency_pct(const nadir_bridge_t *b, double pct);

/** Record one command latency, ns (the bridge does, for each accepted
 *  command); values outside 0 .. 1 h are ignored, below 1 ns count as 1. */
void nadir_bridge_latency_record_ns(nadir_bridge_t *b, int64_t lat_ns);

/**
 * Datagrams the kernel dropped on this process's UDP sockets (the drops
 * column of /proc/self/net/udp and udp6 for the socket inodes among
 * /proc/self/fd), summed; bounded reads.  Returns the count, or -1 when
 * it cannot tell (a value, published as such, not an error code).
 */
int64_t nadir_lcm_os_drops(void);

/** Host wall clock, us since 1970 (the utime of messages). */
int64_t nadir_lcm_utime_now(void);

#endif /* NADIR_LCM_BRIDGE_H */

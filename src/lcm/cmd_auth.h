/*
 * cmd_auth.h - authentication of wheel commands (docs/security.md).
 *
 * Every wheel_command_t carries a MAC: HMAC-SHA-512-256 (libsodium's
 * crypto_auth, 32 bytes) with a pre-shared 32-byte key, named by key_id,
 * over the canonical encoding below (not over lcm-gen's encoding).  The
 * receiver holds a small keyring (up to NADIR_KEYRING_MAX keys by id, so
 * that keys can rotate) and verifies with crypto_auth_verify (constant
 * time).  No cryptography is written here: libsodium does all of it.
 *
 * Canonical encoding (NADIR_CMD_CANON_LEN = 125 bytes, big-endian):
 *   "NADIRWC1"            8 bytes, domain and version tag
 *   key_id                u32 (two's complement of the int32)
 *   session, seq, utime, state_seq   4 x u64 (two's complement)
 *   n_wheels              u8
 *   mode[0..7]            8 x u8
 *   setpoint[0..7]        8 x IEEE-754 binary64 bit patterns, u64
 *   timeout_s             binary64 bit pattern, u64
 * Every field of the command except mac, all 8 entries of each array.
 *
 * Key files: exactly 64 hexadecimal characters (the 32 key bytes), with
 * at most one trailing newline; a regular file (no symlink followed),
 * owned by the user running the program, mode 0600 or stricter.  A key of
 * all zeros is refused.  Key bytes are wiped (sodium_memzero) from every
 * buffer that held them, and never printed.
 */
#ifndef NADIR_LCM_CMD_AUTH_H
#define NADIR_LCM_CMD_AUTH_H

#include <stddef.h>
#include <stdint.h>

#include "nadir_wheel_command_t.h"

/** Key length, bytes (crypto_auth_KEYBYTES). */
#define NADIR_KEY_LEN 32
/** MAC length, bytes (crypto_auth_BYTES; wheel_command_t.mac). */
#define NADIR_MAC_LEN 32
/** Keys a receiver holds at once. */
#define NADIR_KEYRING_MAX 4
/** Largest key id. */
#define NADIR_KEY_ID_MAX 65535
/** Length of the canonical encoding, bytes. */
#define NADIR_CMD_CANON_LEN 125

/** Pre-shared keys by id (ids 1..NADIR_KEY_ID_MAX, distinct). */
typedef struct {
    size_t n;
    int32_t id[NADIR_KEYRING_MAX];
    unsigned char key[NADIR_KEYRING_MAX][NADIR_KEY_LEN];
} nadir_keyring_t;

/** libsodium's start-up (idempotent).  Returns 0; -EIO (sodium_init
 *  failed); -ENOTSUP (the library's key or MAC size is not the message's). */
int nadir_auth_init(void);

/** The canonical encoding of m (every field but mac) into out. */
void nadir_lcm_cmd_canon(const nadir_wheel_command_t *m,
                         unsigned char out[NADIR_CMD_CANON_LEN]);

/** Set m->key_id = key_id and m->mac to the MAC of m with key.
 *  Returns 0; -EINVAL (NULL); -ERANGE (key_id out of 1..NADIR_KEY_ID_MAX,
 *  m unchanged); -EIO (libsodium). */
int nadir_lcm_cmd_sign(nadir_wheel_command_t *m, int32_t key_id,
                       const unsigned char key[NADIR_KEY_LEN]);

/** Verify m->mac with key (constant time).  Returns 0 when it verifies,
 *  else -EBADMSG. */
int nadir_lcm_cmd_verify(const nadir_wheel_command_t *m,
                         const unsigned char key[NADIR_KEY_LEN]);

/** The key of id, or NULL. */
const unsigned char *nadir_keyring_find(const nadir_keyring_t *kr, int32_t id);

/** Add a key by value.  Returns 0, or with why (may be NULL) set to a
 *  static reason: -E2BIG ring full, -ERANGE id out of range, -EEXIST id
 *  taken, -EINVAL key all zeros (the ring unchanged). */
int nadir_keyring_add(nadir_keyring_t *kr, int32_t id,
                      const unsigned char key[NADIR_KEY_LEN], const char **why);

/**
 * Read a key file (format above) into the ring under id.  Returns 0, or
 * with a message of at most why_len bytes in why (the path and the
 * reason, never key bytes): the negated errno of open(2) (-ELOOP a
 * symbolic link); -EINVAL not a regular file, wrong size or not
 * hexadecimal; -EPERM not owned by you or readable by others; -EIO
 * libsodium or fstat; what nadir_keyring_add returns.
 */
int nadir_keyring_add_file(nadir_keyring_t *kr, int32_t id, const char *path,
                           char *why, size_t why_len);

/**
 * Parse a --key-file argument "[ID:]PATH" (ID decimal 1..NADIR_KEY_ID_MAX,
 * default 1) and add that file.  Returns 0, -ERANGE (the id), -EINVAL
 * (an empty path) or what nadir_keyring_add_file returns (message in why).
 */
int nadir_keyring_add_arg(nadir_keyring_t *kr, const char *arg, char *why,
                          size_t why_len);

/** Wipe every key (sodium_memzero) and empty the ring. */
void nadir_keyring_wipe(nadir_keyring_t *kr);

/** Write a fresh random key (randombytes_buf) to path as a key file:
 *  created exclusively (O_EXCL, no symlink followed), mode 0600.  Returns
 *  0, -EIO (libsodium) or the negated errno of the failed call (-EEXIST:
 *  the path exists; nothing is left behind). */
int nadir_key_file_create(const char *path);

#endif /* NADIR_LCM_CMD_AUTH_H */

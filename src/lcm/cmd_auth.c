/*
 * cmd_auth.c - authentication of wheel commands (cmd_auth.h).
 */
#include "cmd_auth.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include <sodium.h>

/* key file: 64 hex characters and at most one newline */
#define KEY_HEX_LEN (2 * NADIR_KEY_LEN)

int nadir_auth_init(void)
{
    /* the library's sizes are those of the message (checked where the
     * library is, not where it was built against) */
    if (crypto_auth_keybytes() != NADIR_KEY_LEN || crypto_auth_bytes() != NADIR_MAC_LEN) {
        return -ENOTSUP;
    }
    return sodium_init() < 0 ? -1 : 0;
}

static size_t put_u64(unsigned char *p, uint64_t v)
{
    int k;
    for (k = 0; k < 8; k++) {
        p[k] = (unsigned char)(v >> (56 - 8 * k));
    }
    return 8;
}

static uint64_t bits_of(double d)
{
    uint64_t u;
    memcpy(&u, &d, sizeof u);
    return u;
}

void nadir_lcm_cmd_canon(const nadir_wheel_command_t *m,
                         unsigned char out[NADIR_CMD_CANON_LEN])
{
    static const char tag[8] = {'N', 'A', 'D', 'I', 'R', 'W', 'C', '1'};
    size_t k = 0, i;
    uint32_t id = (uint32_t)m->key_id;
    memcpy(out, tag, sizeof tag);
    k += sizeof tag;
    out[k++] = (unsigned char)(id >> 24);
    out[k++] = (unsigned char)(id >> 16);
    out[k++] = (unsigned char)(id >> 8);
    out[k++] = (unsigned char)id;
    k += put_u64(out + k, (uint64_t)m->session);
    k += put_u64(out + k, (uint64_t)m->seq);
    k += put_u64(out + k, (uint64_t)m->utime);
    k += put_u64(out + k, (uint64_t)m->state_seq);
    out[k++] = (unsigned char)(uint8_t)m->n_wheels;
    for (i = 0; i < 8; i++) {
        out[k++] = (unsigned char)(uint8_t)m->mode[i];
    }
    for (i = 0; i < 8; i++) {
        k += put_u64(out + k, bits_of(m->setpoint[i]));
    }
    (void)put_u64(out + k, bits_of(m->timeout_s));
}

int nadir_lcm_cmd_sign(nadir_wheel_command_t *m, int32_t key_id,
                       const unsigned char key[NADIR_KEY_LEN])
{
    unsigned char c[NADIR_CMD_CANON_LEN];
    if (m == NULL || key == NULL) {
        return -EINVAL;
    }
    if (key_id < 1 || key_id > NADIR_KEY_ID_MAX) {
        return -ERANGE;
    }
    m->key_id = key_id;
    nadir_lcm_cmd_canon(m, c);
    return crypto_auth(m->mac, c, sizeof c, key) == 0 ? 0 : -EIO;
}

int nadir_lcm_cmd_verify(const nadir_wheel_command_t *m,
                         const unsigned char key[NADIR_KEY_LEN])
{
    unsigned char c[NADIR_CMD_CANON_LEN];
    nadir_lcm_cmd_canon(m, c);
    return crypto_auth_verify(m->mac, c, sizeof c, key) == 0 ? 0 : -EBADMSG;
}

const unsigned char *nadir_keyring_find(const nadir_keyring_t *kr, int32_t id)
{
    size_t i;
    if (kr == NULL || id < 1) {
        return NULL;
    }
    for (i = 0; i < kr->n && i < NADIR_KEYRING_MAX; i++) {
        if (kr->id[i] == id) {
            return kr->key[i];
        }
    }
    return NULL;
}

int nadir_keyring_add(nadir_keyring_t *kr, int32_t id,
                      const unsigned char key[NADIR_KEY_LEN], const char **why)
{
    const char *w = NULL;
    int rc = 0;
    if (kr->n >= NADIR_KEYRING_MAX) {
        w = "too many keys (at most 4)";
        rc = -E2BIG;
    } else if (id < 1 || id > NADIR_KEY_ID_MAX) {
        w = "key id not in 1..65535";
        rc = -ERANGE;
    } else if (nadir_keyring_find(kr, id) != NULL) {
        w = "key id given twice";
        rc = -EEXIST;
    } else if (sodium_is_zero(key, NADIR_KEY_LEN)) {
        w = "the key is all zeros";
        rc = -EINVAL;
    }
    if (w != NULL) {
        if (why != NULL) {
            *why = w;
        }
        return rc;
    }
    kr->id[kr->n] = id;
    memcpy(kr->key[kr->n], key, NADIR_KEY_LEN);
    kr->n++;
    return 0;
}

int nadir_keyring_add_file(nadir_keyring_t *kr, int32_t id, const char *path,
                           char *why, size_t why_len)
{
    unsigned char text[KEY_HEX_LEN + 2], key[NADIR_KEY_LEN];
    struct stat st;
    const char *w = NULL, *end = NULL;
    size_t bin_len = 0, len = 0;
    int fd, rc = -EINVAL;
    ssize_t r;

    if (nadir_auth_init() != 0) {
        snprintf(why, why_len, "%s: libsodium failed to start", path);
        return -EIO;
    }
    fd = open(path, O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) {
        int e = errno;
        snprintf(why, why_len, "%s: cannot open: %s", path,
                 e == ELOOP ? "a symbolic link (refused)" : strerror(e));
        return -e;
    }
    if (fstat(fd, &st) != 0) {
        w = "cannot stat";
        rc = -EIO;
    } else if (!S_ISREG(st.st_mode)) {
        w = "not a regular file";
    } else if (st.st_uid != geteuid()) {
        w = "not owned by the user running this program";
        rc = -EPERM;
    } else if ((st.st_mode & 077) != 0) {
        w = "readable or writable by group or others (chmod 600 it)";
        rc = -EPERM;
    } else if (st.st_size != KEY_HEX_LEN && st.st_size != KEY_HEX_LEN + 1) {
        w = "not 64 hexadecimal characters (and at most one newline)";
    }
    if (w == NULL) {
        /* at most one byte more than allowed: the size may change under us */
        while (len < sizeof text) {
            r = read(fd, text + len, sizeof text - len);
            if (r < 0 && errno == EINTR) {
                continue;
            }
            if (r <= 0) {
                break;
            }
            len += (size_t)r;
        }
        if ((len != KEY_HEX_LEN && !(len == KEY_HEX_LEN + 1 && text[KEY_HEX_LEN] == '\n'))
            || sodium_hex2bin(key, sizeof key, (const char *)text, KEY_HEX_LEN, NULL,
                              &bin_len, &end) != 0
            || bin_len != NADIR_KEY_LEN || end != (const char *)text + KEY_HEX_LEN) {
            w = "not 64 hexadecimal characters (and at most one newline)";
        } else {
            rc = nadir_keyring_add(kr, id, key, &w);
        }
    }
    close(fd);
    sodium_memzero(text, sizeof text);
    sodium_memzero(key, sizeof key);
    if (rc != 0) {
        snprintf(why, why_len, "%s: %s", path, w != NULL ? w : "refused");
    }
    return rc;
}

int nadir_keyring_add_arg(nadir_keyring_t *kr, const char *arg, char *why,
                          size_t why_len)
{
    long id = 1;
    const char *p = arg, *path = arg;
    size_t nd = 0;
    while (p[nd] >= '0' && p[nd] <= '9' && nd < 6) {
        nd++;
    }
    if (nd > 0 && p[nd] == ':') {
        size_t k;
        id = 0;
        for (k = 0; k < nd; k++) {
            id = id * 10 + (p[k] - '0');
        }
        path = p + nd + 1;
        if (id < 1 || id > NADIR_KEY_ID_MAX) {
            snprintf(why, why_len, "--key-file: key id %ld not in 1..%d", id,
                     NADIR_KEY_ID_MAX);
            return -ERANGE;
        }
    }
    if (path[0] == '\0') {
        snprintf(why, why_len, "--key-file: empty path");
        return -EINVAL;
    }
    return nadir_keyring_add_file(kr, (int32_t)id, path, why, why_len);
}

void nadir_keyring_wipe(nadir_keyring_t *kr)
{
    if (kr != NULL) {
        sodium_memzero(kr, sizeof *kr);
    }
}

int nadir_key_file_create(const char *path)
{
    unsigned char key[NADIR_KEY_LEN];
    char hex[KEY_HEX_LEN + 2];
    size_t len, off = 0;
    int fd, rc = 0, e = 0;
    if (nadir_auth_init() != 0) {
        return -EIO;
    }
    fd = open(path, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
    if (fd < 0) {
        return -errno;
    }
    do {
        randombytes_buf(key, sizeof key);
    } while (sodium_is_zero(key, sizeof key));
    (void)sodium_bin2hex(hex, sizeof hex, key, sizeof key);
    len = strlen(hex);
    hex[len++] = '\n';
    while (off < len) {
        ssize_t w = write(fd, hex + off, len - off);
        if (w < 0 && errno == EINTR) {
            continue;
        }
        if (w <= 0) {
            rc = -1;
            e = errno != 0 ? errno : EIO;
            break;
        }
        off += (size_t)w;
    }
    if (fchmod(fd, 0600) != 0 && rc == 0) {
        rc = -1;
        e = errno;
    }
    if (close(fd) != 0 && rc == 0) {
        rc = -1;
        e = errno;
    }
    sodium_memzero(key, sizeof key);
    sodium_memzero(hex, sizeof hex);
    if (rc != 0) {
        (void)unlink(path);
        return -e;
    }
    return 0;
}

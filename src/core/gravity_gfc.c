/*
 * gravity_gfc.c - parser for ICGEM .gfc gravity-field files, one text line
 * at a time (no I/O: the caller reads the file and hands in the lines).
 *
 * Format: F. Barthelmes, C. Foerste, "The ICGEM-format", GFZ Potsdam 2011
 * (static field part; keys and "gfc" records).  The coefficients are
 * gathered in the parser's own copy of a model and handed over only by a
 * successful nadir_gravity_gfc_finish, so a bad file never yields a partial model.
 */
#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "nadir/gravity.h"

/* Fields looked at on one line; a data line has at most 7. */
#define MAX_TOKENS 8
/* Significant decimal digits kept of a mantissa (10^19 < 2^64). */
#define MAX_SIG_DIGITS 19
/* Digits read of a decimal exponent, and of an integer field. */
#define MAX_EXP_DIGITS 4
#define MAX_INT_DIGITS 9
/* Decimal exponents beyond this overflow or underflow a double anyway. */
#define MAX_DEC_EXP 400

/* Header keys (bits of seen_keys). */
#define KEY_PRODUCT 0x01u
#define KEY_NAME 0x02u
#define KEY_GM 0x04u
#define KEY_RADIUS 0x08u
#define KEY_MAXDEG 0x10u
#define KEY_ERRORS 0x20u
#define KEY_NORM 0x40u
#define KEY_TIDE 0x80u
#define KEYS_REQUIRED (KEY_GM | KEY_RADIUS | KEY_MAXDEG)

/* Exact powers of ten: 10^k is a double exactly for k <= 22. */
static const double pow10_exact[23] = {
    1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
    1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/* 10^(22k), k = 0..14, each the double nearest to it (exact for k <= 1). */
static const double pow10_22k[15] = {
    1e0,   1e22,  1e44,  1e66,  1e88,  1e110, 1e132, 1e154,
    1e176, 1e198, 1e220, 1e242, 1e264, 1e286, 1e308};

typedef struct {
    const char *p;
    size_t len;
} token_t;

static int is_space(char ch)
{
    return ch == ' ' || ch == '\t' || ch == '\v' || ch == '\f' ||
           ch == '\r' || ch == '\n';
}

static int is_digit(char ch)
{
    return ch >= '0' && ch <= '9';
}

/* Split into whitespace-separated fields; returns how many there are (it
 * counts past MAX_TOKENS but stores only the first MAX_TOKENS). */
static size_t split(const char *line, size_t len, token_t tok[MAX_TOKENS])
{
    size_t i = 0, count = 0;

    /* Bound: len <= NADIR_GFC_MAX_LINE (checked by the caller). */
    while (i < len) {
        size_t start;
        while (i < len && is_space(line[i])) {
            i++;
        }
        if (i >= len) {
            break;
        }
        start = i;
        while (i < len && !is_space(line[i])) {
            i++;
        }
        if (count < MAX_TOKENS) {
            tok[count].p = line + start;
            tok[count].len = i - start;
        }
        count++;
    }
    return count;
}

static int tok_is(const token_t *t, const char *word)
{
    size_t i;
    /* bound: NADIR_GFC_MAX_LINE (a token is part of a line) */
    for (i = 0; i < t->len; i++) {
        if (word[i] == '\0' || word[i] != t->p[i]) {
            return 0;
        }
    }
    return word[t->len] == '\0';
}

static int tok_starts(const token_t *t, const char *word)
{
    size_t i;
    /* bound: NADIR_GFC_MAX_LINE (i < t->len, else return) */
    for (i = 0; word[i] != '\0'; i++) {
        if (i >= t->len || word[i] != t->p[i]) {
            return 0;
        }
    }
    return 1;
}

/* Decimal integer with an optional sign (a negative degree is then
 * reported as out of range, not as a syntax error). */
static int parse_int(const token_t *t, int *out)
{
    size_t i = 0;
    long v = 0;
    int neg = 0;

    if (t->len > 0 && (t->p[0] == '+' || t->p[0] == '-')) {
        neg = t->p[0] == '-';
        i = 1;
    }
    if (i >= t->len || t->len - i > MAX_INT_DIGITS) {
        return 0;
    }
    for (; i < t->len; i++) { /* bound: NADIR_GFC_MAX_LINE (a token is part of a line) */
        if (!is_digit(t->p[i])) {
            return 0;
        }
        v = v * 10 + (t->p[i] - '0');
    }
    *out = (int)(neg ? -v : v);
    return 1;
}

/*
 * Decimal real: [+-] digits [. digits] [(e|E|d|D) [+-] digits], at least
 * one mantissa digit.  The first 19 significant digits form an integer M
 * and the value is M * 10^e.  When M <= 2^53 and |e| <= 22 this is one
 * correctly rounded operation (both factors exact, W. D. Clinger, "How to
 * read floating point numbers accurately", PLDI 1990); for e > 22, M is
 * first scaled by 10 while that stays below 2^53 to reach that case more
 * often.
 * Otherwise 10^e = 10^(e mod 22) 10^(22 q) from two tables: three or four
 * roundings, within 2 ulp (subnormal results: of the subnormal spacing).
 */
static int parse_real(const token_t *t, double *out)
{
    const uint64_t two53 = (uint64_t)1 << 53;
    uint64_t mant = 0;
    int sig = 0, dexp = 0, any = 0, neg = 0, e;
    size_t i = 0;
    double v;

    if (i < t->len && (t->p[i] == '+' || t->p[i] == '-')) {
        neg = t->p[i] == '-';
        i++;
    }
    for (; i < t->len && is_digit(t->p[i]); i++) { /* bound: NADIR_GFC_MAX_LINE */
        any = 1;
        if (sig < MAX_SIG_DIGITS) {
            if (mant != 0 || t->p[i] != '0') {
                mant = mant * 10u + (uint64_t)(t->p[i] - '0');
                if (mant != 0) {
                    sig++;
                }
            }
        } else {
            dexp++;  /* dropped integer digit */
        }
    }
    if (i < t->len && t->p[i] == '.') {
        i++;
        for (; i < t->len && is_digit(t->p[i]); i++) { /* bound: NADIR_GFC_MAX_LINE */
            any = 1;
            if (sig < MAX_SIG_DIGITS) {
                mant = mant * 10u + (uint64_t)(t->p[i] - '0');
                dexp--;
                if (mant != 0) {
                    sig++;
                }
            }
        }
    }
    if (!any) {
        return 0;
    }
    if (i < t->len && (t->p[i] == 'e' || t->p[i] == 'E' || t->p[i] == 'd' ||
                       t->p[i] == 'D')) {
        int eneg = 0, ev = 0, nd = 0;
        i++;
        if (i < t->len && (t->p[i] == '+' || t->p[i] == '-')) {
            eneg = t->p[i] == '-';
            i++;
        }
        for (; i < t->len && is_digit(t->p[i]); i++) { /* bound: NADIR_GFC_MAX_LINE */
            if (++nd > MAX_EXP_DIGITS) {
                return 0;
            }
            ev = ev * 10 + (t->p[i] - '0');
        }
        if (nd == 0) {
            return 0;
        }
        dexp += eneg ? -ev : ev;
    }
    if (i != t->len) {
        return 0;
    }
    if (mant == 0) {
        *out = neg ? -0.0 : 0.0;
        return 1;
    }
    if (dexp > MAX_DEC_EXP) {
        return 0;
    }
    if (dexp < -MAX_DEC_EXP) {
        *out = neg ? -0.0 : 0.0;
        return 1;
    }
    e = dexp;
    if (e > 329) {
        return 0;  /* >= 10^330: overflows */
    }
    /* Bounded: at most 18 steps before mant reaches 2^53. */
    while (e > 22 && mant < two53 / 10u) {
        mant *= 10u;
        e--;
    }
    v = (double)mant;
    if (e >= -22 && e <= 22 && mant <= two53) {
        /* Both factors exact: one correctly rounded operation. */
        v = (e >= 0) ? v * pow10_exact[e] : v / pow10_exact[-e];
    } else if (e > 0) {
        v = v * pow10_exact[e % 22] * pow10_22k[e / 22];
    } else {
        int q = (-e) / 22;
        v /= pow10_exact[(-e) % 22];
        if (q > 14) {  /* at most once: -e <= MAX_DEC_EXP + 19 */
            v /= pow10_22k[14];
            q -= 14;
        }
        v /= pow10_22k[q];
    }
    if (!isfinite(v)) {
        return 0;
    }
    *out = neg ? -v : v;
    return 1;
}

static nadir_status_t fail(nadir_gfc_parser_t *p, nadir_gfc_error_t err,
                           nadir_status_t st, int n, int m)
{
    p->error = err;
    p->status = st;
    p->error_line = p->line;
    p->error_n = n;
    p->error_m = m;
    return st;
}

static int bit_get(const uint8_t *bits, int k)
{
    return (bits[k / 8] >> (k % 8)) & 1;
}

static void bit_set(uint8_t *bits, int k)
{
    bits[k / 8] = (uint8_t)(bits[k / 8] | (1u << (k % 8)));
}

nadir_status_t nadir_gravity_gfc_begin(nadir_gfc_parser_t *parser, int degree)
{
    size_t i;
    int k;

    if (parser == NULL) {
        return NADIR_EINVAL;
    }
    if (degree < 0) {
        return NADIR_ERANGE;
    }
    if (degree > NADIR_MAX_GRAVITY_DEGREE) {
        return NADIR_ELIMIT;
    }
    for (i = 0; i < NADIR_GRAVITY_NAME_LEN; i++) {
        parser->work.name[i] = '\0';
    }
    parser->work.gm_m3_s2 = 0.0;
    parser->work.radius_m = 0.0;
    parser->work.degree = degree;
    parser->work.tide_system = NADIR_TIDE_UNKNOWN;
    for (k = 0; k < NADIR_GRAVITY_NCOEF; k++) {
        parser->work.c[k] = 0.0;
        parser->work.s[k] = 0.0;
    }
    for (i = 0; i < sizeof parser->seen; i++) {
        parser->seen[i] = 0;
    }
    parser->want_degree = degree;
    parser->max_degree = -1;
    parser->line = 0;
    parser->in_data = false;
    parser->done = false;
    parser->seen_keys = 0;
    parser->error = NADIR_GFC_OK;
    parser->status = NADIR_OK;
    parser->error_line = 0;
    parser->error_n = -1;
    parser->error_m = -1;
    return NADIR_OK;
}

static unsigned key_bit(const token_t *t)
{
    if (tok_is(t, "product_type")) {
        return KEY_PRODUCT;
    }
    if (tok_is(t, "modelname")) {
        return KEY_NAME;
    }
    if (tok_is(t, "earth_gravity_constant")) {
        return KEY_GM;
    }
    if (tok_is(t, "radius")) {
        return KEY_RADIUS;
    }
    if (tok_is(t, "max_degree")) {
        return KEY_MAXDEG;
    }
    if (tok_is(t, "errors")) {
        return KEY_ERRORS;
    }
    if (tok_is(t, "norm")) {
        return KEY_NORM;
    }
    if (tok_is(t, "tide_system")) {
        return KEY_TIDE;
    }
    return 0u;
}

/* A header line: a known key with its value, end_of_head, or free text. */
static nadir_status_t header_line(nadir_gfc_parser_t *p, const token_t *tok,
                                  size_t ntok)
{
    nadir_gravity_model_t *w = &p->work;
    unsigned key;
    const token_t *val = &tok[1];
    double x;
    size_t i;

    if (ntok == 0) {
        return NADIR_OK;
    }
    if (tok_starts(&tok[0], "end_of_head")) {
        if ((p->seen_keys & KEYS_REQUIRED) != KEYS_REQUIRED) {
            return fail(p, NADIR_GFC_EMISSING_KEY, NADIR_EINVAL, -1, -1);
        }
        if (p->want_degree > p->max_degree) {
            return fail(p, NADIR_GFC_EDEGREE, NADIR_ERANGE, p->want_degree,
                        -1);
        }
        p->in_data = true;
        return NADIR_OK;
    }
    key = key_bit(&tok[0]);
    if (key == 0u) {
        return NADIR_OK;  /* free text */
    }
    if (ntok != 2 || (p->seen_keys & key) != 0u) {
        return fail(p, NADIR_GFC_EHEADER, NADIR_EINVAL, -1, -1);
    }
    p->seen_keys |= key;
    switch (key) {
    case KEY_PRODUCT:
        if (!tok_is(val, "gravity_field")) {
            return fail(p, NADIR_GFC_EHEADER, NADIR_EINVAL, -1, -1);
        }
        break;
    case KEY_NAME:
        for (i = 0; i < val->len && i + 1 < NADIR_GRAVITY_NAME_LEN; i++) {
            w->name[i] = val->p[i];
        }
        break;
    case KEY_GM:
    case KEY_RADIUS:
        if (!parse_real(val, &x) || !(x > 0.0)) {
            return fail(p, NADIR_GFC_EHEADER, NADIR_EINVAL, -1, -1);
        }
        if (key == KEY_GM) {
            w->gm_m3_s2 = x;
        } else {
            w->radius_m = x;
        }
        break;
    case KEY_MAXDEG:
        if (!parse_int(val, &p->max_degree) || p->max_degree < 0) {
            p->max_degree = -1;
            return fail(p, NADIR_GFC_EHEADER, NADIR_EINVAL, -1, -1);
        }
        break;
    case KEY_ERRORS:
        if (!tok_is(val, "no") && !tok_is(val, "formal") &&
            !tok_is(val, "calibrated") &&
            !tok_is(val, "calibrated_and_formal")) {
            return fail(p, NADIR_GFC_EHEADER, NADIR_EINVAL, -1, -1);
        }
        break;
    case KEY_NORM:
        if (!tok_is(val, "fully_normalized")) {
            return fail(p, NADIR_GFC_ENORM, NADIR_EINVAL, -1, -1);
        }
        break;
    default: /* KEY_TIDE */
        if (tok_is(val, "tide_free")) {
            w->tide_system = NADIR_TIDE_FREE;
        } else if (tok_is(val, "zero_tide")) {
            w->tide_system = NADIR_TIDE_ZERO;
        } else if (tok_is(val, "mean_tide")) {
            w->tide_system = NADIR_TIDE_MEAN;
        } else if (tok_is(val, "unknown")) {
            w->tide_system = NADIR_TIDE_UNKNOWN;
        } else {
            return fail(p, NADIR_GFC_EHEADER, NADIR_EINVAL, -1, -1);
        }
        break;
    }
    return NADIR_OK;
}

/* A data line: "gfc n m C S [sigma_C sigma_S]", or blank. */
static nadir_status_t data_line(nadir_gfc_parser_t *p, const token_t *tok,
                                size_t ntok)
{
    int n, m, k;
    double c, s, sigma;

    if (ntok == 0) {
        return NADIR_OK;
    }
    if (!tok_is(&tok[0], "gfc")) {
        if (tok_is(&tok[0], "gfct") || tok_is(&tok[0], "trnd") ||
            tok_is(&tok[0], "acos") || tok_is(&tok[0], "asin") ||
            tok_is(&tok[0], "dot")) {
            return fail(p, NADIR_GFC_EUNSUPPORTED, NADIR_EINVAL, -1, -1);
        }
        return fail(p, NADIR_GFC_ESYNTAX, NADIR_EINVAL, -1, -1);
    }
    if ((ntok != 5 && ntok != 7) || !parse_int(&tok[1], &n) ||
        !parse_int(&tok[2], &m)) {
        return fail(p, NADIR_GFC_ESYNTAX, NADIR_EINVAL, -1, -1);
    }
    if (n < 0 || m < 0 || n > p->max_degree || m > n) {
        return fail(p, NADIR_GFC_EDEGREE, NADIR_ERANGE, n, m);
    }
    if (n > p->want_degree) {
        return NADIR_OK;  /* not wanted: skipped unread */
    }
    if (!parse_real(&tok[3], &c) || !parse_real(&tok[4], &s) ||
        (m == 0 && s != 0.0)) {
        return fail(p, NADIR_GFC_ESYNTAX, NADIR_EINVAL, n, m);
    }
    if (ntok == 7 &&
        (!parse_real(&tok[5], &sigma) || !parse_real(&tok[6], &sigma))) {
        return fail(p, NADIR_GFC_ESYNTAX, NADIR_EINVAL, n, m);
    }
    k = NADIR_GRAVITY_INDEX(n, m);
    if (bit_get(p->seen, k)) {
        return fail(p, NADIR_GFC_EDUPLICATE, NADIR_EINVAL, n, m);
    }
    bit_set(p->seen, k);
    p->work.c[k] = c;
    p->work.s[k] = s;
    return NADIR_OK;
}

nadir_status_t nadir_gravity_gfc_line(nadir_gfc_parser_t *parser, const char *line,
                              size_t len)
{
    token_t tok[MAX_TOKENS];
    size_t ntok, n = 0;

    if (parser == NULL || (line == NULL && len > 0)) {
        return NADIR_EINVAL;
    }
    if (parser->error != NADIR_GFC_OK) {
        return parser->status;
    }
    parser->line++;
    if (parser->done) {
        return fail(parser, NADIR_GFC_EDONE, NADIR_EINVAL, -1, -1);
    }
    /* Length without the line end, bounded by the limit; a NUL byte is an
     * error: text files have none, and a NUL that silently ended a line
     * would hide what follows it. */
    /* bound: NADIR_GFC_MAX_LINE + 2 (the returns inside) */
    while (n < len) {
        if (n > NADIR_GFC_MAX_LINE + 1) {
            return fail(parser, NADIR_GFC_ELONG, NADIR_EINVAL, -1, -1);
        }
        if (line[n] == '\0') {
            return fail(parser, NADIR_GFC_ENUL, NADIR_EINVAL, -1, -1);
        }
        n++;
    }
    if (n > 0 && line[n - 1] == '\n') {
        n--;
    }
    if (n > 0 && line[n - 1] == '\r') {
        n--;
    }
    if (n > NADIR_GFC_MAX_LINE) {
        return fail(parser, NADIR_GFC_ELONG, NADIR_EINVAL, -1, -1);
    }
    ntok = split(line, n, tok);
    if (!parser->in_data) {
        return header_line(parser, tok, ntok < MAX_TOKENS ? ntok : MAX_TOKENS);
    }
    return data_line(parser, tok, ntok);
}

nadir_status_t nadir_gravity_gfc_finish(nadir_gfc_parser_t *parser,
                                nadir_gravity_model_t *model)
{
    int n, m;

    if (parser == NULL || model == NULL) {
        return NADIR_EINVAL;
    }
    if (parser->error != NADIR_GFC_OK) {
        return parser->status;
    }
    if (parser->done) {
        return fail(parser, NADIR_GFC_EDONE, NADIR_EINVAL, -1, -1);
    }
    if (!parser->in_data) {
        return fail(parser, NADIR_GFC_ENOHEAD, NADIR_EINVAL, -1, -1);
    }
    /* bound: want_degree <= NADIR_MAX_GRAVITY_DEGREE (nadir_gravity_gfc_begin) */
    for (n = 2; n <= parser->want_degree; n++) {
        for (m = 0; m <= n; m++) {
            if (!bit_get(parser->seen, NADIR_GRAVITY_INDEX(n, m))) {
                return fail(parser, NADIR_GFC_EMISSING, NADIR_EINVAL, n, m);
            }
        }
    }
    if (!bit_get(parser->seen, 0)) {
        parser->work.c[0] = 1.0;
    }
    parser->done = true;
    *model = parser->work;
    return NADIR_OK;
}

const char *nadir_gfc_error_str(nadir_gfc_error_t error)
{
    switch (error) {
    case NADIR_GFC_OK:
        return "no error";
    case NADIR_GFC_ELONG:
        return "line too long";
    case NADIR_GFC_EHEADER:
        return "bad or repeated header value";
    case NADIR_GFC_ENORM:
        return "norm is not fully_normalized";
    case NADIR_GFC_EMISSING_KEY:
        return "header lacks earth_gravity_constant, radius or max_degree";
    case NADIR_GFC_ESYNTAX:
        return "malformed data line";
    case NADIR_GFC_EUNSUPPORTED:
        return "time-variable terms are not supported";
    case NADIR_GFC_EDEGREE:
        return "degree or order out of range";
    case NADIR_GFC_EDUPLICATE:
        return "duplicate coefficient";
    case NADIR_GFC_EMISSING:
        return "missing coefficient";
    case NADIR_GFC_ENOHEAD:
        return "input ended before end_of_head";
    case NADIR_GFC_EDONE:
        return "input after finish";
    case NADIR_GFC_ENUL:
        return "NUL byte in the line";
    default:
        return "unknown error";
    }
}

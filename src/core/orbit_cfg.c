/*
 * orbit_cfg.c - the orbit's configuration: its checks and the signature of
 * the force model (orbit_impl.h).
 */
#include "orbit_impl.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "nadir/earth.h"
#include "nadir/envelope.h"

nadir_status_t nadir_orbit_check_cfg(const nadir_prop_cfg_t *cfg)
{
    int i;
    double f;
    nadir_atmos_indices_t ind = cfg->atmos;
    if (!isfinite(cfg->re_m) || !(cfg->re_m > 0.0)) {
        return NADIR_EINVAL;
    }
    if (cfg->re_m > NADIR_MAX_RADIUS_M) {
        return NADIR_ERANGE;
    }
    for (i = 0; i < NADIR_GRAVITY_ZONAL_MAX - 1; i++) {
        if (!isfinite(cfg->zonal_j[i])) {
            return NADIR_EINVAL;
        }
        if (fabs(cfg->zonal_j[i]) > NADIR_MAX_ZONAL_J) {
            return NADIR_ERANGE;
        }
    }
    switch (cfg->gravity) {
    case NADIR_GRAVITY_NONE:
    case NADIR_GRAVITY_POINT:
    case NADIR_GRAVITY_J2:
        break;
    case NADIR_GRAVITY_ZONAL:
        if (cfg->degree < 2 || cfg->degree > NADIR_GRAVITY_ZONAL_MAX) {
            return NADIR_ERANGE;
        }
        break;
    case NADIR_GRAVITY_FIELD:
        if (nadir_gravity_check_model(&cfg->field) != NADIR_OK) {
            return NADIR_EINVAL;
        }
        if (cfg->field.gm_m3_s2 > NADIR_MAX_GM_M3_S2
            || cfg->field.radius_m > NADIR_MAX_RADIUS_M) {
            return NADIR_ERANGE;    /* the envelope, nadir/envelope.h */
        }
        if (cfg->degree < 2 || cfg->degree > cfg->field.degree) {
            return NADIR_ERANGE;
        }
        break;
    default:
        return NADIR_EINVAL;
    }
    if ((cfg->third_body & ~(NADIR_THIRD_SUN | NADIR_THIRD_MOON)) != 0) {
        return NADIR_EINVAL;
    }
    if (!(isfinite(cfg->area_m2) && cfg->area_m2 >= 0.0)
        || !(isfinite(cfg->cd) && cfg->cd >= 0.0)
        || !(isfinite(cfg->cr) && cfg->cr >= 0.0)) {
        return NADIR_EINVAL;
    }
    if (cfg->area_m2 > NADIR_MAX_AREA_M2 || cfg->cd > NADIR_MAX_CD || cfg->cr > NADIR_MAX_CR) {
        return NADIR_ERANGE;
    }
    if (nadir_atmos_hp_flux(&ind, &f) != NADIR_OK) {
        return NADIR_ERANGE;
    }
    if (!isfinite(cfg->hp_exponent) || cfg->hp_exponent < NADIR_ATMOS_HP_N_MIN
        || cfg->hp_exponent > NADIR_ATMOS_HP_N_MAX) {
        return NADIR_ERANGE;
    }
    if (!isfinite(cfg->eop.dut1_s) || !isfinite(cfg->eop.xp_rad)
        || !isfinite(cfg->eop.yp_rad) || !isfinite(cfg->eop.dx_rad)
        || !isfinite(cfg->eop.dy_rad)) {
        return NADIR_EINVAL;
    }
    if (fabs(cfg->eop.dut1_s) > 2.0 || fabs(cfg->eop.xp_rad) > NADIR_EARTH_MAX_POLAR_RAD
        || fabs(cfg->eop.yp_rad) > NADIR_EARTH_MAX_POLAR_RAD
        || fabs(cfg->eop.dx_rad) > NADIR_EARTH_MAX_CIP_OFFSET_RAD
        || fabs(cfg->eop.dy_rad) > NADIR_EARTH_MAX_CIP_OFFSET_RAD) {
        return NADIR_ERANGE;
    }
    return NADIR_OK;
}

static uint32_t fnv(uint32_t h, const void *data, size_t n)
{
    const unsigned char *b = (const unsigned char *)data;
    size_t i;
    for (i = 0; i < n; i++) {   /* bound: n <= sizeof(double) * NADIR_GRAVITY_NCOEF */
        h = (h ^ b[i]) * UINT32_C(16777619);
    }
    return h;
}

uint32_t nadir_orbit_force_sig(const nadir_prop_cfg_t *cfg)
{
    /* Field by field (no struct padding enters the hash). */
    uint32_t h = UINT32_C(2166136261);
    int32_t iv[5];
    iv[0] = (int32_t)cfg->gravity;
    iv[1] = (int32_t)cfg->degree;
    iv[2] = cfg->drag ? 1 : 0;
    iv[3] = cfg->srp ? 1 : 0;
    iv[4] = (int32_t)cfg->third_body;
    h = fnv(h, iv, sizeof iv);
    h = fnv(h, &cfg->gm_m3_s2, sizeof(double));
    h = fnv(h, &cfg->re_m, sizeof(double));
    h = fnv(h, cfg->zonal_j, sizeof cfg->zonal_j);
    h = fnv(h, &cfg->area_m2, sizeof(double));
    h = fnv(h, &cfg->cd, sizeof(double));
    h = fnv(h, &cfg->cr, sizeof(double));
    h = fnv(h, &cfg->atmos.f107_sfu, sizeof(double));
    h = fnv(h, &cfg->atmos.f107a_sfu, sizeof(double));
    h = fnv(h, &cfg->atmos.ap, sizeof(double));
    h = fnv(h, &cfg->hp_exponent, sizeof(double));
    h = fnv(h, &cfg->eop, sizeof(double) * 5);
    if (cfg->gravity == NADIR_GRAVITY_FIELD) {
        h = fnv(h, &cfg->field.gm_m3_s2, sizeof(double));
        h = fnv(h, &cfg->field.radius_m, sizeof(double));
        h = fnv(h, cfg->field.c, sizeof cfg->field.c);
        h = fnv(h, cfg->field.s, sizeof cfg->field.s);
    }
    return h;
}

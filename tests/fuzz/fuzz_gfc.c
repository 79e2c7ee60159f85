/*
 * fuzz_gfc.c - libFuzzer target: the ICGEM gravity-field parser of the core
 * (nadir_gravity_gfc_begin / nadir_gravity_gfc_line / nadir_gravity_gfc_finish, nadir/gravity.h).
 *
 * The first byte chooses the degree asked for (0..NADIR_MAX_GRAVITY_DEGREE
 * + 3, so that out-of-range requests are tried too); the rest is split into
 * lines at '\n' and fed line by line, then the parser is finished.  A model
 * that finish returns must pass nadir_gravity_check_model, and is evaluated
 * once (for the sanitizers: the parser does not bound the coefficients'
 * size, so the acceleration itself may overflow).
 */
#include <stdlib.h>
#include <string.h>

#include "nadir/nadir.h"

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size);

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size)
{
    static nadir_gfc_parser_t ps;
    static nadir_gravity_model_t model;
    size_t i = 1, start;
    int degree;
    if (size == 0) {
        return 0;
    }
    degree = (int)(data[0] % (NADIR_MAX_GRAVITY_DEGREE + 4)) - 1;
    if (nadir_gravity_gfc_begin(&ps, degree) != NADIR_OK) {
        return 0;
    }
    while (i < size) {
        start = i;
        while (i < size && data[i] != '\n') {
            i++;
        }
        if (i < size) {
            i++;    /* the line keeps its '\n', as fgets gives it */
        }
        (void)nadir_gravity_gfc_line(&ps, (const char *)data + start, i - start);
    }
    if (nadir_gravity_gfc_finish(&ps, &model) == NADIR_OK) {
        double r[3] = {7000e3, 1000e3, 500e3}, a[3], u;
        if (nadir_gravity_check_model(&model) != NADIR_OK) {
            abort();
        }
        (void)nadir_gravity_accel_field(&model, model.degree, model.degree, r, a, &u);
    }
    return 0;
}

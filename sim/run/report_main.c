/*
 * report_main.c - nadir-sil-report LOG DIR [SETTLE_DEG]: the CSV, summary
 * and plots of a SIL run from its LCM log (report.h).  Exit status 0, 1
 * when a message did not decode or the plots failed, 2 on bad usage.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nadir/vecmath.h"
#include "nadir/version.h"
#include "report.h"

static void usage(FILE *f)
{
    fputs("usage: nadir-sil-report LOG DIR [SETTLE_BAND_DEG]\n"
          "  Decodes the LCM log LOG of a SIL run and writes DIR/sil.csv,\n"
          "  summary.txt, plots.gp and the plots (gnuplot); the settling time is\n"
          "  the first time the pointing error stays below SETTLE_BAND_DEG\n"
          "  (default 0.1).\n"
          "  --version            print the version and exit\n"
          "  -h, --help           this text\n", f);
}

int main(int argc, char **argv)
{
    double band_deg = 0.1;
    int rc;
    if (argc == 2 && (strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "--help") == 0)) {
        usage(stdout);
        return 0;
    }
    if (argc == 2 && strcmp(argv[1], "--version") == 0) {
        printf("nadir-sil-report %s\n", nadir_version());
        return 0;
    }
    if (argc < 3 || argc > 4) {
        usage(stderr);
        return 2;
    }
    if (argc == 4) {
        char *end;
        band_deg = strtod(argv[3], &end);
        if (end == argv[3] || *end != '\0' || !(band_deg > 0.0) || !(band_deg < 180.0)) {
            fputs("nadir-sil-report: bad SETTLE_BAND_DEG (a number in (0, 180))\n", stderr);
            return 2;
        }
    }
    rc = report_make(argv[1], argv[2], band_deg * NADIR_PI / 180.0, stdout, stderr);
    return rc < 0 ? 2 : rc;
}

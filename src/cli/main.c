/*
 * main.c - the `nadir` command-line tool (ground use).
 */
#include <stdio.h>
#include <string.h>

#include "commands.h"
#include "nadir/version.h"

static void usage(FILE *f)
{
    fputs("usage: nadir COMMAND [ARGS]\n"
          "commands:\n"
          "  propagate SCENARIO [-o OUT.csv]   run a scenario, write CSV\n"
          "  frames --mjd-utc T [...]          time scales and frame matrices\n"
          "  geodetic --itrs-m X Y Z | --lat-rad A --lon-rad B --h-m C\n"
          "                                    WGS84 geodetic <-> ITRS position\n"
          "  help, -h, --help                  this text\n"
          "  --version                         print the version and exit\n", f);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return 2;
    }
    if (strcmp(argv[1], "propagate") == 0) {
        return cmd_propagate(argc - 1, argv + 1);
    }
    if (strcmp(argv[1], "frames") == 0) {
        return cmd_frames(argc - 1, argv + 1);
    }
    if (strcmp(argv[1], "geodetic") == 0) {
        return cmd_geodetic(argc - 1, argv + 1);
    }
    if (strcmp(argv[1], "--version") == 0) {
        printf("nadir %s\n", nadir_version());
        return 0;
    }
    if (strcmp(argv[1], "help") == 0 || strcmp(argv[1], "--help") == 0
        || strcmp(argv[1], "-h") == 0) {
        usage(stdout);
        return 0;
    }
    fprintf(stderr, "nadir: unknown command '%s'\n", argv[1]);
    usage(stderr);
    return 2;
}

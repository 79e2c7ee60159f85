# nadir - one build entry point.
#
#   make            the library, build/libnadir.a, and every program and
#                   library of the parts present (make all; the default)
#   make help       these lines, from the Makefile and mk/*.mk
#   make test       install what is missing (Debian, as root), build, run
#                   every test; ends with "N passed, N failed"
#   make run        the default scenario, results in build/run/
#   make run-demo   without the LCM parts: nadir propagate of
#                   sim/scenarios/default.scn into build/run/default.csv
#   make check      purity of the core: no heap, no stdio, no writable globals
#   make stack      worst-case stack per public entry point of the core
#   make install    PREFIX=/usr/local DESTDIR= (mk/package.mk; make uninstall)
#   make deps       only the Debian packages the tests need (as root)
#   make clean      remove build/
#
# Users may set CC, CFLAGS (optimisation, debug) and LDFLAGS; the warning
# set below is not optional for nadir's own code.

CC      ?= cc
AR      ?= ar
CFLAGS  ?= -O2 -g
PREFIX  ?= /usr/local
DESTDIR ?=

B := build
WARN := -std=c99 -Wall -Wextra -Wpedantic -Wconversion -Wshadow \
        -Wdouble-promotion -Wstrict-prototypes -Wmissing-prototypes \
        -Wcast-qual -Wvla -Wundef -Wwrite-strings -Werror
# every compile also writes the headers it read to a .d file beside its
# output (-MMD -MP); those files are included at the end of this Makefile,
# so that editing any header, public or private, rebuilds what read it
DEPFLAGS := -MMD -MP
NADIR_CFLAGS := $(WARN) $(CFLAGS) $(DEPFLAGS) -Iinclude

# One library per layer; a layer's compile line has the -I of the layers
# below it and its own, nothing else (tools/check-deps.sh checks the
# includes and the archives against the same graph):
#   core (include/) <- adapter (the error convention, header only)
#                   <- {scenario, wheel, rwbus, clock}
#                   <- {cli, can, lcm} <- fsw <- sim
CORE_SRC := $(sort $(wildcard src/core/*.c))
CORE_OBJ := $(CORE_SRC:src/core/%.c=$(B)/obj/core/%.o)
SCN_SRC  := $(sort $(wildcard src/scenario/*.c))
SCN_OBJ  := $(SCN_SRC:src/scenario/%.c=$(B)/obj/scenario/%.o)
SCN_INC  := -Isrc/adapter -Isrc/scenario
CLI_SRC  := $(sort $(filter-out src/cli/main.c,$(wildcard src/cli/*.c)))
CLI_OBJ  := $(CLI_SRC:src/cli/%.c=$(B)/obj/cli/%.o)
CLI_INC  := $(SCN_INC) -Isrc/cli
TEST_SRC := $(sort $(wildcard tests/test_*.c))
TEST_BIN := $(TEST_SRC:tests/%.c=$(B)/tests/%)

# Optional parts (LCM bridge, CAN bus, ...) add themselves in mk/*.mk:
#   ALL_EXTRA   more things `make` builds
#   TEST_EXTRA  more test programs `make test` builds and runs
#   DEPS_SETS   more package sets tools/deps.sh installs (tools/deps/*.txt)
#   RUN_TARGET  what `make run` runs (default: the standalone demo)
ALL_EXTRA :=
TEST_EXTRA :=
DEPS_SETS := test
RUN_TARGET := run-demo
# `make` alone builds `all`, whatever rule mk/*.mk declares first
.DEFAULT_GOAL := all
-include $(sort $(wildcard mk/*.mk))

.PHONY: all help test check stack run run-demo deps install clean
all: $(B)/libnadir.a $(B)/libnadir_scenario.a $(B)/libnadir_cli.a $(B)/bin/nadir $(B)/examples/propagate $(ALL_EXTRA)

$(B)/obj/core/%.o: src/core/%.c $(wildcard include/nadir/*.h) | $(B)/obj/core
	$(CC) $(NADIR_CFLAGS) -fstack-usage -c $< -o $@
$(B)/obj/scenario/%.o: src/scenario/%.c $(wildcard include/nadir/*.h src/adapter/*.h src/scenario/*.h) | $(B)/obj/scenario
	$(CC) $(NADIR_CFLAGS) -D_POSIX_C_SOURCE=200809L $(SCN_INC) -c $< -o $@
$(B)/obj/cli/%.o: src/cli/%.c $(wildcard include/nadir/*.h src/adapter/*.h src/scenario/*.h src/cli/*.h) | $(B)/obj/cli
	$(CC) $(NADIR_CFLAGS) -D_POSIX_C_SOURCE=200809L $(CLI_INC) -c $< -o $@

$(B)/libnadir.a: $(CORE_OBJ)
	rm -f $@
	$(AR) rcs $@ $^
$(B)/libnadir_scenario.a: $(SCN_OBJ)
	rm -f $@
	$(AR) rcs $@ $^
$(B)/libnadir_cli.a: $(CLI_OBJ)
	rm -f $@
	$(AR) rcs $@ $^

$(B)/bin/nadir: src/cli/main.c $(B)/libnadir_cli.a $(B)/libnadir_scenario.a $(B)/libnadir.a | $(B)/bin
	$(CC) $(NADIR_CFLAGS) -D_POSIX_C_SOURCE=200809L $(CLI_INC) $< \
	    $(B)/libnadir_cli.a $(B)/libnadir_scenario.a $(B)/libnadir.a $(LDFLAGS) -lm -o $@

# the README's library example, as a user builds it: the public headers
# and libnadir.a only (tests/test_example.sh runs it)
$(B)/examples/%: examples/%.c $(B)/libnadir.a | $(B)/examples
	$(CC) $(NADIR_CFLAGS) $< $(B)/libnadir.a $(LDFLAGS) -lm -o $@

$(B)/tests/%: tests/%.c tests/harness.h $(B)/libnadir_scenario.a $(B)/libnadir.a | $(B)/tests
	$(CC) $(NADIR_CFLAGS) -D_POSIX_C_SOURCE=200809L $(SCN_INC) -Itests $< \
	    $(B)/libnadir_scenario.a $(B)/libnadir.a $(LDFLAGS) -lm -o $@

$(B)/obj/core $(B)/obj/scenario $(B)/obj/cli $(B)/bin $(B)/tests $(B)/examples:
	mkdir -p $@

# The "make TARGET" lines of the header comments of this file and mk/*.mk
help:
	@for f in Makefile $(sort $(wildcard mk/*.mk)); do \
	    awk -v f="$$f" '!/^#/ { exit } /^#   make / { if (!n++) print f ":"; \
	        p = 1; sub(/^# /, ""); print; next } p && /^#      / { sub(/^# /, ""); \
	        print; next } { p = 0 }' "$$f"; done

# Debian packages the tests need; installs them as root, else says how.
deps:
	@sh tools/deps.sh $(DEPS_SETS)

# deps first, on its own: later prerequisites may need what it installs
test: deps
	@$(MAKE) --no-print-directory all $(TEST_BIN) $(TEST_EXTRA)
	@sh tools/run-tests.sh $(B) $(TEST_BIN) $(TEST_EXTRA)

check: $(B)/libnadir.a
	@sh tools/check-purity.sh $(B)/libnadir.a

stack: $(B)/libnadir.a
	@sh tools/stack-report.sh $(B)/flight/ci

run: deps
	@$(MAKE) --no-print-directory $(RUN_TARGET)

run-demo: all
	@mkdir -p $(B)/run
	$(B)/bin/nadir propagate sim/scenarios/default.scn -o $(B)/run/default.csv
	@echo "wrote $(B)/run/default.csv"

# install, uninstall: mk/package.mk

clean:
	rm -rf $(B)

# the headers each object and program read (DEPFLAGS above), from every
# build under $(B)
# (no rule remakes them: else make tries built-in chains such as X.d from
# X.d.o and runs a compiler on files that do not exist)
%.d: ;
-include $(shell find $(B) -name '*.d' 2>/dev/null)

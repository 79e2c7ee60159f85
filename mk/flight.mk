# mk/flight.mk - flight readiness: the evidence that the core is bounded in
# memory, stack and time, builds for the flight targets, and survives
# sanitizers, fuzzing and a long soak (docs/flight-readiness.md,
# docs/performance.md).
#
#   make check         no heap/stdio/exit/clock, no writable global (symbols);
#                      every public header alone as C99 and as C++
#   make stack         worst-case stack per public entry point (call graph),
#                      no recursion, the budget; every loop's named bound
#   make cross         Cortex-M7 (double FPU), Cortex-M4F, aarch64: -Werror
#                      builds, code and data sizes, stack per target
#   make qemu          the core's unit tests on aarch64 under qemu-user
#   make cppcheck      cppcheck on all of our C code
#   make misra         MISRA C:2012 addon report of the core, every rule that
#                      fires justified in docs/flight-readiness.md
#   make asan          the whole test suite under ASan + UBSan
#   make fuzz          each libFuzzer target for FUZZ_SECONDS (default 300)
#   make soak          30 simulated days of the closed loop at 10 Hz
#   make bench         times and instruction counts per step ($(B)/bench/)
#
# `make test` runs the quick ones: the header check, the stack budget and
# loop bounds, cppcheck, the core's tests under ASan + UBSan, a fuzz smoke
# run, a one-day soak and the core's tests on aarch64.

FL := $(B)/flight
PYTHON ?= python3
CLANG ?= clang
FL_ARM_CC ?= arm-none-eabi-gcc
FL_A64_CC ?= aarch64-linux-gnu-gcc
FL_A64_AR ?= aarch64-linux-gnu-ar
FL_A64_SYSROOT ?= /usr/aarch64-linux-gnu
QEMU_A64 ?= qemu-aarch64-static
STACK_BUDGET ?= 4096
STACK_EXTERN ?= 256
FUZZ_SECONDS ?= 300
FUZZ_SMOKE_RUNS ?= 100000
SOAK_DAYS ?= 30
SOAK_SHORT_DAYS ?= 1
export STACK_BUDGET STACK_EXTERN

FL_SAN := -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all \
          -fno-omit-frame-pointer
FL_M7 := -mthumb -mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard
FL_M4F := -mthumb -mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard

# The core's own tests (tests/test_X.c with a src/core/X.c) and the CLI's
# shell tests: what the sanitizer and aarch64 runs of `make test` cover.
FL_CORE_TESTS := $(foreach t,$(TEST_SRC),$(if $(wildcard src/core/$(patsubst tests/test_%.c,%,$(t)).c),$(t))) \
                 $(filter tests/test_hostile_api.c,$(TEST_SRC))
FL_CORE_TNAMES := $(FL_CORE_TESTS:tests/%.c=%)
FL_CLI_SH := $(wildcard tests/test_cli*.sh)
# Our C code for cppcheck: the core, the CLI and, when they are there, the
# LCM bridge, the flight module, the CAN bus and the simulators.
FL_OUR_DIRS := $(wildcard src/core src/adapter src/scenario src/cli src/clock src/rwbus src/lcm src/fsw src/can \
                 sim/rw_emu sim/ctrl sim/run \
                 sim/target)

# A nested make (a sanitizer or cross build of the same tree) adds nothing.
ifeq ($(FL_NESTED),)
DEPS_SETS += flight
TEST_EXTRA += $(FL)/t/headers $(FL)/t/stack $(FL)/t/memory $(FL)/t/cppcheck $(FL)/t/asan-core \
              $(FL)/t/fuzz-smoke $(FL)/t/soak-short $(FL)/t/qemu-aarch64
endif

.PHONY: check-headers memory cross qemu cppcheck misra asan fuzz fuzz-seeds soak bench \
        fl-asan-core fl-a64 FORCE
FORCE:

# fl_wrap,COMMAND: a two-line program that runs COMMAND from the top of the
# tree (run-tests.sh runs programs; these checks are scripts with arguments)
define fl_wrap
@mkdir -p $(@D)
@printf '#!/bin/sh\ncd "%s" || exit 1\nexec %s\n' '$(CURDIR)' '$(1)' >$@
@chmod +x $@
endef

# ---- 1. purity and headers ---------------------------------------------
check: check-headers
check-headers:
	@CC="$(CC)" CXX="$(CXX)" sh tools/check-headers.sh $(FL)/headers
$(FL)/t/headers: FORCE
	$(call fl_wrap,env CC=$(CC) CXX=$(CXX) sh tools/check-headers.sh $(FL)/headers)

# ---- 2. stack and loop bounds ------------------------------------------
# The core again with -fcallgraph-info=su (same flags as its objects): the
# frames of -fstack-usage and the calls left after optimisation.
FL_CI := $(CORE_SRC:src/core/%.c=$(FL)/ci/%.ci)
$(FL)/ci/%.ci: src/core/%.c $(wildcard include/nadir/*.h src/core/*.h)
	@mkdir -p $(@D)
	$(CC) $(NADIR_CFLAGS) -fcallgraph-info=su -c $< -o $(FL)/ci/$*.o
stack: $(FL_CI)
$(FL)/t/stack: $(FL_CI) FORCE
	$(call fl_wrap,sh tools/stack-report.sh $(FL)/ci)

# The memory a caller provides: sizes of the caller-owned structures
# against their budgets (tools/memory-report.sh).
memory: $(FL)/t/memory
	@$<
$(FL)/t/memory: FORCE
	$(call fl_wrap,env CC=$(CC) sh tools/memory-report.sh $(FL)/memory)

# ---- 3. flight targets --------------------------------------------------
# Each target: the core with the project's warnings and -Werror, the
# call-graph files for its stack, and its symbols through check-purity.sh.
cross:
	@$(MAKE) --no-print-directory FL_NESTED=1 B=$(FL)/m7 CC=$(FL_ARM_CC) \
	    AR=arm-none-eabi-ar CFLAGS="-O2 -g $(FL_M7) -fcallgraph-info=su" $(FL)/m7/libnadir.a
	@$(MAKE) --no-print-directory FL_NESTED=1 B=$(FL)/m4f CC=$(FL_ARM_CC) \
	    AR=arm-none-eabi-ar CFLAGS="-O2 -g $(FL_M4F) -fcallgraph-info=su" $(FL)/m4f/libnadir.a
	@$(MAKE) --no-print-directory FL_NESTED=1 B=$(FL)/a64 CC=$(FL_A64_CC) \
	    AR=$(FL_A64_AR) CFLAGS="-O2 -g -fcallgraph-info=su" $(FL)/a64/libnadir.a
	@FL_M7="$(FL_M7)" FL_M4F="$(FL_M4F)" sh tools/cross-report.sh $(FL)

# ---- the core's tests on aarch64 (qemu user mode) ------------------------
fl-a64:
	@$(MAKE) --no-print-directory FL_NESTED=1 B=$(FL)/a64 CC=$(FL_A64_CC) \
	    AR=$(FL_A64_AR) CFLAGS="-O2 -g" $(FL_CORE_TNAMES:%=$(FL)/a64/tests/%)
$(FL)/t/qemu-aarch64: fl-a64
	$(call fl_wrap,sh tools/run-suite.sh -j 2 -w "$(QEMU_A64) -L $(FL_A64_SYSROOT)" $(FL)/a64/logs $(FL)/a64 $(FL_CORE_TNAMES:%=$(FL)/a64/tests/%))
qemu: $(FL)/t/qemu-aarch64
	@$<

# ---- 4. analysis ---------------------------------------------------------
$(FL)/t/cppcheck: FORCE
	$(call fl_wrap,sh tools/cppcheck.sh $(FL)/cppcheck $(FL_OUR_DIRS))
cppcheck: $(FL)/t/cppcheck
	@$<
misra:
	@sh tools/misra.sh $(FL)/misra src/core

# Sanitizers: the same tree built again by gcc with ASan + UBSan (gcc, the
# project's compiler: clang's -Wdouble-promotion also flags the float
# INFINITY and NAN macros of glibc in the tests).
fl-asan-core:
	@$(MAKE) --no-print-directory FL_NESTED=1 B=$(FL)/asan CFLAGS="-O1 -g $(FL_SAN)" \
	    LDFLAGS="$(FL_SAN)" $(FL)/asan/bin/nadir $(FL_CORE_TNAMES:%=$(FL)/asan/tests/%)
$(FL)/t/asan-core: fl-asan-core
	$(call fl_wrap,env ASAN_OPTIONS=detect_leaks=1:halt_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 sh tools/run-suite.sh -j 2 $(FL_CLI_SH:%=-s %) $(FL)/asan/logs $(FL)/asan $(FL_CORE_TNAMES:%=$(FL)/asan/tests/%))
# The whole suite: everything `make test` builds, its programs and scripts
# (static links switched off: the sanitizers' run-times are shared), less
# FL_ASAN_SKIP: the symbol check of the CAN codec (an instrumented build
# references the sanitizers by design) and the vcan test, whose VM runs
# static binaries only.
FL_ASAN_SKIP := tests/test_can_purity.sh tests/test_can_vcan.sh
asan:
	@$(MAKE) --no-print-directory FL_NESTED=1 B=$(FL)/asan-all CFLAGS="-O1 -g $(FL_SAN)" \
	    LDFLAGS="$(FL_SAN)" CAN_STATIC= all $(TEST_BIN:$(B)/%=$(FL)/asan-all/%) \
	    $(patsubst $(B)/%,$(FL)/asan-all/%,$(filter-out $(FL)/%,$(TEST_EXTRA)))
	@env ASAN_OPTIONS=detect_leaks=1:halt_on_error=1 \
	    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	    sh tools/run-suite.sh $(patsubst %,-s %,$(filter-out $(FL_ASAN_SKIP),$(wildcard tests/*.sh))) \
	    $(FL)/asan-all/logs \
	    $(FL)/asan-all $(TEST_BIN:$(B)/%=$(FL)/asan-all/%) \
	    $(patsubst $(B)/%,$(FL)/asan-all/%,$(filter-out $(FL)/%,$(TEST_EXTRA)))

# ---- 5. fuzzing (clang libFuzzer + ASan + UBSan) -------------------------
FL_FZ := $(FL)/fuzz
FL_FZ_CFLAGS := $(WARN) -O1 -g -fsanitize=fuzzer,address,undefined \
                -fno-sanitize-recover=all -Iinclude
FL_FZ_CORE := $(CORE_SRC:src/core/%.c=$(FL_FZ)/obj/core/%.o)
$(FL_FZ)/obj/core/%.o: src/core/%.c $(wildcard include/nadir/*.h src/core/*.h)
	@mkdir -p $(@D)
	$(CLANG) $(FL_FZ_CFLAGS:-fsanitize=fuzzer,%=-fsanitize=fuzzer-no-link,%) $(DEPFLAGS) -c $< -o $@
$(FL_FZ)/obj/scenario/%.o: src/scenario/%.c $(wildcard include/nadir/*.h src/scenario/*.h)
	@mkdir -p $(@D)
	$(CLANG) $(FL_FZ_CFLAGS:-fsanitize=fuzzer,%=-fsanitize=fuzzer-no-link,%) \
	    -D_POSIX_C_SOURCE=200809L -Isrc/adapter -Isrc/scenario $(DEPFLAGS) -c $< -o $@
FL_FUZZERS := $(FL_FZ)/fuzz_scenario $(FL_FZ)/fuzz_gfc
$(FL_FZ)/fuzz_scenario: tests/fuzz/fuzz_scenario.c $(FL_FZ_CORE) $(SCN_SRC:src/scenario/%.c=$(FL_FZ)/obj/scenario/%.o)
	$(CLANG) $(FL_FZ_CFLAGS) -D_POSIX_C_SOURCE=200809L -Isrc/adapter -Isrc/scenario \
	    -DFUZZ_DATA_DIR='"$(CURDIR)/tests/data/gravity"' $^ -lm -o $@
$(FL_FZ)/fuzz_gfc: tests/fuzz/fuzz_gfc.c $(FL_FZ_CORE)
	$(CLANG) $(FL_FZ_CFLAGS) $^ -lm -o $@
# the CAN codec and master, once they are there
ifneq ($(wildcard src/rwbus/rwbus.c src/can/rw_master.c),)
FL_FUZZERS += $(FL_FZ)/fuzz_can
$(FL_FZ)/fuzz_can: tests/fuzz/fuzz_can.c src/rwbus/rwbus.c src/can/rw_master.c \
                   $(wildcard src/adapter/*.h src/rwbus/*.h src/can/*.h src/wheel/*.h include/nadir/*.h)
	@mkdir -p $(@D)
	$(CLANG) $(FL_FZ_CFLAGS) -D_DEFAULT_SOURCE -Isrc/adapter -Isrc/wheel -Isrc/rwbus -Isrc/can \
	    $(filter %.c,$^) -lm -o $@
endif
# the LCM command check, once it and lcm-gen are there: lcm-gen's C as
# mk/lcm.mk writes it ($(B)/lcmgen/c, made by its rule for c.stamp; that
# file is read after this one, hence the paths here), compiled with its own,
# looser flags as mk/lcm.mk does
FL_LCMGEN_C := $(B)/lcmgen/c
FL_LCMGEN_STAMP := $(B)/lcmgen/c.stamp
FL_HAVE_LCM := $(if $(wildcard src/lcm/cmd_check.c),$(shell pkg-config --exists lcm 2>/dev/null \
                 && command -v lcm-gen >/dev/null 2>&1 && echo yes))
ifeq ($(FL_HAVE_LCM),yes)
FL_FUZZERS += $(FL_FZ)/fuzz_lcm_cmd
FL_FZ_LCMGEN := $(FL_FZ)/obj/lcmgen/nadir_wheel_command_t.o $(FL_FZ)/obj/lcmgen/nadir_fsw_event_t.o
$(FL_FZ)/obj/lcmgen/%.o: $(FL_LCMGEN_STAMP)
	@mkdir -p $(@D)
	$(CLANG) -std=gnu99 -w -O1 -g -fsanitize=fuzzer-no-link,address,undefined \
	    $$(pkg-config --cflags lcm) $(DEPFLAGS) -c $(FL_LCMGEN_C)/$*.c -o $@
$(FL_FZ)/obj/lcm/cmd_check.o: src/lcm/cmd_check.c $(FL_LCMGEN_STAMP) \
                              $(wildcard src/lcm/*.h src/wheel/*.h include/nadir/*.h)
	@mkdir -p $(@D)
	$(CLANG) $(FL_FZ_CFLAGS:-fsanitize=fuzzer,%=-fsanitize=fuzzer-no-link,%) \
	    -D_POSIX_C_SOURCE=200809L -Isrc/adapter -Isrc/wheel -Isrc/lcm -isystem $(FL_LCMGEN_C) \
	    $$(pkg-config --cflags lcm) $(DEPFLAGS) -c $< -o $@
$(FL_FZ)/obj/lcm/cmd_auth.o: src/lcm/cmd_auth.c $(FL_LCMGEN_STAMP) $(wildcard src/lcm/*.h)
	@mkdir -p $(@D)
	$(CLANG) $(FL_FZ_CFLAGS:-fsanitize=fuzzer,%=-fsanitize=fuzzer-no-link,%) \
	    -D_POSIX_C_SOURCE=200809L -Isrc/lcm -isystem $(FL_LCMGEN_C) $(DEPFLAGS) -c $< -o $@
$(FL_FZ)/fuzz_lcm_cmd: tests/fuzz/fuzz_lcm_cmd.c $(FL_FZ)/obj/lcm/cmd_check.o \
                       $(FL_FZ)/obj/lcm/cmd_auth.o $(FL_FZ_LCMGEN)
	$(CLANG) $(FL_FZ_CFLAGS) -D_POSIX_C_SOURCE=200809L -Isrc/adapter -Isrc/wheel -Isrc/lcm \
	    -isystem $(FL_LCMGEN_C) $$(pkg-config --cflags lcm) $^ -lsodium -lm -o $@
endif
$(FL)/t/fuzz-smoke: $(FL_FUZZERS) FORCE
	$(call fl_wrap,sh tools/fuzz.sh smoke $(FUZZ_SMOKE_RUNS) $(FL_FZ) $(FL_FUZZERS))
fuzz: $(FL_FUZZERS)
	@sh tools/fuzz.sh run $(FUZZ_SECONDS) $(FL_FZ) $(FL_FUZZERS)
# the binary seeds (committed): make fuzz-seeds rewrites them
fuzz-seeds: $(FL_LCMGEN_STAMP)
	@mkdir -p $(FL_FZ) tests/fuzz/corpus/can tests/fuzz/corpus/lcm_cmd
	$(CC) -std=gnu99 -w -O1 -c $(FL_LCMGEN_C)/nadir_wheel_command_t.c -o $(FL_FZ)/seed_wct.o
	$(CC) $(NADIR_CFLAGS) -D_POSIX_C_SOURCE=200809L -Isrc/adapter -Isrc/wheel -Isrc/rwbus -Isrc/lcm \
	    -isystem $(FL_LCMGEN_C) $$(pkg-config --cflags lcm) tests/fuzz/make_seeds.c \
	    src/rwbus/rwbus.c $(FL_FZ)/seed_wct.o -lm -o $(FL_FZ)/make_seeds
	$(FL_FZ)/make_seeds tests/fuzz/corpus/can tests/fuzz/corpus/lcm_cmd

# ---- 6. soak -------------------------------------------------------------
$(FL)/soak: tests/soak/soak.c bench/scene.h $(B)/libnadir.a
	@mkdir -p $(@D)
	$(CC) $(NADIR_CFLAGS) -D_POSIX_C_SOURCE=200809L -Ibench $< $(B)/libnadir.a \
	    $(LDFLAGS) -lm -o $@
$(FL)/t/soak-short: $(FL)/soak FORCE
	$(call fl_wrap,$(FL)/soak --days $(SOAK_SHORT_DAYS))
soak: $(FL)/soak
	$(FL)/soak --days $(SOAK_DAYS) --progress

# ---- 7. benchmarks -------------------------------------------------------
$(B)/bench/bench: bench/bench.c bench/scene.h $(B)/libnadir.a
	@mkdir -p $(@D)
	$(CC) $(NADIR_CFLAGS) -Ibench $< $(B)/libnadir.a $(LDFLAGS) -lm -o $@
$(B)/bench/bench-ir: bench/bench.c bench/scene.h $(B)/libnadir.a
	@mkdir -p $(@D)
	$(CC) $(NADIR_CFLAGS) -Ibench -DNADIR_BENCH_CALLGRIND $< $(B)/libnadir.a \
	    $(LDFLAGS) -lm -o $@
bench: $(B)/bench/bench $(B)/bench/bench-ir
	@sh tools/bench.sh $(B)/bench

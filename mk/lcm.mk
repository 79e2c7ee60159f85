# mk/lcm.mk - the LCM bridge, the flight module, the example controller and
# the software-in-the-loop run (docs/lcm.md).
#
#   make                 also builds $(B)/bin/nadir-fsw, nadir-ctrl, nadir-sil,
#                        nadir-sil-report and $(B)/nadir_types.jar
#   make run             three orbits of sim/scenarios/sil_default.scn into
#                        $(B)/run/ (RUN_ARGS="--realtime", LCM_URL=udpm://...)
#   make spy             lcm-spy with the nadir types (LCM_URL=... to choose
#                        the bus); a log at the flight rates: the speed that
#                        build/run/summary.txt gives, e.g. LCM_URL=
#                        "file://$(CURDIR)/build/run/sil.lcm?speed=0.013"
#   make watch           lcm-spy and a real-time run on one private URL
#                        (WATCH_URL, ttl=0); RUN_ARGS="--duration 600";
#                        results in $(B)/watch/
#   make bench-lcm       publication cost and command latency figures
#
# Generated code (lcm-gen) goes to $(B)/lcmgen and is compiled with its own,
# looser flags; everything else gets the full warning set.

LCM_TYPES    := $(sort $(wildcard lcmtypes/*.lcm))
LCMGEN_DIR   := $(B)/lcmgen
LCMGEN_C     := $(LCMGEN_DIR)/c
LCMGEN_J     := $(LCMGEN_DIR)/java
LCMGEN_STAMP := $(LCMGEN_DIR)/c.stamp
LCMGEN_SRC   := $(LCM_TYPES:lcmtypes/%.lcm=$(LCMGEN_C)/nadir_%.c)
LCMGEN_OBJ   := $(LCM_TYPES:lcmtypes/%.lcm=$(B)/obj/lcmgen/nadir_%.o)
LCM_JAR      ?= /usr/share/java/lcm.jar
JCHART_JAR   ?= /usr/share/java/jchart2d.jar
NADIR_TYPES_JAR := $(B)/nadir_types.jar
NADIR_TOOLS_JAR := $(B)/nadir_lcmtools.jar

LCM_PKG_CFLAGS := $(shell pkg-config --cflags lcm 2>/dev/null)
LCM_PKG_LIBS   := $(shell pkg-config --libs lcm 2>/dev/null)
LCM_HAVE := $(shell pkg-config --exists lcm 2>/dev/null && command -v lcm-gen >/dev/null 2>&1 \
              && command -v javac >/dev/null 2>&1 && echo yes)

# generated C: its own flags (lcm-gen 1.3.1 output trips -Wpedantic etc.)
LCMGEN_CFLAGS := -std=gnu99 $(CFLAGS) $(DEPFLAGS) -w $(LCM_PKG_CFLAGS)
# ours: the project's warning set, POSIX, generated headers as system
# headers, and per layer (the Makefile's graph) the -I of the layers below
LCM_BASE_CFLAGS := $(NADIR_CFLAGS) -D_POSIX_C_SOURCE=200809L -isystem $(LCMGEN_C) $(LCM_PKG_CFLAGS)
CLOCK_INC := -Isrc/clock
LCM_INC   := -Isrc/adapter -Isrc/wheel -Isrc/lcm
FSW_INC   := $(SCN_INC) -Isrc/wheel -Isrc/rwbus -Isrc/can -Isrc/lcm $(CLOCK_INC) -Isrc/fsw
SIM_INC   := $(FSW_INC) -Isim/ctrl -Isim/run
CLOCK_CFLAGS := $(NADIR_CFLAGS) -D_POSIX_C_SOURCE=200809L $(CLOCK_INC)
LCM_OWN_CFLAGS := $(LCM_BASE_CFLAGS) $(LCM_INC)
FSW_CFLAGS := $(LCM_BASE_CFLAGS) $(FSW_INC)
SIM_CFLAGS := $(LCM_BASE_CFLAGS) $(SIM_INC)
LCM_OWN_HDR := $(wildcard include/nadir/*.h src/adapter/*.h src/scenario/*.h src/wheel/*.h src/rwbus/*.h \
                 src/can/*.h src/lcm/*.h src/clock/*.h src/fsw/*.h sim/ctrl/*.h sim/run/*.h)

CLOCK_OBJ := $(patsubst src/clock/%.c,$(B)/obj/clock/%.o,$(wildcard src/clock/*.c))
LCM_LIB_OBJ := $(patsubst src/lcm/%.c,$(B)/obj/lcm/%.o,$(wildcard src/lcm/*.c))
FSW_LIB_OBJ := $(patsubst src/fsw/%.c,$(B)/obj/fsw/%.o,$(filter-out src/fsw/main.c,$(wildcard src/fsw/*.c)))
SIM_LIB_OBJ := $(B)/obj/sim/ctrl/ctrl.o $(B)/obj/sim/run/report.o
# below fsw: the lcm bridge, the wheel-bus driver (the fsw's can:IFACE
# backend), the scenario parser (sil_cfg_load), the clocks, the core
FSW_LIBS := $(B)/libnadir_fsw.a $(B)/libnadir_lcm.a $(B)/liblcmtypes.a $(B)/libnadir_can.a \
            $(B)/libnadir_rwbus.a $(B)/libnadir_scenario.a $(B)/libnadir_clock.a $(B)/libnadir.a
SIM_LIBS := $(B)/libnadir_sim.a $(FSW_LIBS)
LCM_LIBS := $(SIM_LIBS)
LCM_LDLIBS := $(LCM_PKG_LIBS) -lsodium -lm

LCM_BINS := $(B)/bin/nadir-fsw $(B)/bin/nadir-ctrl $(B)/bin/nadir-sil \
            $(B)/bin/nadir-sil-report

# tests/test_lcm*.c and tests/test_fsw*.c are in TEST_BIN (the Makefile's
# wildcard); these explicit rules build them with LCM.
LCM_TEST_SRC := $(sort $(wildcard tests/test_lcm*.c tests/test_fsw*.c))
LCM_TEST_BIN := $(LCM_TEST_SRC:tests/%.c=$(B)/tests/%)

ifeq ($(LCM_HAVE),yes)
ALL_EXTRA += $(B)/libnadir_clock.a $(B)/libnadir_lcm.a $(B)/libnadir_fsw.a $(B)/libnadir_sim.a \
             $(LCM_BINS) $(NADIR_TYPES_JAR) $(NADIR_TOOLS_JAR)
endif
DEPS_SETS += lcm
RUN_TARGET := run-sil

$(LCMGEN_STAMP): $(LCM_TYPES)
	rm -rf $(LCMGEN_C)
	mkdir -p $(LCMGEN_C)
	lcm-gen -c --c-no-pubsub --c-cpath $(LCMGEN_C) --c-hpath $(LCMGEN_C) $(LCM_TYPES)
	touch $@

# (touched: newer than the stamp, so that a second make finds it up to date)
$(LCMGEN_SRC): $(LCMGEN_STAMP)
	@test -f $@ || { echo "lcm-gen did not write $@ (file name must be the struct name)"; exit 1; }
	@touch $@

$(B)/obj/lcmgen/%.o: $(LCMGEN_C)/%.c $(LCMGEN_STAMP)
	@mkdir -p $(@D)
	$(CC) $(LCMGEN_CFLAGS) -c $< -o $@

$(B)/liblcmtypes.a: $(LCMGEN_OBJ)
	rm -f $@
	$(AR) rcs $@ $^

$(B)/obj/clock/%.o: src/clock/%.c $(wildcard src/clock/*.h)
	@mkdir -p $(@D)
	$(CC) $(CLOCK_CFLAGS) -c $< -o $@
$(B)/obj/lcm/%.o: src/lcm/%.c $(LCM_OWN_HDR) $(LCMGEN_STAMP)
	@mkdir -p $(@D)
	$(CC) $(LCM_OWN_CFLAGS) -c $< -o $@
$(B)/obj/fsw/%.o: src/fsw/%.c $(LCM_OWN_HDR) $(LCMGEN_STAMP)
	@mkdir -p $(@D)
	$(CC) $(FSW_CFLAGS) -c $< -o $@
$(B)/obj/sim/ctrl/%.o: sim/ctrl/%.c $(LCM_OWN_HDR) $(LCMGEN_STAMP)
	@mkdir -p $(@D)
	$(CC) $(SIM_CFLAGS) -c $< -o $@
$(B)/obj/sim/run/%.o: sim/run/%.c $(LCM_OWN_HDR) $(LCMGEN_STAMP)
	@mkdir -p $(@D)
	$(CC) $(SIM_CFLAGS) -c $< -o $@

$(B)/libnadir_clock.a: $(CLOCK_OBJ)
	rm -f $@
	$(AR) rcs $@ $^
$(B)/libnadir_lcm.a: $(LCM_LIB_OBJ)
	rm -f $@
	$(AR) rcs $@ $^
$(B)/libnadir_fsw.a: $(FSW_LIB_OBJ)
	rm -f $@
	$(AR) rcs $@ $^
$(B)/libnadir_sim.a: $(SIM_LIB_OBJ)
	rm -f $@
	$(AR) rcs $@ $^

$(B)/bin/nadir-fsw: src/fsw/main.c $(LCM_OWN_HDR) $(FSW_LIBS) | $(B)/bin
	$(CC) $(FSW_CFLAGS) $< $(FSW_LIBS) $(LDFLAGS) $(LCM_LDLIBS) -o $@
$(B)/bin/nadir-ctrl: sim/ctrl/main.c $(LCM_OWN_HDR) $(SIM_LIBS) | $(B)/bin
	$(CC) $(SIM_CFLAGS) $< $(SIM_LIBS) $(LDFLAGS) $(LCM_LDLIBS) -o $@
$(B)/bin/nadir-sil: sim/run/sil.c $(LCM_OWN_HDR) $(SIM_LIBS) | $(B)/bin
	$(CC) $(SIM_CFLAGS) $< $(SIM_LIBS) $(LDFLAGS) $(LCM_LDLIBS) -o $@
$(B)/bin/nadir-sil-report: sim/run/report_main.c $(LCM_OWN_HDR) $(SIM_LIBS) | $(B)/bin
	$(CC) $(SIM_CFLAGS) $< $(SIM_LIBS) $(LDFLAGS) $(LCM_LDLIBS) -o $@

# tests sit above every layer
$(LCM_TEST_BIN): $(B)/tests/%: tests/%.c tests/harness.h $(LCM_OWN_HDR) $(SIM_LIBS) \
                 $(LCM_BINS) $(NADIR_TYPES_JAR) $(NADIR_TOOLS_JAR) | $(B)/tests
	$(CC) $(SIM_CFLAGS) -Itests $< $(SIM_LIBS) $(LDFLAGS) $(LCM_LDLIBS) -o $@

# Java: the types for lcm-spy, and the log checker (decodes a log the way
# lcm-spy does: classes found by fingerprint on the class path)
$(NADIR_TYPES_JAR): $(LCM_TYPES)
	rm -rf $(LCMGEN_J) $(LCMGEN_DIR)/classes
	mkdir -p $(LCMGEN_J) $(LCMGEN_DIR)/classes
	lcm-gen -j --jpath $(LCMGEN_J) $(LCM_TYPES)
	javac -nowarn -encoding UTF-8 -cp $(LCM_JAR) -d $(LCMGEN_DIR)/classes $(LCMGEN_J)/nadir/*.java
	jar cf $@ -C $(LCMGEN_DIR)/classes .

$(NADIR_TOOLS_JAR): src/lcm/java/NadirLogCheck.java $(NADIR_TYPES_JAR)
	rm -rf $(LCMGEN_DIR)/tools
	mkdir -p $(LCMGEN_DIR)/tools
	javac -nowarn -encoding UTF-8 -cp $(LCM_JAR) -d $(LCMGEN_DIR)/tools $<
	jar cf $@ -C $(LCMGEN_DIR)/tools .

.PHONY: run-sil spy watch bench-lcm
SIL_SCENARIO ?= sim/scenarios/sil_default.scn
RUN_ARGS ?=
LCM_URL ?=
run-sil: all
	$(B)/bin/nadir-sil $(SIL_SCENARIO) -o $(B)/run $(if $(LCM_URL),--url '$(LCM_URL)') $(RUN_ARGS)

spy: $(NADIR_TYPES_JAR)
	java -Djava.net.preferIPv4Stack=true -cp $(LCM_JAR):$(JCHART_JAR):$(NADIR_TYPES_JAR) \
	    lcm.spy.Spy $(if $(LCM_URL),--lcm-url='$(LCM_URL)')

# lcm-spy first, then the run at the wall clock, both on WATCH_URL
WATCH_URL ?= udpm://239.255.76.67:7667?ttl=0
WATCH_DIR ?= $(B)/watch
watch: all
	LCM_JAR=$(LCM_JAR) JCHART_JAR=$(JCHART_JAR) sh tools/watch.sh $(B) $(SIL_SCENARIO) \
	    $(WATCH_DIR) '$(WATCH_URL)' $(RUN_ARGS)

bench-lcm: all $(B)/tests/test_lcm_net $(B)/tests/test_lcm_auth
	$(B)/tests/test_lcm_net --bench
	$(B)/tests/test_lcm_auth --bench

# mk/target.mk - the core on emulated flight processors: bare-metal images
# for ARM's MPS2 boards under qemu-system-arm, mps2-an500 (Cortex-M7,
# double-precision FPU) and mps2-an386 (Cortex-M4F, double in software),
# with the project's own board support (sim/target/mps2; docs/target.md).
#
#   make target-test   the core's unit tests on both boards, the digest of
#                      key results against the host's, the fault, overflow
#                      and timeout checks of the runner, and one orbit of
#                      the 10 Hz loop on the M7 against the host's; ends
#                      with "N passed, N failed"
#   make bench-target  instructions per nadir_prop_step per board and
#                      configuration (qemu -icount), the M4F's cost by part,
#                      flash, RAM and painted stack ($(B)/target/bench/)
#   make profile-target  instructions by function of one configuration's
#                      steps (TG_PROFILE_BOARD=m4f|m7, TG_PROFILE_CFG)
#
# `make test` runs target-test (TEST_EXTRA).  The core is the same sources
# built with mk/flight.mk's target flags (FL_M7, FL_M4F).

TG := $(B)/target
QEMU_ARM ?= qemu-system-arm
TG_TIMEOUT ?= 600
TG_BOARDS := m7 m4f
TG_FLAGS_m7 := $(FL_M7)
TG_FLAGS_m4f := $(FL_M4F)
TG_MACHINE_m7 := mps2-an500
TG_MACHINE_m4f := mps2-an386
TG_BSP_SRC := sim/target/mps2/startup.c
TG_BSP_DEP := $(TG_BSP_SRC) sim/target/mps2/bsp.h sim/target/mps2/mps2.ld
# the project's warnings for our code; the board support needs GNU C for
# its inline assembly (the core and the tests stay C99)
TG_CFLAGS = $(WARN) -O2 -g $(TG_FLAGS_$(1)) -ffunction-sections -fdata-sections -Iinclude
TG_LDFLAGS = $(TG_FLAGS_$(1)) --specs=rdimon.specs -nostartfiles -T sim/target/mps2/mps2.ld \
             -Wl,--gc-sections
# The core's tests on the boards (mk/flight.mk's list; none needed a
# change: their data is compiled in, and test_gravity reads its one file,
# tests/data/gravity/small.gfc, through semihosting from the top of the
# tree).  Under qemu's TCG a double operation of the M7 costs the host
# about 40 times what it does natively, and the M4F's software double
# another 20 or so: `make test` runs on the M7 every test but test_prop
# (its 4 x 86 400 one-day invariant runs take more than 5 minutes there;
# the digest runs every configuration of the step instead) and on the M4F
# the tests that end within a minute.  TG_FULL=1 runs every test on both
# boards (the M7's test_prop: 18 minutes here; the M4F's: hours).
TG_SLOW_m7 := test_prop
TG_SLOW_m4f := test_gravity test_orbit test_prop
TG_TESTS_m7 := $(if $(TG_FULL),$(FL_CORE_TNAMES),$(filter-out $(TG_SLOW_m7),$(FL_CORE_TNAMES)))
TG_TESTS_m4f := $(if $(TG_FULL),$(FL_CORE_TNAMES),$(filter-out $(TG_SLOW_m4f),$(FL_CORE_TNAMES)))

ifeq ($(FL_NESTED),)
TEST_EXTRA += $(FL)/t/target-m7 $(FL)/t/target-m4f $(FL)/t/target-digest $(FL)/t/target-runner \
              $(FL)/t/target-loop
endif

.PHONY: target-test bench-target target-images

# tg_board,BOARD: the library, the board support, the test images
define tg_board
$(TG)/$(1)/libnadir.a: $(CORE_SRC) $(wildcard include/nadir/*.h src/core/*.h)
	@$$(MAKE) --no-print-directory FL_NESTED=1 B=$(TG)/$(1) CC=$(FL_ARM_CC) \
	    AR=arm-none-eabi-ar CFLAGS="-O2 -g $(TG_FLAGS_$(1)) -ffunction-sections -fdata-sections" \
	    $(TG)/$(1)/libnadir.a
$(TG)/$(1)/obj/bsp.o: $(TG_BSP_DEP)
	@mkdir -p $$(@D)
	$(FL_ARM_CC) $(call TG_CFLAGS,$(1)) -std=gnu99 $(DEPFLAGS) -c $(TG_BSP_SRC) -o $$@
$(TG)/$(1)/tests/%.elf: tests/%.c tests/harness.h $(TG)/$(1)/obj/bsp.o $(TG)/$(1)/libnadir.a
	@mkdir -p $$(@D)
	$(FL_ARM_CC) $(call TG_CFLAGS,$(1)) -Itests $(DEPFLAGS) $$< $(TG)/$(1)/obj/bsp.o \
	    $(TG)/$(1)/libnadir.a $(call TG_LDFLAGS,$(1)) -lm -o $$@
$(TG)/$(1)/sim/%.elf: sim/target/%.c $(wildcard sim/target/*.h bench/scene.h) \
                      $(TG)/$(1)/obj/bsp.o $(TG)/$(1)/libnadir.a
	@mkdir -p $$(@D)
	$(FL_ARM_CC) $(call TG_CFLAGS,$(1)) -Isim/target/mps2 -Isim/target -Ibench $(DEPFLAGS) \
	    $$< $(TG)/$(1)/obj/bsp.o $(TG)/$(1)/libnadir.a $(call TG_LDFLAGS,$(1)) -lm -o $$@
$(FL)/t/target-$(1): $(TG_TESTS_$(1):%=$(TG)/$(1)/tests/%.elf) FORCE
	$$(call fl_wrap,env -u RUN_SUITE_ONE sh tools/run-suite.sh -j 2 -w "sh tools/target-qemu.sh $(TG_MACHINE_$(1)) $(TG_TIMEOUT)" $(TG)/$(1)/logs $(TG)/$(1) $(TG_TESTS_$(1):%=$(TG)/$(1)/tests/%.elf))
endef
$(foreach b,$(TG_BOARDS),$(eval $(call tg_board,$(b))))

# the digest of key results: the same program on the host and each board
$(TG)/host/digest: sim/target/digest.c $(B)/libnadir.a
	@mkdir -p $(@D)
	$(CC) $(NADIR_CFLAGS) -Ibench $< $(B)/libnadir.a $(LDFLAGS) -lm -o $@
$(FL)/t/target-digest: $(TG)/host/digest $(TG_BOARDS:%=$(TG)/%/sim/digest.elf) FORCE
	$(call fl_wrap,sh tools/target-digest.sh $(TG))

# the runner's own promises, on each board: a failed check, a fault, a
# stack overflow and a hang each fail the run
TG_SELF := pass check udf bus div0 overflow hang stack
define tg_self
$(TG)/$(1)/self/%.elf: sim/target/selftest.c tests/harness.h $(TG)/$(1)/obj/bsp.o
	@mkdir -p $$(@D)
	$(FL_ARM_CC) $(call TG_CFLAGS,$(1)) -Isim/target/mps2 -Itests -DSELFTEST_$$* $$< \
	    $(TG)/$(1)/obj/bsp.o $(call TG_LDFLAGS,$(1)) -lm -o $$@
endef
$(foreach b,$(TG_BOARDS),$(eval $(call tg_self,$(b))))
$(FL)/t/target-runner: $(foreach b,$(TG_BOARDS),$(TG_SELF:%=$(TG)/$(b)/self/%.elf)) FORCE
	$(call fl_wrap,sh tools/target-selftest.sh $(TG_MACHINE_m7) $(TG)/m7/self $(TG_MACHINE_m4f) $(TG)/m4f/self)

target-images: $(foreach b,$(TG_BOARDS),$(FL_CORE_TNAMES:%=$(TG)/$(b)/tests/%.elf))
target-test: $(FL)/t/target-m7 $(FL)/t/target-m4f $(FL)/t/target-digest $(FL)/t/target-runner \
             $(FL)/t/target-loop
	@sh tools/run-suite.sh $(TG)/logs $(TG) $^

# the 10 Hz flight loop: on the Cortex-M7 board and, for comparison, on
# the host (sim/target/loop.c with -DLOOP_HOST)
TG_LOOP_DEP := sim/target/loop.c bench/scene.h src/fsw/wheel_model.c src/fsw/wheel_model.h \
               src/wheel/wheel_if.h
define tg_loop
$(TG)/$(1)/sim/loop.elf: $(TG_LOOP_DEP) $(TG)/$(1)/obj/bsp.o $(TG)/$(1)/libnadir.a
	@mkdir -p $$(@D)
	$(FL_ARM_CC) $(call TG_CFLAGS,$(1)) -Isim/target/mps2 -Ibench -Isrc/wheel -Isrc/fsw $(DEPFLAGS) \
	    sim/target/loop.c src/fsw/wheel_model.c $(TG)/$(1)/obj/bsp.o $(TG)/$(1)/libnadir.a \
	    $(call TG_LDFLAGS,$(1)) -Wl,-Map=$$@.map -lm -o $$@
endef
$(foreach b,$(TG_BOARDS),$(eval $(call tg_loop,$(b))))
$(TG)/host/loop: $(TG_LOOP_DEP) $(B)/libnadir.a
	@mkdir -p $(@D)
	$(CC) $(NADIR_CFLAGS) -DLOOP_HOST -Ibench -Isrc/wheel -Isrc/fsw sim/target/loop.c \
	    src/fsw/wheel_model.c $(B)/libnadir.a $(LDFLAGS) -lm -o $@
$(FL)/t/target-loop: $(TG)/m7/sim/loop.elf $(TG)/host/loop FORCE
	$(call fl_wrap,sh tools/target-loop.sh $(TG))

# the benchmark: each board under -icount shift=0, then the report
# (tools/target-bench-report.py: the tables of docs/performance.md and
# docs/flight-readiness.md)
bench-target: $(TG_BOARDS:%=$(TG)/%/sim/bench.elf) $(TG_BOARDS:%=$(TG)/%/sim/loop.elf) \
              $(TG_BOARDS:%=$(TG)/%/libnadir.a)
	@mkdir -p $(TG)/bench
	sh tools/target-qemu.sh $(TG_MACHINE_m7) 1800 $(TG)/m7/sim/bench.elf \
	    -icount shift=0,sleep=off >$(TG)/bench/m7.txt 2>&1
	sh tools/target-qemu.sh $(TG_MACHINE_m4f) 3600 $(TG)/m4f/sim/bench.elf \
	    -icount shift=0,sleep=off >$(TG)/bench/m4f.txt 2>&1
	sh tools/target-qemu.sh $(TG_MACHINE_m7) 1800 $(TG)/m7/sim/loop.elf \
	    -icount shift=0,sleep=off >$(TG)/bench/loop-m7.txt 2>&1
	sh tools/target-qemu.sh $(TG_MACHINE_m4f) 3600 $(TG)/m4f/sim/loop.elf \
	    -icount shift=0,sleep=off >$(TG)/bench/loop-m4f.txt 2>&1 || true
	@$(PYTHON) tools/target-bench-report.py $(TG) | tee $(TG)/bench/report.md

# where the time goes: one configuration alone (TG_PROFILE_CFG, the index
# of sim/target/bench.c's list; 2 = attitude+wheels+torques), its steps
# profiled by function from qemu's log of executed blocks
# (tools/target-profile.py)
TG_PROFILE_CFG ?= 2
TG_PROFILE_BOARD ?= m4f
$(TG)/%/sim/profile.elf: sim/target/bench.c bench/scene.h $(TG)/%/obj/bsp.o $(TG)/%/libnadir.a
	@mkdir -p $(@D)
	$(FL_ARM_CC) $(call TG_CFLAGS,$*) -Isim/target/mps2 -Ibench -DBENCH_ONLY=$(TG_PROFILE_CFG) \
	    -DBENCH_PARTS=0 -DBENCH_LONG=0 -DBENCH_STEPS=100 -DBENCH_WARMUP=0 $< \
	    $(TG)/$*/obj/bsp.o $(TG)/$*/libnadir.a $(call TG_LDFLAGS,$*) -lm -o $@
.PHONY: profile-target
profile-target: $(TG)/$(TG_PROFILE_BOARD)/sim/profile.elf
	@mkdir -p $(TG)/bench
	timeout 1800 $(QEMU_ARM) -M $(TG_MACHINE_$(TG_PROFILE_BOARD)) -nographic -monitor none \
	    -serial none -semihosting-config enable=on,target=native -icount shift=0,sleep=off \
	    -d in_asm,exec,nochain -kernel $< 2>&1 >/dev/null </dev/null \
	    | $(PYTHON) tools/target-profile.py $< | tee $(TG)/bench/profile-$(TG_PROFILE_BOARD).txt

# mk/can.mk - the reaction-wheel bus: codec, SocketCAN driver, wheel
# emulator, their tests (host) and the vcan tests (host with CAN, else a VM).
#
#   $(B)/libnadir_rwbus.a   codec + link contract (src/rwbus/)
#   $(B)/libnadir_can.a     master + SocketCAN + driver (src/can/)
#   $(B)/bin/nadir-rw-emu   wheel emulator (sim/rw_emu/); with LCM (liblcm-dev
#                           and lcm-gen present) it also takes faults from
#                           LCM (--lcm-faults) and is linked dynamically
#                           (Debian ships no static liblcm), else static
#   $(B)/bin/nadir-rwbus    decode / master / load tool, static
#   $(B)/can/can_sil        vcan integration test program, static
#   $(B)/can/sil_vcan       with LCM: the monitor of the three-process SIL
#                           over vcan (tests/vm/sil_vcan.c), dynamic
# Static binaries run unchanged inside the test VM's initramfs; the dynamic
# ones get their shared libraries copied in (tests/vm/mkinitramfs.sh).

# layers (the Makefile's graph): rwbus (codec and link, src/rwbus/, pure
# C99) <- can (master, SocketCAN, driver: also the wheel interface) <- the
# emulator (sim/rw_emu: the codec, the link and the SocketCAN transport)
RWBUS_INC := -Isrc/adapter -Isrc/rwbus
CAN_INC := -Isrc/wheel $(RWBUS_INC) -Isrc/can
EMU_INC := $(CAN_INC) -Isim/rw_emu
RWBUS_CFLAGS := $(NADIR_CFLAGS) $(RWBUS_INC)
CAN_CFLAGS := $(NADIR_CFLAGS) -D_DEFAULT_SOURCE $(CAN_INC)
EMU_CFLAGS := $(NADIR_CFLAGS) -D_DEFAULT_SOURCE $(EMU_INC)
RWBUS_HDR := $(wildcard src/adapter/*.h src/rwbus/*.h include/nadir/*.h)
CAN_HDR := $(wildcard src/can/*.h src/wheel/*.h) $(RWBUS_HDR)
EMU_HDR := $(wildcard sim/rw_emu/*.h) $(CAN_HDR)
RWBUS_LIB_OBJ := $(B)/obj/rwbus/rwbus.o
CAN_LIB_SRC := src/can/rw_master.c src/can/can_sock.c src/can/can_wheels.c
CAN_LIB_OBJ := $(CAN_LIB_SRC:src/can/%.c=$(B)/obj/can/%.o)
CAN_NODE_OBJ := $(B)/obj/sim/rw_emu/rw_node.o
CAN_LIBS := $(B)/libnadir_can.a $(B)/libnadir_rwbus.a
CAN_STATIC := -static

$(B)/obj/rwbus/%.o: src/rwbus/%.c $(RWBUS_HDR) | $(B)/obj/rwbus
	$(CC) $(RWBUS_CFLAGS) -c $< -o $@
$(B)/obj/can/%.o: src/can/%.c $(CAN_HDR) | $(B)/obj/can
	$(CC) $(CAN_CFLAGS) -c $< -o $@
$(CAN_NODE_OBJ): sim/rw_emu/rw_node.c $(EMU_HDR)
	@mkdir -p $(@D)
	$(CC) $(EMU_CFLAGS) -c $< -o $@
$(B)/libnadir_rwbus.a: $(RWBUS_LIB_OBJ)
	rm -f $@
	$(AR) rcs $@ $^
$(B)/libnadir_can.a: $(CAN_LIB_OBJ)
	rm -f $@
	$(AR) rcs $@ $^

# LCM for the emulator's --lcm-faults and the SIL monitor: the generated C
# types of lcmtypes/ (rules in mk/lcm.mk, built in $(B)/lcmgen).
CAN_LCM := $(shell pkg-config --exists lcm 2>/dev/null && command -v lcm-gen >/dev/null 2>&1 && echo yes)
ifeq ($(CAN_LCM),yes)
CAN_LCM_CFLAGS = -DNADIR_RW_EMU_LCM -isystem $(B)/lcmgen/c $(shell pkg-config --cflags lcm)
CAN_LCM_LIBS = $(B)/liblcmtypes.a $(shell pkg-config --libs lcm)
CAN_LCM_DEPS := $(B)/liblcmtypes.a
CAN_EMU_LINK :=
else
CAN_LCM_CFLAGS :=
CAN_LCM_LIBS :=
CAN_LCM_DEPS :=
CAN_EMU_LINK := $(CAN_STATIC)
endif

$(B)/bin/nadir-rw-emu: sim/rw_emu/main.c $(CAN_NODE_OBJ) $(CAN_LIBS) $(EMU_HDR) $(CAN_LCM_DEPS) | $(B)/bin
	$(CC) $(EMU_CFLAGS) $(CAN_LCM_CFLAGS) $< $(CAN_NODE_OBJ) $(CAN_LIBS) \
	    $(CAN_LCM_LIBS) $(LDFLAGS) $(CAN_EMU_LINK) -lm -o $@
$(B)/bin/nadir-rwbus: src/can/rwbus_tool.c $(CAN_LIBS) $(CAN_HDR) | $(B)/bin
	$(CC) $(CAN_CFLAGS) $< $(CAN_LIBS) $(LDFLAGS) $(CAN_STATIC) -lm -o $@
$(B)/can/can_sil: tests/vm/can_sil.c $(CAN_LIBS) $(CAN_HDR) | $(B)/can
	$(CC) $(CAN_CFLAGS) -Itests $< $(CAN_LIBS) $(LDFLAGS) $(CAN_STATIC) -lm -o $@
$(B)/can/sil_vcan: tests/vm/sil_vcan.c $(CAN_HDR) $(CAN_LCM_DEPS) | $(B)/can
	$(CC) $(CAN_CFLAGS) $(CAN_LCM_CFLAGS) -Itests $< $(CAN_LCM_LIBS) $(LDFLAGS) -lm -o $@

# host unit tests (tests/test_can_*.c): explicit rules, they need the codec
# and (the master's test) the emulator's node
CAN_TEST_BIN := $(patsubst tests/%.c,$(B)/tests/%,$(wildcard tests/test_can*.c))
$(CAN_TEST_BIN): $(B)/tests/%: tests/%.c tests/harness.h $(CAN_NODE_OBJ) $(CAN_LIBS) $(EMU_HDR) | $(B)/tests
	$(CC) $(EMU_CFLAGS) -Itests $< $(CAN_NODE_OBJ) $(CAN_LIBS) $(LDFLAGS) -lm -o $@

$(B)/obj/rwbus $(B)/obj/can $(B)/can:
	mkdir -p $@

ALL_EXTRA += $(B)/libnadir_rwbus.a $(B)/libnadir_can.a $(B)/bin/nadir-rw-emu $(B)/bin/nadir-rwbus $(B)/can/can_sil
ifeq ($(CAN_LCM),yes)
ALL_EXTRA += $(B)/can/sil_vcan
endif
DEPS_SETS += can

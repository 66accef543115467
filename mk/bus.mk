# Bus link (issue 8): SocketCAN system test in a Debian-kernel VM (test-can, part of make test).
# Processor-in-the-loop on the emulated Cortex-M7 is in mk/pil.mk.
BUS_VM := $(BUILD)/vm
BUS_ROOTFS := $(BUS_VM)/rootfs
BUS_STATIC_CLIS := topspin-fsw topspin-busdrv
CAN_FRAMES ?= 50
# closed-loop scenario of the VM run (topspin-sim --bus can:vcan0 against topspin-fsw), seconds
CAN_SCENARIO ?= sim/scenarios/scd2-spinup.ini
CAN_DURATION ?= 30

# Debian's kernel (downloaded, not installed) and its CAN modules
$(BUS_VM)/vmlinux: vm/fetch_kernel.sh | $(DEPS_STAMP)
	@bash vm/fetch_kernel.sh $(BUS_VM)

# statically linked host programs for the initramfs (same objects as build/host/bin)
$(BUS_VM)/bin/%: $(HOST)/obj/tools/cli/%.o $(LIB_PORT) $(LIB)
	@mkdir -p $(@D)
	$(CC) $(HOST_CFLAGS) -static $^ -lm -o $@
# topspin-sim: the objects of $(HOST)/bin/topspin-sim (mk/sim.mk), linked -static and stripped;
# the recipe expands SIM_OBJ / SIM_LIBS when it runs (mk/sim.mk is read after this file).
# libccd has no static archive in Debian: its only user, the sun-sensor shadowing
# (sim/builtin/shadow.cpp, compiled once), references it weakly, so this binary links without
# -lccd and refuses a scenario with shadow.parts > 0 (test: sim-shadow-noccd in mk/sim.mk).
$(BUS_VM)/bin/topspin-sim: $(HOST)/bin/topspin-sim $(LIB_PORT) $(LIB)
	@mkdir -p $(@D)
	$(CXX) -static -s $(HOST)/obj/sim/tools/topspin-sim.o $(SIM_OBJ) \
		$(LIB_PORT) $(LIB) $(filter-out -lccd,$(SIM_LIBS)) -o $@
$(BUS_VM)/bin/qexit: vm/qexit.c
	@mkdir -p $(@D)
	$(CC) -O2 -static $< -o $@
$(BUS_VM)/bin/errinj: vm/errinj.c
	@mkdir -p $(@D)
	$(CC) -std=c11 -O2 -Wall -Wextra -Werror -static $< -o $@

$(BUS_VM)/initrd.cpio.gz: vm/init $(BUS_VM)/vmlinux $(BUS_VM)/bin/qexit $(BUS_VM)/bin/errinj \
		$(BUS_VM)/bin/topspin-sim $(addprefix $(BUS_VM)/bin/,$(BUS_STATIC_CLIS)) $(CAN_SCENARIO)
	@rm -rf $(BUS_ROOTFS) && mkdir -p $(BUS_ROOTFS)/{bin,proc,sys,dev,tmp,scen,lib/modules}
	@cp /bin/busybox $(BUS_ROOTFS)/bin/busybox
	@cp vm/init $(BUS_ROOTFS)/init && chmod +x $(BUS_ROOTFS)/init
	@cp $(BUS_VM)/bin/* $(BUS_ROOTFS)/bin/
	@cp $(CAN_SCENARIO) $(BUS_ROOTFS)/scen/
	@cp $(BUS_VM)/modules/*.ko $(BUS_ROOTFS)/lib/modules/
	@cd $(BUS_ROOTFS) && find . | cpio -o -H newc --quiet | gzip -1 > ../initrd.cpio.gz

.PHONY: test-can can-vm
can-vm: $(BUS_VM)/vmlinux $(BUS_VM)/initrd.cpio.gz
test-can: | $(DEPS_STAMP)
	@$(MAKE) --no-print-directory can-vm $(HOST)/bin/topspin-busdrv $(HOST)/bin/topspin-sim >/dev/null
	@$(PY) tools/can_vm.py $(BUILD) $(CAN_FRAMES) --scenario $(CAN_SCENARIO) --duration $(CAN_DURATION)

TEST_EXTRA += test-can
CLEAN_EXTRA += $(BUS_VM)

# SocketCAN transport unit test (test/unit/test_can_host.c): links the host transport with its
# system calls wrapped, so ENOBUFS / EINTR / timeouts / error frames run without kernel CAN.
CAN_HOST_WRAP := -Wl,--wrap=write,--wrap=read,--wrap=poll,--wrap=nanosleep,--wrap=socket \
	-Wl,--wrap=setsockopt,--wrap=bind,--wrap=if_nametoindex
$(HOST)/test/test_can_host: $(HOST)/obj/test/unit/test_can_host.o $(TEST_COMMON_OBJ) \
		$(HOST)/obj/src/port/host/can_host.o $(HOST)/obj/src/port/host/can_link.o \
		$(HOST)/obj/src/port/host/can_log.o $(LIB)
	@mkdir -p $(@D)
	$(CC) $(HOST_CFLAGS) $^ $(HEAP_WRAP) $(CAN_HOST_WRAP) $(CUNIT_LIBS) -lm -o $@
$(ASAN)/test/test_can_host: $(ASAN)/obj/test/unit/test_can_host.o $(TEST_COMMON_OBJ_ASAN) \
		$(ASAN)/obj/src/port/host/can_host.o $(ASAN)/obj/src/port/host/can_link.o \
		$(ASAN)/obj/src/port/host/can_log.o $(LIB_ASAN)
	@mkdir -p $(@D)
	$(CC) $(HOST_CFLAGS) $(SAN_FLAGS) $^ $(HEAP_WRAP) $(CAN_HOST_WRAP) $(CUNIT_LIBS) -lm -o $@

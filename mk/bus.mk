# Bus link (issue 8): SocketCAN system test in a Debian-kernel VM (test-can, part of make test).
# Processor-in-the-loop on the emulated Cortex-M7 is in mk/pil.mk.
BUS_VM := $(BUILD)/vm
BUS_ROOTFS := $(BUS_VM)/rootfs
BUS_STATIC_CLIS := topspin-fsw topspin-busdrv
CAN_FRAMES ?= 50

# Debian's kernel (downloaded, not installed) and its CAN modules
$(BUS_VM)/vmlinux: vm/fetch_kernel.sh | $(DEPS_STAMP)
	@bash vm/fetch_kernel.sh $(BUS_VM)

# statically linked host programs for the initramfs (same objects as build/host/bin)
$(BUS_VM)/bin/%: $(HOST)/obj/tools/cli/%.o $(LIB_PORT) $(LIB)
	@mkdir -p $(@D)
	$(CC) $(HOST_CFLAGS) -static $^ -lm -o $@
$(BUS_VM)/bin/qexit: vm/qexit.c
	@mkdir -p $(@D)
	$(CC) -O2 -static $< -o $@

$(BUS_VM)/initrd.cpio.gz: vm/init $(BUS_VM)/vmlinux $(BUS_VM)/bin/qexit \
		$(addprefix $(BUS_VM)/bin/,$(BUS_STATIC_CLIS))
	@rm -rf $(BUS_ROOTFS) && mkdir -p $(BUS_ROOTFS)/{bin,proc,sys,dev,tmp,lib/modules}
	@cp /bin/busybox $(BUS_ROOTFS)/bin/busybox
	@cp vm/init $(BUS_ROOTFS)/init && chmod +x $(BUS_ROOTFS)/init
	@cp $(BUS_VM)/bin/* $(BUS_ROOTFS)/bin/
	@cp $(BUS_VM)/modules/*.ko $(BUS_ROOTFS)/lib/modules/
	@cd $(BUS_ROOTFS) && find . | cpio -o -H newc --quiet | gzip -1 > ../initrd.cpio.gz

.PHONY: test-can can-vm
can-vm: $(BUS_VM)/vmlinux $(BUS_VM)/initrd.cpio.gz
test-can: | $(DEPS_STAMP)
	@$(MAKE) --no-print-directory can-vm $(HOST)/bin/topspin-busdrv >/dev/null
	@$(PY) tools/can_vm.py $(BUILD) $(CAN_FRAMES)

TEST_EXTRA += test-can
CLEAN_EXTRA += $(BUS_VM)

# Processor-in-the-loop (issue 8, docs/pil.md): one flight image per mission application on the
# emulated Cortex-M7 (qemu-system-arm -M mps2-an500 -icount shift=0) speaking SLCAN to topspin-sim
# in lockstep over its UART0 (the issue's link; ~4x real time through QEMU's one-byte CMSDK UART)
# or, with PIL_LINK=shlink, the same SLCAN bytes over semihosting FIFOs (~200x real time),
# compared with the same scenario in SIL (topspin-sim --bus loop).
#
#   make pil [SCENARIO=sim/scenarios/X.ini] [PIL_DURATION=S] [PIL_LINK=uart|shlink]  build/pil/
#   make pil-short, pil-short-uart                  part of make test (build/pil-short*/)
#   make bench-pil                                  part of make bench (parts/pil.json, pil_shlink.json)
#
# build/cortex-m7/pil-<app>.elf is test/target/pil.c compiled with -DPIL_APP_<APP> (the generic
# test/target rule also builds pil.elf, the busloop image, for both cores).
PIL_APPS := busloop demo interball scd rosat ussp
PIL_CORE := cortex-m7
PIL_OBJ := $(BUILD)/$(PIL_CORE)/pil-obj
PIL_ELFS := $(patsubst %,$(BUILD)/$(PIL_CORE)/pil-%.elf,$(PIL_APPS))
PIL_TOOLS := $(HOST)/bin/topspin-sim

SCENARIO ?= sim/scenarios/interball-auroral.ini
PIL_LINK ?= uart
# default length: 300 s over UART0 (~1-2 min), 1800 s over the semihosting link (~10 s)
PIL_DURATION ?= $(if $(filter uart,$(PIL_LINK)),300,1800)
# make test: the default mission over UART0 (20 s), and 120 s of it over the semihosting link
PIL_SHORT_SCENARIO ?= sim/scenarios/interball-auroral.ini
PIL_SHORT_DURATION ?= 120
PIL_UART_SCENARIO ?= sim/scenarios/interball-auroral.ini
PIL_UART_DURATION ?= 20
PIL_ARGS ?=
pil_uc = $(shell printf '%s' '$(1)' | tr a-z A-Z)

PIL_APP_OBJS := $(patsubst %,$(PIL_OBJ)/pil-%.o,$(PIL_APPS))
# static pattern rules: only these targets (a plain pattern would also offer to make the included
# .d files through make's built-in %: %.o)
$(PIL_APP_OBJS): $(PIL_OBJ)/pil-%.o: test/target/pil.c | $(DEPS_STAMP)
	@mkdir -p $(@D)
	@echo "CC-$(PIL_CORE) $< (PIL_APP_$(call pil_uc,$*))"
	@$(CROSS)gcc $(call TGT_CFLAGS,$(PIL_CORE)) -DPIL_APP_$(call pil_uc,$*) \
		-MMD -MP -c $< -o $@
$(PIL_ELFS): $(BUILD)/$(PIL_CORE)/pil-%.elf: $(PIL_OBJ)/pil-%.o $(call obj,$(BUILD)/$(PIL_CORE),$(PORT_CM_SRC)) \
		$(BUILD)/$(PIL_CORE)/libtopspin.a src/port/cortex-m/mps2.ld
	$(CROSS)gcc $(filter %.o %.a,$^) $(call TGT_LDFLAGS,$(PIL_CORE),pil-$*) -lm -o $@

.PHONY: pil pil-images pil-short pil-short-uart bench-pil
pil-images: $(PIL_ELFS)
TARGET_EXTRA += $(PIL_ELFS)
PIL_PREREQ = @$(MAKE) --no-print-directory -j$(JOBS) $(PIL_ELFS) $(PIL_TOOLS) >/dev/null

pil: | $(DEPS_STAMP)
	$(PIL_PREREQ)
	@$(PY) tools/pil.py $(BUILD) $(SCENARIO) --duration $(PIL_DURATION) --link $(PIL_LINK) $(PIL_ARGS)
pil-short: | $(DEPS_STAMP)
	$(PIL_PREREQ)
	@$(PY) tools/pil.py $(BUILD) $(PIL_SHORT_SCENARIO) --duration $(PIL_SHORT_DURATION) \
		--link shlink --out $(BUILD)/pil-short $(PIL_ARGS)
pil-short-uart: | $(DEPS_STAMP)
	$(PIL_PREREQ)
	@$(PY) tools/pil.py $(BUILD) $(PIL_UART_SCENARIO) --duration $(PIL_UART_DURATION) --link uart \
		--out $(BUILD)/pil-short-uart $(PIL_ARGS)
bench-pil: | $(DEPS_STAMP)
	$(PIL_PREREQ)
	@$(PY) tools/pil.py $(BUILD) $(SCENARIO) --duration 300 --link uart --out $(BUILD)/bench/pil \
		--bench $(BUILD)/bench/parts/pil.json
	@$(PY) tools/pil.py $(BUILD) $(SCENARIO) --duration 1800 --link shlink \
		--out $(BUILD)/bench/pil-shlink --bench $(BUILD)/bench/parts/pil_shlink.json \
		--bench-prefix pil_shlink.

TEST_EXTRA += pil-short pil-short-uart
BENCH_EXTRA += bench-pil
CLEAN_EXTRA += $(BUILD)/pil $(BUILD)/pil-short $(BUILD)/pil-short-uart $(PIL_OBJ)

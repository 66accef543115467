# Processor-in-the-loop (issue 8, docs/pil.md): one flight image per mission application on the
# emulated Cortex-M7 (qemu-system-arm -M mps2-an500 -icount shift=0), SLCAN over UART0 to
# topspin-sim in lockstep, compared with the same scenario in SIL (topspin-sim --bus loop).
#
#   make pil [SCENARIO=sim/scenarios/X.ini] [PIL_DURATION=S]   default scenario, build/pil/
#   make pil-short                                               part of make test, build/pil-short/
#   make bench-pil                                               part of make bench
#
# build/cortex-m7/pil-<app>.elf is test/target/pil.c compiled with -DPIL_APP_<APP> (the generic
# test/target rule also builds pil.elf, the busloop image, for both cores).
PIL_APPS := busloop demo interball scd rosat ussp
PIL_CORE := cortex-m7
PIL_OBJ := $(BUILD)/$(PIL_CORE)/pil-obj
PIL_ELFS := $(patsubst %,$(BUILD)/$(PIL_CORE)/pil-%.elf,$(PIL_APPS))
PIL_TOOLS := $(HOST)/bin/topspin-sim $(HOST)/bin/topspin-busdrv

SCENARIO ?= sim/scenarios/interball-auroral.ini
PIL_DURATION ?= 1200
PIL_SHORT_SCENARIO ?= sim/scenarios/interball-auroral.ini
PIL_SHORT_DURATION ?= 60
PIL_ARGS ?=
pil_uc = $(shell printf '%s' '$(1)' | tr a-z A-Z)

$(PIL_OBJ)/pil-%.o: test/target/pil.c | $(DEPS_STAMP)
	@mkdir -p $(@D)
	@echo "CC-$(PIL_CORE) $< (PIL_APP_$(call pil_uc,$*))"
	@$(CROSS)gcc $(call TGT_CFLAGS,$(PIL_CORE)) -DPIL_APP_$(call pil_uc,$*) \
		-MMD -MP -c $< -o $@
$(BUILD)/$(PIL_CORE)/pil-%.elf: $(PIL_OBJ)/pil-%.o $(call obj,$(BUILD)/$(PIL_CORE),$(PORT_CM_SRC)) \
		$(BUILD)/$(PIL_CORE)/libtopspin.a src/port/cortex-m/mps2.ld
	$(CROSS)gcc $(filter %.o %.a,$^) $(call TGT_LDFLAGS,$(PIL_CORE),pil-$*) -lm -o $@

.PHONY: pil pil-images pil-short bench-pil
pil-images: $(PIL_ELFS)
TARGET_EXTRA += $(PIL_ELFS)

pil: | $(DEPS_STAMP)
	@$(MAKE) --no-print-directory -j$(JOBS) $(PIL_ELFS) $(PIL_TOOLS) >/dev/null
	@$(PY) tools/pil.py $(BUILD) $(SCENARIO) --duration $(PIL_DURATION) $(PIL_ARGS)
pil-short: | $(DEPS_STAMP)
	@$(MAKE) --no-print-directory -j$(JOBS) $(PIL_ELFS) $(PIL_TOOLS) >/dev/null
	@$(PY) tools/pil.py $(BUILD) $(PIL_SHORT_SCENARIO) --duration $(PIL_SHORT_DURATION) \
		--out $(BUILD)/pil-short $(PIL_ARGS)
bench-pil: | $(DEPS_STAMP)
	@$(MAKE) --no-print-directory -j$(JOBS) $(PIL_ELFS) $(PIL_TOOLS) >/dev/null
	@$(PY) tools/pil.py $(BUILD) $(SCENARIO) --duration $(PIL_DURATION) --out $(BUILD)/bench/pil \
		--bench $(BUILD)/bench/parts/pil.json

TEST_EXTRA += pil-short
BENCH_EXTRA += bench-pil
CLEAN_EXTRA += $(BUILD)/pil $(BUILD)/pil-short $(PIL_OBJ)

# Environment models (issue 4): IGRF table generation, tests and benchmark.
IGRF_SHC := data/igrf/IGRF14.shc
IGRF_GEN := $(BUILD)/gen/igrf_table.c $(BUILD)/gen/igrf_table.h

$(BUILD)/gen/igrf_table.h: $(BUILD)/gen/igrf_table.c
$(BUILD)/gen/igrf_table.c: tools/igrf_gen.py $(IGRF_SHC)
	@mkdir -p $(@D)
	python3 tools/igrf_gen.py $(IGRF_SHC) $(@D)

# every build of the object that compiles the generated table waits for it
$(HOST)/obj/src/env/igrf/igrf_data.o $(ASAN)/obj/src/env/igrf/igrf_data.o \
$(foreach c,$(CORES),$(BUILD)/$(c)/obj/src/env/igrf/igrf_data.o): $(IGRF_GEN)

lint: $(IGRF_GEN)

# instruction-count benchmark on both QEMU cores (make bench)
.PHONY: env-bench
BENCH_EXTRA += env-bench
env-bench: $(foreach c,$(CORES),$(BUILD)/$(c)/bench_env.elf)
	@$(PY) tools/bench_env.py $(BUILD)

# ROSAT gyro-degraded attitude (issue 9) under topspin-sim, the one plant (issue 14): scenario
# sim/scenarios/rosat-2gyro.ini (fsw.app = rosat), ROSAT-only plant parts in
# sim/models/rosat.cpp, checks and bench by tools/rosat_check.py (keys rosat.*).
.PHONY: rosat-scenario rosat-bench
TEST_EXTRA += rosat-scenario
rosat-scenario: $(HOST)/bin/topspin-sim | $(DEPS_STAMP)
	@$(PY) tools/rosat_check.py --build $(BUILD) --short

BENCH_EXTRA += rosat-bench
rosat-bench: $(HOST)/bin/topspin-sim $(BUILD)/cortex-m7/bench_rosat.elf | $(DEPS_STAMP)
	@$(PY) tools/rosat_check.py --build $(BUILD) --bench

# ROSAT in PIL (make test): 60 s of the scenario on the emulated Cortex-M7 over the semihosting
# link, compared with SIL (tools/pil.py; the full PIL run is make pil SCENARIO=...rosat-2gyro.ini)
.PHONY: rosat-pil-short
TEST_EXTRA += rosat-pil-short
rosat-pil-short: $(HOST)/bin/topspin-sim $(BUILD)/$(PIL_CORE)/pil-rosat.elf | $(DEPS_STAMP)
	@$(PY) tools/pil.py $(BUILD) sim/scenarios/rosat-2gyro.ini --duration 60 --link shlink \
		--out $(BUILD)/rosat-pil-short

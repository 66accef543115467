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

# Monte Carlo campaigns (issue 17): tools/topspin_mc.py, installed by `make all` as
# build/host/bin/topspin-mc (a wrapper that runs it with build/venv's python against this build's
# topspin-sim). Tests: test/py/test_mc*.py (picked up by the top-level wildcard: unit checks,
# 20-run smoke campaigns, a real Dask scheduler + 2 workers, a real single-node Slurm).
# Bench: `make mc-bench` (in BENCH_EXTRA) -> build/bench/parts/mc.json, docs/mc.md.
MC_BIN := $(HOST)/bin/topspin-mc
ALL_EXTRA += $(MC_BIN)
$(MC_BIN): mk/mc.mk | $(DEPS_STAMP)
	@mkdir -p $(@D)
	@{ echo '#!/bin/sh'; \
	  echo '# topspin-mc (issue 17, tools/topspin_mc.py) with the project venv; docs/mc.md'; \
	  echo 'exec "$(abspath $(PY))" "$(abspath tools/topspin_mc.py)" --sim "$(abspath $(HOST)/bin/topspin-sim)" "$$@"'; \
	} > $@ && chmod +x $@

# The campaigns of `make bench` (tools/mc/*.ini; shortened durations and run counts in
# tools/mc_bench.py, documented in docs/mc.md). Overrides: MC_RUNS=N, MC_JOBS=J,
# MC_ONLY=interball_auroral,interball_tail,... (campaign names of tools/mc_bench.py, or dask),
# MC_FULL=1 (the full-length scenarios, no --duration: build/mc-bench/NAME_full), MC_NICE=15
# (the campaigns share the machine). The acceptance tables of the campaigns run are written to
# build/mc-bench/tables.md; `make mc-tables` puts them into docs/tos.md, spincoil.md, rosat.md,
# ggacs.md.
MC_RUNS ?=
MC_JOBS ?=
MC_ONLY ?=
MC_FULL ?=
MC_NICE ?= 15
.PHONY: mc-bench mc-tables
BENCH_EXTRA += mc-bench
mc-bench: $(MC_BIN) $(HOST)/bin/topspin-sim | $(DEPS_STAMP)
	@nice -n $(MC_NICE) $(PY) tools/mc_bench.py --build $(BUILD) --out $(BUILD)/mc-bench \
		--bench $(BUILD)/bench/parts/mc.json --tables $(BUILD)/mc-bench/tables.md \
		$(if $(MC_RUNS),--runs $(MC_RUNS)) $(if $(MC_JOBS),--jobs $(MC_JOBS)) \
		$(if $(MC_ONLY),--only $(MC_ONLY)) $(if $(MC_FULL),--full)
MC_TABLE = $(PY) tools/mc/acceptance_table.py
mc-tables: | $(DEPS_STAMP)
	@$(MC_TABLE) $(BUILD)/mc-bench/interball_auroral $(BUILD)/mc-bench/interball_tail --update docs/tos.md
	@$(MC_TABLE) $(BUILD)/mc-bench/scd2_spinup $(BUILD)/mc-bench/scd2_precession --update docs/spincoil.md
	@$(MC_TABLE) $(BUILD)/mc-bench/rosat_2gyro $(BUILD)/mc-bench/rosat_2gyro_stale --update docs/rosat.md
	@$(MC_TABLE) $(BUILD)/mc-bench/ussp --update docs/ggacs.md
CLEAN_EXTRA += $(BUILD)/mc-bench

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
# tools/mc_bench.py, documented in docs/mc.md; MC_RUNS=N MC_JOBS=J override, e.g. MC_RUNS=50).
MC_RUNS ?=
MC_JOBS ?=
.PHONY: mc-bench
BENCH_EXTRA += mc-bench
mc-bench: $(MC_BIN) $(HOST)/bin/topspin-sim | $(DEPS_STAMP)
	@$(PY) tools/mc_bench.py --build $(BUILD) --out $(BUILD)/mc-bench \
		--bench $(BUILD)/bench/parts/mc.json $(if $(MC_RUNS),--runs $(MC_RUNS)) \
		$(if $(MC_JOBS),--jobs $(MC_JOBS))
CLEAN_EXTRA += $(BUILD)/mc-bench

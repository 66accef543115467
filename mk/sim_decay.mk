# SCD1 one-year eddy-current decay (issue 14): one scd1-decay run of 365.25 days (niced, one core,
# ~30 CPU-min), tools/bench_decay1y.py -> build/bench/parts/sim_decay1y.json. A make bench option
# (`make bench SIM_DECAY_1Y=1`, or `make sim-decay-1y` alone), never in make test.
.PHONY: sim-decay-1y
ifeq ($(SIM_DECAY_1Y),1)
BENCH_EXTRA += sim-decay-1y
endif
sim-decay-1y: $(HOST)/bin/topspin-sim
	@$(PY) tools/bench_decay1y.py $(BUILD)

# SCD spin-plane coil, spin-rate autonomy, spin-axis manoeuvres (issue 7, docs/spincoil.md).
# `make bench`: the three SCD scenarios at full length, the switching sample-rate table and the
# QEMU instruction counts -> build/bench/parts/spincoil.json. The scenario tests (shortened) run
# in `make test` through test/py/test_spincoil_*.py.
.PHONY: spincoil-bench
BENCH_EXTRA += spincoil-bench
spincoil-bench: $(HOST)/bin/topspin-sim $(HOST)/bin/topspin-spincoil-sampling \
		$(BUILD)/cortex-m7/spincoil_bench.elf $(BUILD)/cortex-m4f/spincoil_bench.elf | $(DEPS_STAMP)
	@$(PY) tools/spincoil_bench.py $(BUILD)

# SCD spin-plane coil, spin-rate autonomy, spin-axis manoeuvres (issue 7, docs/spincoil.md).
# `make bench`: the three SCD scenarios at full length, the switching sample-rate table and the
# QEMU instruction counts -> build/bench/parts/spincoil.json. The scenario tests (shortened) run
# in `make test` through test/py/test_spincoil_*.py.
.PHONY: spincoil-bench
BENCH_EXTRA += spincoil-bench
spincoil-bench: $(HOST)/bin/topspin-sim $(HOST)/bin/topspin-spincoil-sampling \
		$(BUILD)/cortex-m7/spincoil_bench.elf $(BUILD)/cortex-m4f/spincoil_bench.elf | $(DEPS_STAMP)
	@$(PY) tools/spincoil_bench.py $(BUILD)

# Magnetometer-gyro sweep (issue 19): 78 runs of 6 h (SCD2 spin-up 20-40 rpm at 10 Hz, SCD1 decay
# 119.2 rpm at 2 Hz; noise 20-200 nT; inclinations 25/60/98 deg), two processes ->
# build/bench/parts/spincoil_sweep.json (spincoil.sweep.*) and
# build/bench/spincoil_sweep/err_vs_noise_field.png. About 2.5 CPU-minutes per process.
.PHONY: spincoil-sweep
BENCH_EXTRA += spincoil-sweep
spincoil-sweep: $(HOST)/bin/topspin-sim | $(DEPS_STAMP)
	@$(PY) tools/spincoil_sweep.py $(BUILD) --jobs 2

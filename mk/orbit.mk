# Orbit propagation (issue 5): accuracy and cost benchmark, see docs/orbit.md.
BENCH_EXTRA += bench-orbit
.PHONY: bench-orbit
bench-orbit:
	$(PY) tools/bench_orbit.py $(BUILD)

# ROSAT gyro-degraded attitude (issue 9): standalone closed-loop harness, scenario checks, bench.
ROSAT_SIM := $(HOST)/bin/topspin-rosat-sim
ROSAT_CXXFLAGS := -std=c++17 -O2 -g -Wall -Wextra -Wpedantic -Wshadow -Werror -Iinclude \
	-isystem /usr/include/eigen3 -DTOPSPIN_ROSAT_STANDALONE -MMD -MP

$(HOST)/obj/rosat/rosat_sim.o: sim/models/rosat_sim.cpp | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(CXX) $(ROSAT_CXXFLAGS) -c $< -o $@
$(ROSAT_SIM): $(HOST)/obj/rosat/rosat_sim.o $(LIB)
	@mkdir -p $(@D)
	$(CXX) $^ -lm -o $@

.PHONY: rosat-scenario rosat-bench
ALL_EXTRA += $(ROSAT_SIM)
TEST_EXTRA += rosat-scenario
rosat-scenario: $(ROSAT_SIM)
	@$(PY) tools/rosat_check.py --build $(BUILD) --short

BENCH_EXTRA += rosat-bench
rosat-bench: $(ROSAT_SIM) $(BUILD)/cortex-m7/bench_rosat.elf
	@$(PY) tools/rosat_check.py --build $(BUILD) --bench

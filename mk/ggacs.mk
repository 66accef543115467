# ggacs (issue 10): USSP device laws and closed loop (C++17 + Eigen), device-law tests,
# nominal scenario in `make test`, Monte Carlo in `make bench`.
GG_CXX := $(CXX)
GG_CXXFLAGS := -std=c++17 -O2 -g -Wall -Wextra -Wpedantic -Wshadow -Werror -ffp-contract=off \
	-I/usr/include/eigen3 -Isim/models -Iinclude
GG_OBJ := $(HOST)/ggacs
# ussp_model.cpp is the topspin-sim adapter (needs sim/core.hpp): built by mk/sim.mk only
GG_MODEL_SRC := $(filter-out sim/models/ussp_model.cpp,$(sort $(wildcard sim/models/ussp*.cpp)))
GG_MODEL_OBJ := $(patsubst %.cpp,$(GG_OBJ)/%.o,$(GG_MODEL_SRC))
# own folder: test/sim/*.cpp (one level) is the simulator's single test binary (mk/sim.mk)
GG_TEST_SRC := $(sort $(wildcard test/sim/ussp/test_ussp*.cpp))
GG_TESTS := $(patsubst test/sim/ussp/%.cpp,$(HOST)/test-sim/%,$(GG_TEST_SRC))
GG_BIN := $(HOST)/bin/topspin-ussp

$(GG_OBJ)/%.o: %.cpp | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(GG_CXX) $(GG_CXXFLAGS) -MMD -MP -c $< -o $@
$(GG_BIN): $(GG_OBJ)/tools/ussp/topspin-ussp.o $(GG_MODEL_OBJ) $(LIB)
	@mkdir -p $(@D)
	$(GG_CXX) $^ -linih -lm -o $@
$(HOST)/test-sim/%: $(GG_OBJ)/test/sim/ussp/%.o $(GG_MODEL_OBJ) $(LIB)
	@mkdir -p $(@D)
	$(GG_CXX) $^ -linih -lm -o $@

.PHONY: ggacs-sim-tests ggacs-nominal ggacs-bench
ALL_EXTRA += $(GG_BIN) $(GG_TESTS)
TEST_EXTRA += ggacs-sim-tests ggacs-nominal
BENCH_EXTRA += ggacs-bench

# Device-law and closed-loop tests, each printing "NAME: N passed, N failed".
# One summary line for all of them (tools/run_tests.py counts the last "N passed, N failed").
ggacs-sim-tests: $(GG_TESTS)
	@p=0; f=0; for t in $(GG_TESTS); do out=$$($$t); rc=$$?; echo "$$out"; \
	  c=$$(echo "$$out" | tail -1 | sed -n -E 's/^[a-z_]+: ([0-9]+) passed, ([0-9]+) failed$$/\1 \2/p'); \
	  set -- $${c:-0 1}; p=$$((p + $$1)); f=$$((f + $$2)); \
	  if [ $$rc -ne 0 ] && [ $$2 -eq 0 ]; then f=$$((f + 1)); fi; done; \
	  echo "ggacs-sim-tests: $$p passed, $$f failed"; [ $$f -eq 0 ]

# The nominal scenario, shortened: separation to GG capture with one seed (bounded in time).
ggacs-nominal: $(GG_BIN) $(HOST)/bin/topspin-sim | $(DEPS_STAMP)
	@$(PY) tools/mc_ussp.py check-nominal --bin $(GG_BIN) --sim-bin $(HOST)/bin/topspin-sim \
		--out $(BUILD)/ggacs-nominal

# Monte Carlo over 100 separations (all local cores) -> build/bench/parts/ggacs.json
# (about 10 CPU-minutes; GGACS_MC_RUNS=20 for a quicker look)
GGACS_MC_RUNS ?= 100
ggacs-bench: $(GG_BIN) $(foreach c,$(CORES),$(BUILD)/$(c)/ggacs.elf) | $(DEPS_STAMP)
	@$(PY) tools/mc_ussp.py run --bin $(GG_BIN) --runs $(GGACS_MC_RUNS) --seed 10 \
		--out $(BUILD)/ggacs-mc --bench $(BUILD)/bench/parts/ggacs.json --target-build $(BUILD)
	@$(PY) tools/plot_ussp.py --mc $(BUILD)/ggacs-mc

CLEAN_EXTRA += $(GG_OBJ) $(HOST)/test-sim $(BUILD)/ggacs-nominal $(BUILD)/ggacs-mc
-include $(shell find $(GG_OBJ) -name '*.d' 2>/dev/null)

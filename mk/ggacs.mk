# ggacs (issue 10): USSP device laws and closed loop, nominal scenario in `make test`, Monte Carlo
# in `make bench`. The device-law tests are cases of the one simulator test runner (mk/sim.mk,
# test/sim/ussp/); every C++ object comes from mk/sim.mk's rules (one flag set, compiled once).
GG_BIN := $(HOST)/bin/topspin-ussp
GG_MODEL_OBJ := $(patsubst %.cpp,$(HOST)/obj/%.o,$(filter-out sim/models/ussp_model.cpp,\
	$(sort $(wildcard sim/models/ussp*.cpp))))

$(HOST)/obj/tools/ussp/%.o: tools/ussp/%.cpp | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(CXX) $(SIM_CXXFLAGS) -Isim/models -c $< -o $@
$(GG_BIN): $(HOST)/obj/tools/ussp/topspin-ussp.o $(GG_MODEL_OBJ) $(LIB)
	@mkdir -p $(@D)
	$(CXX) $^ -linih -lm -o $@

.PHONY: ggacs-nominal ggacs-bench
ALL_EXTRA += $(GG_BIN)
TEST_EXTRA += ggacs-nominal
BENCH_EXTRA += ggacs-bench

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

CLEAN_EXTRA += $(BUILD)/ggacs-nominal $(BUILD)/ggacs-mc

# USSP on the one plant: the paper comparison on topspin-sim (ussp_paper_sim.ini) and the cost
# of a campaign run on topspin-sim against the fast loop -> build/bench/parts/ggacs_sim.json
.PHONY: ggacs-sim-bench
BENCH_EXTRA += ggacs-sim-bench
ggacs-sim-bench: $(GG_BIN) $(HOST)/bin/topspin-sim | $(DEPS_STAMP)
	@$(PY) tools/ussp_cost.py --build $(BUILD) --bench $(BUILD)/bench/parts/ggacs_sim.json

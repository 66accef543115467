# Simulator and harness (issue 3): C++17 + Eigen, links the flight library with extern "C".
# The one C++ flag set of the project (every C++ object is compiled by the rules below, once):
# -ffp-contract=off as for the flight code, so no fused multiply-add changes the rounding.
# -O3 (issue 14): inlines the Eigen 3x3 products of the attitude right-hand side; no -ffast-math,
# no -march: the results are bit-identical to -O2 (LEO spinner truth/sensors/fsw.csv, tm.bin).
SIM_CXXFLAGS := -std=c++17 -O3 -g -Wall -Wextra -Wpedantic -Wshadow -Werror -ffp-contract=off \
	-Iinclude -I$(BUILD)/gen -Isim -isystem /usr/include/eigen3 -MMD -MP
# libccd is referenced weakly by sim/builtin/shadow.cpp (one object for this build and the static
# VM build, mk/bus.mk): --no-as-needed keeps it linked here.
SIM_LIBS := -linih -Wl,--no-as-needed -lccd -Wl,--as-needed -lm
# core + built-in models + everyone's sim/models/*.cpp (registered by static constructors,
# so they are linked as objects, not from an archive)
SIM_SRC := $(sort $(wildcard sim/*.cpp sim/builtin/*.cpp sim/models/*.cpp))
SIM_OBJ := $(patsubst %.cpp,$(HOST)/obj/%.o,$(SIM_SRC))
SIM_BINS := $(HOST)/bin/topspin-sim $(HOST)/bin/topspin-replay
SIM_TEST := $(HOST)/test/sim_tests
# the one C++ test runner: every test/sim/ case (USSP device laws in test/sim/ussp/ included)
SIM_TEST_OBJ := $(patsubst %.cpp,$(HOST)/obj/%.o,$(sort $(wildcard test/sim/*.cpp test/sim/ussp/*.cpp)))

$(HOST)/obj/sim/%.o: sim/%.cpp | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(CXX) $(SIM_CXXFLAGS) -c $< -o $@
$(HOST)/obj/test/sim/%.o: test/sim/%.cpp | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(CXX) $(SIM_CXXFLAGS) -c $< -o $@
$(HOST)/bin/topspin-sim: $(HOST)/obj/sim/tools/topspin-sim.o $(SIM_OBJ) $(LIB_PORT) $(LIB)
	@mkdir -p $(@D)
	$(CXX) $^ $(SIM_LIBS) -o $@
$(HOST)/bin/topspin-replay: $(HOST)/obj/sim/tools/topspin-replay.o $(SIM_OBJ) $(LIB_PORT) $(LIB)
	@mkdir -p $(@D)
	$(CXX) $^ $(SIM_LIBS) -o $@
$(SIM_TEST): $(SIM_TEST_OBJ) $(SIM_OBJ) $(LIB_PORT) $(LIB)
	@mkdir -p $(@D)
	$(CXX) $^ $(SIM_LIBS) -o $@

.PHONY: sim-tests sim-bench
ALL_EXTRA += $(SIM_BINS) $(SIM_TEST)
TEST_EXTRA += sim-tests
sim-tests: $(SIM_TEST) $(SIM_BINS)
	@$(SIM_TEST)

BENCH_EXTRA += sim-bench
sim-bench: $(SIM_BINS)
	@$(PY) tools/sim_bench.py $(BUILD)

RUN_CMD = $(HOST)/bin/topspin-sim sim/scenarios/leo_spinner.ini --out $(BUILD)/run && $(PY) tools/plot.py $(BUILD)/run

# Sun-sensor shadowing (sim/builtin/shadow.cpp, libccd): the static VM simulator (mk/bus.mk) is
# built without libccd and must refuse a scenario with shadow parts, with a clear message.
.PHONY: sim-shadow-noccd
TEST_EXTRA += sim-shadow-noccd
sim-shadow-noccd: $(BUS_VM)/bin/topspin-sim
	@out=$$(timeout 60 $(BUS_VM)/bin/topspin-sim sim/scenarios/interball-shadow.ini \
		--out $(BUILD)/shadow-noccd --duration 1 --quiet 2>&1); rc=$$?; \
	if [ $$rc -eq 1 ] && echo "$$out" | grep -q "shadow.parts: this topspin-sim is built without libccd"; \
	then echo "sim-shadow-noccd: 1 passed, 0 failed"; \
	else echo "$$out"; echo "sim-shadow-noccd: 0 passed, 1 failed (exit $$rc)"; exit 1; fi

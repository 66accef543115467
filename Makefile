# Topspin: one entry point for host build, cross builds, tests, run, bench.
# Module folders are discovered by wildcard; a module that needs more adds mk/NAME.mk, which can
# append to ALL_EXTRA, TEST_EXTRA, BENCH_EXTRA, TARGET_EXTRA and define its own rules.
SHELL := /bin/bash
.DEFAULT_GOAL := all
BUILD ?= build
HOST := $(BUILD)/host
ASAN := $(BUILD)/host-asan
VENV := $(BUILD)/venv
PY := $(VENV)/bin/python
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
export TOPSPIN_BUILD := $(abspath $(BUILD))

CC ?= cc
CXX ?= g++
ifeq ($(origin CC),default)
CC := gcc
endif
AR ?= ar
CROSS := arm-none-eabi-
QEMU_ARM := qemu-system-arm

# ---- flight code flags (same warnings for host and targets) ----
WARN := -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror
# -ffp-contract=off: no fused multiply-add, so host and target round identically (target check)
FLIGHT_CFLAGS := -std=c11 $(WARN) -O2 -g -ffp-contract=off -fno-common -Iinclude -I$(BUILD)/gen
HOST_CFLAGS := $(FLIGHT_CFLAGS) -fno-omit-frame-pointer
SAN_FLAGS := -fsanitize=address,undefined -fno-sanitize-recover=all
HEAP_WRAP := -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=free
CUNIT_LIBS := -lcunit

# ---- sources ----
FLIGHT_SRC := $(sort $(shell find src -name '*.c' -not -path 'src/port/*' 2>/dev/null))
PORT_HOST_SRC := $(sort $(wildcard src/port/host/*.c))
PORT_CM_SRC := $(sort $(wildcard src/port/cortex-m/*.c))
TEST_COMMON_SRC := $(sort $(wildcard test/common/*.c))
UNIT_TEST_SRC := $(sort $(wildcard test/unit/test_*.c))
CLI_SRC := $(sort $(wildcard tools/cli/topspin-*.c))
TARGET_TEST_SRC := $(sort $(wildcard test/target/*.c))
PY_TESTS := $(sort $(wildcard test/py/test_*.py))

obj = $(patsubst %.c,$(1)/obj/%.o,$(2))
FLIGHT_OBJ := $(call obj,$(HOST),$(FLIGHT_SRC))
FLIGHT_OBJ_ASAN := $(call obj,$(ASAN),$(FLIGHT_SRC))
PORT_HOST_OBJ := $(call obj,$(HOST),$(PORT_HOST_SRC))
TEST_COMMON_OBJ := $(call obj,$(HOST),$(TEST_COMMON_SRC))
TEST_COMMON_OBJ_ASAN := $(call obj,$(ASAN),$(TEST_COMMON_SRC))
UNIT_TESTS := $(patsubst test/unit/%.c,$(HOST)/test/%,$(UNIT_TEST_SRC))
UNIT_TESTS_ASAN := $(patsubst test/unit/%.c,$(ASAN)/test/%,$(UNIT_TEST_SRC))
CLIS := $(patsubst tools/cli/%.c,$(HOST)/bin/%,$(CLI_SRC))
LIB := $(HOST)/libtopspin.a
LIB_ASAN := $(ASAN)/libtopspin.a
LIB_PORT := $(HOST)/libtopspin_port.a

# ---- cross targets ----
CORES := cortex-m7 cortex-m4f
ARCH_cortex-m7 := -mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard
ARCH_cortex-m4f := -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard
MACHINE_cortex-m7 := mps2-an500
MACHINE_cortex-m4f := mps2-an386
TGT_CFLAGS = $(FLIGHT_CFLAGS) -ffunction-sections -fdata-sections -fstack-usage \
	-fcallgraph-info=su $(ARCH_$(1))
TGT_LDFLAGS = $(ARCH_$(1)) -nostartfiles --specs=nano.specs --specs=nosys.specs \
	-Tsrc/port/cortex-m/mps2.ld -Wl,--gc-sections -Wl,-Map=$(BUILD)/$(1)/$(2).map $(HEAP_WRAP)

ALL_EXTRA :=
TEST_EXTRA :=
BENCH_EXTRA :=
TARGET_EXTRA :=
CLEAN_EXTRA :=
-include $(sort $(wildcard mk/*.mk))

.PHONY: all deps test run target size bench clean lint format unit-tests unit-tests-asan \
	target-check py-tests FORCE
.SECONDARY:

all: $(LIB) $(LIB_PORT) $(UNIT_TESTS) $(CLIS) $(ALL_EXTRA)

# ---- dependencies ----
DEPS_STAMP := $(BUILD)/.deps.stamp
$(DEPS_STAMP): tools/deps.sh tools/requirements.txt $(wildcard mk/*.apt)
	@bash tools/deps.sh
	@touch $@
deps:
	@bash tools/deps.sh
	@mkdir -p $(BUILD) && touch $(DEPS_STAMP)

# ---- host build ----
# Tests and tools may convert implicitly (test vectors, CLI parsing); flight code may not.
$(HOST)/obj/test/% $(ASAN)/obj/test/% $(HOST)/obj/tools/%: EXTRA_CFLAGS := -Itest/common -Wno-conversion
$(HOST)/obj/%.o: %.c | $(DEPS_STAMP)
	@mkdir -p $(@D)
	@echo "CC $<"
	@$(CC) $(HOST_CFLAGS) $(EXTRA_CFLAGS) -MMD -MP -c $< -o $@
$(ASAN)/obj/%.o: %.c | $(DEPS_STAMP)
	@mkdir -p $(@D)
	@echo "CC-ASAN $<"
	@$(CC) $(HOST_CFLAGS) $(EXTRA_CFLAGS) $(SAN_FLAGS) -MMD -MP -c $< -o $@
$(LIB): $(FLIGHT_OBJ)
	@mkdir -p $(@D)
	rm -f $@ && $(AR) rcs $@ $^
$(LIB_ASAN): $(FLIGHT_OBJ_ASAN)
	@mkdir -p $(@D)
	rm -f $@ && $(AR) rcs $@ $^
$(LIB_PORT): $(PORT_HOST_OBJ) $(if $(PORT_HOST_OBJ),,FORCE)
	@mkdir -p $(@D)
	rm -f $@ && $(AR) rcs $@ $(PORT_HOST_OBJ)

# Flight unit tests: heap calls are wrapped to abort (test/common/heap_guard.c).
$(HOST)/test/%: $(HOST)/obj/test/unit/%.o $(TEST_COMMON_OBJ) $(LIB)
	@mkdir -p $(@D)
	$(CC) $(HOST_CFLAGS) $^ $(HEAP_WRAP) $(CUNIT_LIBS) -lm -o $@
$(ASAN)/test/%: $(ASAN)/obj/test/unit/%.o $(TEST_COMMON_OBJ_ASAN) $(LIB_ASAN)
	@mkdir -p $(@D)
	$(CC) $(HOST_CFLAGS) $(SAN_FLAGS) $^ $(HEAP_WRAP) $(CUNIT_LIBS) -lm -o $@
$(HOST)/bin/%: $(HOST)/obj/tools/cli/%.o $(LIB_PORT) $(LIB)
	@mkdir -p $(@D)
	$(CC) $(HOST_CFLAGS) $^ -lm -o $@

-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)

# ---- cross build ----
define CORE_RULES
$(BUILD)/$(1)/obj/%.o: %.c | $(DEPS_STAMP)
	@mkdir -p $$(@D)
	@echo "CC-$(1) $$<"
	@$(CROSS)gcc $$(call TGT_CFLAGS,$(1)) $$(EXTRA_CFLAGS) -MMD -MP -c $$< -o $$@
$(BUILD)/$(1)/libtopspin.a: $(call obj,$(BUILD)/$(1),$(FLIGHT_SRC))
	rm -f $$@ && $(CROSS)ar rcs $$@ $$^
$(BUILD)/$(1)/%.elf: $(BUILD)/$(1)/obj/test/target/%.o $(call obj,$(BUILD)/$(1),$(PORT_CM_SRC)) $(BUILD)/$(1)/libtopspin.a src/port/cortex-m/mps2.ld
	$(CROSS)gcc $$(filter %.o %.a,$$^) $$(call TGT_LDFLAGS,$(1),$$*) -lm -o $$@
endef
$(foreach c,$(CORES),$(eval $(call CORE_RULES,$(c))))
TARGET_IMAGES := $(foreach c,$(CORES),$(patsubst test/target/%.c,$(BUILD)/$(c)/%.elf,$(TARGET_TEST_SRC)))

target: $(TARGET_IMAGES) $(TARGET_EXTRA)

size: target
	@$(PY) tools/size_report.py $(BUILD) $(CORES)

# ---- checks ----
LINT_SRC := $(FLIGHT_SRC) $(PORT_HOST_SRC) $(PORT_CM_SRC)
FORMAT_SRC := $(LINT_SRC) $(shell find include test tools -name '*.[ch]' 2>/dev/null)
lint: $(LIB) | $(DEPS_STAMP)
	@echo "lint: module rules (layers, header = folder = suite, ts_<module>_ prefixes)"
	@python3 tools/lint_modules.py $(LIB)
	@echo "lint: cppcheck on $(words $(LINT_SRC)) files"
	@cppcheck --quiet --error-exitcode=1 --std=c11 --enable=warning,style,performance,portability \
		--inline-suppr --suppressions-list=tools/cppcheck.supp -Iinclude -I$(BUILD)/gen $(LINT_SRC)
	@echo "lint: clang-tidy"
	@clang-tidy --quiet $(FLIGHT_SRC) -- -std=c11 -Iinclude -I$(BUILD)/gen 2>&1 | \
		grep -v -E '^[0-9]+ warnings? generated|^Suppressed|^Use -header-filter' | tee $(BUILD)/clang-tidy.log; \
		test ! -s $(BUILD)/clang-tidy.log
	@echo "lint: clang-format"
	@clang-format --dry-run -Werror $(FORMAT_SRC)
	@echo "lint: OK"
format:
	clang-format -i $(FORMAT_SRC)

unit-tests: $(UNIT_TESTS)
unit-tests-asan: $(UNIT_TESTS_ASAN)

RUN_TESTS := $(PY) tools/run_tests.py
test: $(DEPS_STAMP)
	@$(MAKE) --no-print-directory -j$(JOBS) all unit-tests-asan target
	@$(MAKE) --no-print-directory lint
	@$(RUN_TESTS) \
		$(foreach t,$(UNIT_TESTS),"$(t)") \
		$(foreach t,$(UNIT_TESTS_ASAN),"$(t)") \
		"$(PY) tools/target_check.py $(BUILD) $(CORES)" \
		$(if $(PY_TESTS),"$(PY) -m pytest -q -p no:cacheprovider $(PY_TESTS)") \
		$(foreach t,$(TEST_EXTRA),"$(MAKE) --no-print-directory $(t)")

run: $(DEPS_STAMP)
	@$(MAKE) --no-print-directory -j$(JOBS) all
	$(RUN_CMD)
RUN_CMD ?= $(HOST)/bin/topspin-demo --frames 600

bench: $(DEPS_STAMP)
	@$(MAKE) --no-print-directory -j$(JOBS) all target
	@rm -rf $(BUILD)/bench/parts && mkdir -p $(BUILD)/bench/parts
	@$(PY) tools/size_report.py $(BUILD) $(CORES)
	@$(PY) tools/bench_exec.py $(BUILD) $(CORES)
	@$(foreach t,$(BENCH_EXTRA),$(MAKE) --no-print-directory $(t) &&) true
	@$(PY) tools/bench_merge.py $(BUILD)/bench

clean:
	rm -rf $(HOST) $(ASAN) $(foreach c,$(CORES),$(BUILD)/$(c)) $(BUILD)/bench $(BUILD)/gen $(CLEAN_EXTRA)

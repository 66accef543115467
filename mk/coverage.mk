# Line and branch coverage of src/ from the unit suites (issue 15): make coverage.
# The unit suites and the flight code are compiled with --coverage (-O0) into build/coverage/,
# run there, and gcovr (pinned in tools/requirements.txt) writes build/coverage/index.html and
# prints the line / branch percentages of src/ (platform code src/port/ excluded: only its host
# CAN transport has a unit suite). gcov's exit-time writer calls malloc, so the coverage build
# links WITHOUT the heap wrap (test/common/heap_guard.c); the normal and ASan builds keep it.
COV := $(BUILD)/coverage
COV_CFLAGS := $(subst -O2,-O0,$(HOST_CFLAGS)) --coverage
COV_TESTS := $(patsubst test/unit/%.c,$(COV)/test/%,$(UNIT_TEST_SRC))
COV_LIB := $(COV)/libtopspin.a

$(COV)/obj/%.o: %.c | $(DEPS_STAMP)
	@mkdir -p $(@D)
	@echo "CC-COV $<"
	@$(CC) $(COV_CFLAGS) $(EXTRA_CFLAGS) -MMD -MP -c $< -o $@
$(COV)/obj/test/%: EXTRA_CFLAGS := -Itest/common -Wno-conversion
$(COV_LIB): $(call obj,$(COV),$(FLIGHT_SRC))
	@rm -f $@ && $(AR) rcs $@ $^
$(COV)/test/%: $(COV)/obj/test/unit/%.o $(call obj,$(COV),$(TEST_COMMON_SRC)) $(COV_LIB)
	@mkdir -p $(@D)
	@$(CC) $(COV_CFLAGS) $^ $(CUNIT_LIBS) -lm -o $@
# the SocketCAN transport suite links the host transport with its system calls wrapped
$(COV)/test/test_can_host: $(COV)/obj/test/unit/test_can_host.o \
		$(call obj,$(COV),$(TEST_COMMON_SRC)) $(COV)/obj/src/port/host/can_host.o \
		$(COV)/obj/src/port/host/can_link.o $(COV)/obj/src/port/host/can_log.o $(COV_LIB)
	@mkdir -p $(@D)
	@$(CC) $(COV_CFLAGS) $^ $(CAN_HOST_WRAP) $(CUNIT_LIBS) -lm -o $@

GCOVR := $(VENV)/bin/gcovr
GCOVR_FLAGS := --root . --filter 'src/' --exclude 'src/port/' --exclude-unreachable-branches \
	--object-directory $(COV)/obj

.PHONY: coverage
coverage: | $(DEPS_STAMP)
	@find $(COV) -name '*.gcda' -delete 2>/dev/null || true
	@$(MAKE) --no-print-directory -j$(JOBS) $(COV_TESTS) >/dev/null
	@fails=0; for t in $(COV_TESTS); do $$t > $$t.log 2>&1 || { echo "coverage: $$t failed"; fails=1; }; done; \
		test $$fails -eq 0
	@$(GCOVR) $(GCOVR_FLAGS) --html-details $(COV)/index.html --json-summary $(COV)/summary.json \
		--txt $(COV)/coverage.txt >/dev/null
	@$(PY) -c 'import json,sys; s=json.load(open(sys.argv[1])); \
		print("coverage: src/ (without src/port/) from the unit suites: line %.1f %% (%d/%d), branch %.1f %% (%d/%d)" % \
		(s["line_percent"], s["line_covered"], s["line_total"], s["branch_percent"], s["branch_covered"], s["branch_total"]))' \
		$(COV)/summary.json
	@echo "coverage: report $(COV)/index.html"
CLEAN_EXTRA += $(COV)

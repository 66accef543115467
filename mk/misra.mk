# MISRA C:2012 (issue 15, docs/misra.md) with cppcheck's misra addon on the flight code src/.
#   make misra           analyse every file (cached by content in build/misra/cache), print the
#                        counts by rule and category (Mandatory / Required / Advisory, from
#                        tools/misra_rules.csv), write build/misra/summary.json, list NEW findings
#   make lint            (via misra-gate) fails on any NEW Mandatory/Required finding: more of a
#                        rule in a file than tools/misra_baseline.txt accepts; files unchanged
#                        since the baseline (same SHA-1) are not re-analysed
#   make misra-baseline  rewrite the baseline from today's findings (after a fix or a deviation
#                        recorded in docs/misra.md; after a merge that renamed files)
MISRA := $(BUILD)/misra
MISRA_SRC := $(sort $(shell find src -name '*.c' 2>/dev/null))
MISRA_CHECK = $(PY) tools/misra_check.py --run --cache $(MISRA)/cache --jobs $(JOBS) $(MISRA_SRC)

.PHONY: misra misra-gate misra-baseline
misra: | $(DEPS_STAMP)
	@mkdir -p $(MISRA)
	@$(MISRA_CHECK) --summary $(MISRA)/summary.json
misra-gate: | $(DEPS_STAMP)
	@mkdir -p $(MISRA)
	@echo "lint: MISRA C:2012 gate (no new Mandatory/Required findings)"
	@$(MISRA_CHECK) --gate --quiet
misra-baseline: | $(DEPS_STAMP)
	@mkdir -p $(MISRA)
	@$(MISRA_CHECK) --write-baseline --quiet
lint: misra-gate
CLEAN_EXTRA += $(MISRA)

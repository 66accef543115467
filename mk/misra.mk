# MISRA C:2012 (issue 15, docs/misra.md) with cppcheck's misra addon on the flight code src/.
#   make misra           analyse every file (cached by path and content in build/misra/cache),
#                        print the counts by rule, category (Mandatory / Required / Advisory, from
#                        tools/misra_rules.csv) and deviation (tools/misra_deviations.csv), write
#                        build/misra/summary.json, name deviation rows that cover nothing
#   make lint            (via misra-gate) fails on any Mandatory/Required finding that no
#                        deviation covers (tools/misra_baseline.txt accepts none); files
#                        unchanged since the baseline (same SHA-1) are not re-analysed
#   make misra-baseline  rewrite the baseline (file SHA-1s, Advisory counts) after a fix, a new
#                        deviation row or a merge (run tools/misra_fix.sh first)
MISRA := $(BUILD)/misra
MISRA_SRC := $(sort $(shell find src -name '*.c' 2>/dev/null))
MISRA_CHECK = $(PY) tools/misra_check.py --run --cache $(MISRA)/cache --jobs $(JOBS) $(MISRA_SRC)

.PHONY: misra misra-gate misra-baseline
misra: | $(DEPS_STAMP)
	@mkdir -p $(MISRA)
	@$(MISRA_CHECK) --summary $(MISRA)/summary.json
misra-gate: | $(DEPS_STAMP)
	@mkdir -p $(MISRA)
	@echo "lint: MISRA C:2012 gate (no Mandatory/Required finding outside tools/misra_deviations.csv)"
	@$(MISRA_CHECK) --gate --quiet
misra-baseline: | $(DEPS_STAMP)
	@mkdir -p $(MISRA)
	@$(MISRA_CHECK) --write-baseline --quiet
lint: misra-gate
CLEAN_EXTRA += $(MISRA)

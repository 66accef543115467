#!/usr/bin/env bash
# Mechanical MISRA C:2012 fixes of the flight code src/ (docs/misra.md), re-runnable and idempotent:
# a second run changes nothing. Run it after a merge that brought new code into src/:
#   tools/misra_fix.sh            every src/ file (or: tools/misra_fix.sh FILE.c ...)
#   make misra                    what is left
# Rule 15.6: every if/else/for/while/do body a compound statement, written by clang-tidy's
#   readability-braces-around-statements --fix (clang-format 14 has no InsertBraces), then the
#   project's clang-format style on the touched files (make format).
# Rule 17.7: the value of memset/memcpy/memmove/strcpy (their first argument, no status) and of
#   the codec writers ts_put_u16/u32/i64/f64/f32 (the byte count of their type: 2, 4, 8, 8, 4)
#   is discarded explicitly: a call that begins a statement line gets a (void) cast (perl).
# Rule 10.4: an integer constant beside an unsigned or floating operand gets a u suffix or a
#   .0 / .0f (tools/misra_fix_types.py, from cppcheck's dump and the misra addon's own essential
#   type functions: only unsuffixed literals written in src/, nothing else).
# Rule 14.4: if/while conditions that are a pointer or an integer compared with NULL / 0u / 0;
# Rule 15.7: an if ... else if chain without a final else gets an empty one with a comment
#   (same tool).
# The edits do not change the generated code: tools/misra_objcmp.sh snap before and after, then
# tools/misra_objcmp.sh diff (host objects, Cortex-M7 objects and PIL images compared).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
if [ $# -gt 0 ]; then files=("$@"); else mapfile -t files < <(find src -name '*.c' | sort); fi
[ -f "$BUILD/gen/igrf_table.h" ] || make --no-print-directory "$BUILD/gen/igrf_table.h" >/dev/null
# header-filter: the src/ headers and .inc files included by these sources are fixed too (once:
# clang-tidy merges the identical fixes from several translation units). src/port/cortex-m is
# parsed for the target (its register asm names do not exist on the host).
host=(); cm=()
for f in "${files[@]}"; do case $f in src/port/cortex-m/*) cm+=("$f") ;; *) host+=("$f") ;; esac; done
TIDY=(clang-tidy --quiet -checks='-*,readability-braces-around-statements' --fix -header-filter='^src/')
CFL=(-std=c11 -Iinclude -I"$BUILD/gen")
CMFL=(--target=arm-none-eabi -mcpu=cortex-m7 -mthumb -mfloat-abi=hard -isystem /usr/lib/arm-none-eabi/include)
run() { "$@" >/dev/null 2>"$BUILD/misra_fix.log" || { cat "$BUILD/misra_fix.log" >&2; echo "misra_fix: clang-tidy failed" >&2; exit 1; }; }
[ ${#host[@]} -eq 0 ] || run "${TIDY[@]}" "${host[@]}" -- "${CFL[@]}"
[ ${#cm[@]} -eq 0 ] || run "${TIDY[@]}" "${cm[@]}" -- "${CFL[@]}" "${CMFL[@]}"
mapfile -t fmt < <(find src -name '*.[ch]' | sort)
mapfile -t all < <(find src -name '*.[ch]' -o -name '*.inc' | sort)
mapfile -t v < <(grep -lE '^\s*(memset|memcpy|memmove|strcpy|ts_put_(u16|u32|i64|f64|f32))\s*\(' "${all[@]}" || true)
[ ${#v[@]} -eq 0 ] || perl -pi -e 's/^(\s*)(memset|memcpy|memmove|strcpy|ts_put_(u16|u32|i64|f64|f32))\s*\(/$1(void)$2(/' "${v[@]}"
python3 tools/misra_fix_types.py --build "$BUILD" "${files[@]}"
clang-format -i "${fmt[@]}"
echo "misra_fix: ${#files[@]} files: braces (15.6), (void) string.h calls (17.7), literal categories (10.4), explicit conditions (14.4), final else (15.7), clang-format done"

#!/usr/bin/env bash
# Proof that a MISRA edit of src/ does not change the generated code (docs/misra.md).
#   tools/misra_objcmp.sh snap DIR     build the host flight objects, the Cortex-M7 flight objects
#                                      and the PIL images (build/cortex-m7/pil-*.elf), then write
#                                      into DIR one SHA-1 per file of its code and data (debug
#                                      sections stripped: line numbers may move) and objdump -d
#   tools/misra_objcmp.sh diff A B     compare two snapshots: exit 0 when every object and image is
#                                      identical, else name the files and show the objdump diff
set -euo pipefail
BUILD=${BUILD:-build}
CROSS=arm-none-eabi-
case "${1:-}" in
snap)
    out=$2
    mkdir -p "$out"
    mapfile -t srcs < <(find src -name '*.c' -not -path 'src/port/*' | sort)
    mapfile -t cm < <(find src/port/cortex-m -name '*.c' | sort)
    hostobj=(); tgtobj=()
    for s in "${srcs[@]}"; do hostobj+=("$BUILD/host/obj/${s%.c}.o"); tgtobj+=("$BUILD/cortex-m7/obj/${s%.c}.o"); done
    for s in "${cm[@]}"; do tgtobj+=("$BUILD/cortex-m7/obj/${s%.c}.o"); done
    elfs=$(grep -E '^PIL_APPS :=' mk/pil.mk | sed 's/.*:= *//')
    imgs=(); for a in $elfs; do imgs+=("$BUILD/cortex-m7/pil-$a.elf"); done
    make --no-print-directory -j"${JOBS:-2}" "${hostobj[@]}" "${tgtobj[@]}" "${imgs[@]}" >/dev/null
    : >"$out/sha1.txt"
    tmp=$(mktemp)
    for f in "${hostobj[@]}"; do
        objcopy --strip-debug "$f" "$tmp"
        echo "$(sha1sum <"$tmp" | cut -c1-40) $f" >>"$out/sha1.txt"
        objdump -drw "$f" | tail -n +3 >"$out/$(echo "$f" | tr / _).dis"
    done
    for f in "${tgtobj[@]}" "${imgs[@]}"; do
        ${CROSS}objcopy --strip-debug "$f" "$tmp"
        echo "$(sha1sum <"$tmp" | cut -c1-40) $f" >>"$out/sha1.txt"
        ${CROSS}objdump -drw "$f" | tail -n +3 >"$out/$(echo "$f" | tr / _).dis"
    done
    rm -f "$tmp"
    echo "misra_objcmp: $(wc -l <"$out/sha1.txt") objects and images in $out/sha1.txt"
    ;;
diff)
    a=$1; a=$2; b=$3
    if cmp -s "$a/sha1.txt" "$b/sha1.txt"; then
        echo "misra_objcmp: identical: $(wc -l <"$a/sha1.txt") objects and images (debug sections stripped)"
        exit 0
    fi
    diff "$a/sha1.txt" "$b/sha1.txt" | grep '^[<>]' | awk '{print $3}' | sort -u | while read -r f; do
        echo "misra_objcmp: DIFFERS: $f"
        d=$(echo "$f" | tr / _).dis
        diff "$a/$d" "$b/$d" | head -20 || true
    done
    exit 1
    ;;
*)
    sed -n 2,8p "$0"; exit 2 ;;
esac

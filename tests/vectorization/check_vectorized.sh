#!/usr/bin/env bash
# The shading core's light loops must stay vectorized: a change that GCC can no longer
# if-convert (a clamp, a select between computed values) silently halves the shaded
# render's speed (docs/performance.md). Checks, in the engine's object files, that the
# AVX-512 and AVX2 clones of every addLight (engine/shading/phong_lanes.cpp) work on
# zmm and ymm registers. Usage: check_vectorized.sh OBJECT...  (the engine's objects)
set -u
object=""
for argument in "$@"; do  # CMake may pass the list as one ;-separated argument
    IFS=';' read -ra candidates <<< "$argument"
    for candidate in "${candidates[@]}"; do
        case "$candidate" in *phong_lanes.cpp.o) object="$candidate" ;; esac
    done
done
if [ -z "$object" ]; then
    echo "check_vectorized: phong_lanes.cpp.o is not among the objects given" >&2
    exit 1
fi
listing=$(objdump -d --no-show-raw-insn -C "$object") || exit 1
failures=0
for pair in avx512f:zmm avx2:ymm; do
    clone=${pair%%:*} register=${pair##*:}
    # Per function: how many of its instructions name a register of that width.
    counts=$(printf '%s\n' "$listing" | awk -v reg="$register" '
        /^[0-9a-f]+ <.*>:$/ { name = $0; next }
        $0 ~ reg { count[name]++ }
        END { for (n in count) print count[n] "\t" n }')
    functions=$(printf '%s\n' "$listing" |
                grep -E "^[0-9a-f]+ <.*addLight<.*\\[clone \\.$clone\\]>:\$" || true)
    if [ -z "$functions" ]; then
        echo "check_vectorized: no $clone clone of addLight in $object" >&2
        exit 1
    fi
    while IFS= read -r function; do
        n=$(printf '%s\n' "$counts" | awk -F'\t' -v name="$function" '$2 == name { print $1 }')
        n=${n:-0}
        short=$(printf '%s' "$function" | sed 's/illum::(anonymous namespace):://g' |
                grep -o 'addLight<[^(]*')
        if [ "$n" -lt 64 ]; then
            echo "NOT vectorized: $short [$clone]: $n $register instructions"
            failures=$((failures + 1))
        else
            echo "vectorized: $short [$clone]: $n $register instructions"
        fi
    done <<< "$functions"
done
exit $((failures > 0))

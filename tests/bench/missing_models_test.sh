#!/usr/bin/env bash
# Each benchmark, pointed at a folder without the models: exit non-zero at once with one
# line that names the missing file and --models.
# Usage: missing_models_test.sh WORK_DIR BENCHMARK...
set -u
work=$1; shift
rm -rf "$work" && mkdir -p "$work/empty"
failures=0 passes=0
check() {  # check NAME CONDITION...
    local name=$1; shift
    if "$@"; then passes=$((passes + 1)); else echo "FAILED: $name"; failures=$((failures + 1)); fi
}
for benchmark in "$@"; do
    name=$(basename "$benchmark")
    for extra in "" "--memory"; do
        [ -n "$extra" ] && [ "$name" != illum_bench ] && continue
        "$benchmark" --models "$work/empty" $extra > "$work/$name.out" 2> "$work/$name.err"
        status=$?
        check "$name $extra exits non-zero" test "$status" -ne 0
        check "$name $extra prints one line" test "$(wc -l < "$work/$name.err")" -eq 1
        check "$name $extra names the missing file" grep -q "$work/empty/.* not found" "$work/$name.err"
        check "$name $extra names --models" grep -q -- "--models" "$work/$name.err"
        check "$name $extra runs nothing" test ! -s "$work/$name.out"
    done
done
echo "missing models: $passes passed, $failures failed"
test "$failures" -eq 0

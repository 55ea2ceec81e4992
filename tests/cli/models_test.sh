#!/usr/bin/env bash
# The quick look of every model in the project's shared folder (../shared/models beside the
# clone, or MODELS_DIR): each OBJ and .obj.gz (and glTF, when there are any) renders at
# 160x120 with exit 0, finite pixels and the model, not the background, at the centre.
# Exits 77 (skipped) when the folder is absent.
# Usage: models_test.sh ILLUM SOURCE_DIR WORK_DIR [MODELS_DIR]
set -u
illum=$1 source=$2 work=$3 models=${4:-$source/../shared/models}
if [ ! -d "$models" ]; then
    echo "models: no $models; skipped"
    exit 77
fi
rm -rf "$work" && mkdir -p "$work"
failures=0 passes=0
check() {  # check NAME CONDITION...
    local name=$1; shift
    if "$@"; then passes=$((passes + 1)); else echo "FAILED: $name"; failures=$((failures + 1)); fi
}
patch_sum() { oiiotool "$1" --cut "$2" --printstats 2> /dev/null | awk '/Stats Avg:/ {print $3 + $4 + $5}'; }
list=$(cd "$models" && find . \( -iname '*.obj' -o -iname '*.obj.gz' -o -iname '*.gltf' -o -iname '*.glb' \) | sort)
check "models found" test -n "$list"
for model in $list; do
    name=$(echo "${model#./}" | tr '/.' '__')
    start=$(date +%s%N)
    "$illum" render "$models/$model" -o "$work/$name.exr" --width 160 --height 120 2> "$work/$name.log"
    status=$?
    printf '%-55s %6d ms\n' "$model" $(( ($(date +%s%N) - start) / 1000000 ))
    check "$model exits 0" test $status -eq 0
    check "$model: no non-finite pixels" sh -c "! grep -q non-finite '$work/$name.log'"
    if command -v oiiotool > /dev/null && [ $status -eq 0 ]; then
        stats=$(oiiotool "$work/$name.exr" --printstats)
        check "$model: finite floats" sh -c "echo '$stats' | grep -q 'NanCount: 0 0 0' && echo '$stats' | grep -q 'InfCount: 0 0 0'"
        centre=$(patch_sum "$work/$name.exr" 4x4+78+58) corner=$(patch_sum "$work/$name.exr" 4x4+0+0)
        check "$model: the model at the centre, not the background" \
            awk -v a="$centre" -v b="$corner" 'BEGIN { d = a - b; exit !(a != "" && (d > 0.01 || d < -0.01)) }'
    fi
done
echo "models: $passes passed, $failures failed"
test "$failures" -eq 0

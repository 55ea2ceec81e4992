#!/usr/bin/env bash
# The vectorized loops must stay vectorized: a change that GCC can no longer if-convert
# (a clamp, a select between computed values) silently halves the shaded render's speed
# (docs/performance.md). Each loop is one body compiled into three variants
# (engine/core/vectorize.h: VectorVariants<&body>::avx512, ::avx2, ::baseline). Checks, in
# the engine's object files, that the avx512 and avx2 variants of the big loops (every
# addLight of engine/shading/phong_lanes.cpp, and addLightSamples, a light with a
# shape's samples shaded over the lanes; the shadow rays, primary rays, shading
# points, recomputed hits and bump maps' lanes) work on zmm and ymm registers (64
# instructions at least; bumpQueryLoop once compiled to scalar code with 4),
# that every other variant in phong_lanes, shadows, packet_surface, render_raycast
# (trace.h's packet copies, inlined there) and surface_terms (the textured lanes) names
# its width,
# and that no baseline variant names ymm or zmm (it must run on any x86-64 CPU).
# Usage: check_vectorized.sh OBJECT...  (the engine's objects)
set -u
objects=()
for argument in "$@"; do  # CMake may pass the list as one ;-separated argument
    IFS=';' read -ra candidates <<< "$argument"
    for candidate in "${candidates[@]}"; do
        case "$candidate" in
            *phong_lanes.cpp.o | *shadows.cpp.o | *packet_surface.cpp.o | *render_raycast.cpp.o | \
            *surface_terms.cpp.o)
                objects+=("$candidate") ;;
        esac
    done
done
if [ "${#objects[@]}" -ne 5 ]; then
    echo "check_vectorized: phong_lanes, shadows, packet_surface, render_raycast and surface_terms .cpp.o are not all among the objects given" >&2
    exit 1
fi
failures=0
for object in "${objects[@]}"; do
    listing=$(objdump -d --no-show-raw-insn -C "$object") || exit 1
    # Per variant: its instruction count naming zmm, ymm; and its body's short name.
    counts=$(printf '%s\n' "$listing" | awk '
        /^[0-9a-f]+ <.*>:$/ {
            name = ""
            if ($0 ~ /VectorVariants<.*>::(avx512|avx2|baseline)\(/) {
                name = $0
                sub(/^[0-9a-f]+ </, "", name)
                gsub(/illum::\(anonymous namespace\)::|illum::/, "", name)
            }
            if (name != "") { zmm[name] = 0; ymm[name] = 0 }
            next
        }
        name != "" && /zmm/ { zmm[name]++ }
        name != "" && /ymm/ { ymm[name]++ }
        END { for (n in zmm) print zmm[n] "\t" ymm[n] "\t" n }')
    if [ -z "$counts" ]; then
        echo "check_vectorized: no VectorVariants in $object" >&2
        exit 1
    fi
    while IFS=$'\t' read -r zmm ymm function; do
        variant=$(printf '%s' "$function" | grep -oE '::(avx512|avx2|baseline)\(' | tr -d ':(')
        body=$(printf '%s' "$function" | sed -E 's/^VectorVariants<&\(?(void )?//' |
               grep -oE '^[A-Za-z]+(<[^(]*>)?')
        case "$variant" in
            avx512) n=$zmm register=zmm ;;
            avx2) n=$ymm register=ymm ;;
            baseline) n=$((zmm + ymm)) register="ymm or zmm" ;;
        esac
        least=1  # the small loops (sampleLanes, setMaterialsLoop)
        case "$body" in
            addLight* | triangleHits | meshShadingPoints | shadingPoints | primaryRays | setShadowRays* | \
            bumpQueryLoop | bumpLanes)
                least=64 ;;
        esac
        if [ "$variant" = baseline ]; then
            if [ "$n" -ne 0 ]; then
                echo "NOT baseline: $body [$variant]: $n $register instructions"
                failures=$((failures + 1))
            fi
        elif [ "$n" -lt "$least" ]; then
            echo "NOT vectorized: $body [$variant]: $n $register instructions"
            failures=$((failures + 1))
        else
            echo "vectorized: $body [$variant]: $n $register instructions"
        fi
    done <<< "$counts"
done
addLights=$(for object in "${objects[@]}"; do objdump -d --no-show-raw-insn -C "$object"; done |
            grep -cE "^[0-9a-f]+ <illum::VectorVariants<.*addLight<.*>::avx512\(")
if [ "$addLights" -lt 10 ]; then
    echo "check_vectorized: $addLights avx512 variants of addLight, expected 10 (directional lights are never attenuated)" >&2
    failures=$((failures + 1))
fi
exit $((failures > 0))

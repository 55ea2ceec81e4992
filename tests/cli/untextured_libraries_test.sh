#!/usr/bin/env bash
# A render without textures loads neither the texture plugin nor OpenImageIO (issue 31):
# renders an untextured example scene with the dynamic loader's LD_DEBUG=files log,
# which names every library a process loads, linked or opened later (dlopen), and checks
# the log. That it names Embree shows the log is read at all. Prints how many distinct
# libraries the render loaded.
# Usage: untextured_libraries_test.sh ILLUM SOURCE_DIR WORK_DIR
set -euo pipefail
illum=$1 source=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
LD_DEBUG=files LD_DEBUG_OUTPUT="$work/loader" "$illum" render "$source/scenes/default.json" \
    -o "$work/default.png" --width 48 --height 27 -q
log=$(cat "$work"/loader.*)
libraries=$(grep -o 'file=[^ ]*' <<< "$log" | sed 's|file=||; s|.*/||' | sort -u)
grep -q '^libembree3' <<< "$libraries" ||
    { echo "FAILED: the loader's log does not name Embree: LD_DEBUG not honoured?"; exit 1; }
if grep -Ei 'OpenImageIO|illum_textures' <<< "$libraries"; then
    echo "FAILED: a render without textures loaded the above"
    exit 1
fi
echo "untextured render: $(wc -l <<< "$libraries") libraries, none OpenImageIO's"

#!/usr/bin/env bash
# An installed copy of the command works away from the build tree: installs into a
# temporary prefix and, from a temporary folder, renders a PNG and an EXR that must be
# the build's own bytes.
# Usage: installed_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 source=$2
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
installed="$work/prefix/bin/illum"
test -x "$installed" || { echo "FAILED: no $installed"; exit 1; }
cd "$work"
for extension in png exr; do
    "$installed" render "$source/scenes/default.json" -o "installed.$extension" \
        --width 48 --height 27 -q
    "$build/bin/illum" render "$source/scenes/default.json" -o "built.$extension" \
        --width 48 --height 27 -q
    cmp -s "installed.$extension" "built.$extension" ||
        { echo "FAILED: the installed copy's $extension differs"; exit 1; }
done
# The plugins go where the installed command looks for them: lib/illum/ beside its bin/,
# as in the build tree.
for plugin in "$build"/lib/illum/*.so; do
    [ -e "$plugin" ] || continue
    test -f "$work/prefix/lib/illum/$(basename "$plugin")" ||
        { echo "FAILED: $(basename "$plugin") is not installed in lib/illum/"; exit 1; }
done
echo "installed copy: renders PNG and EXR, the same bytes as the build's; plugins beside it"

#!/usr/bin/env bash
# Checks that every C++ file in the repository is formatted by .clang-format (clang-format
# 14, as Debian bookworm ships it). With --fix, formats them instead. Installs
# clang-format-14 first if it is missing and this runs as root.
set -euo pipefail
cd "$(dirname "$0")/.."
formatter=clang-format-14
if ! command -v "$formatter" >/dev/null; then
    if [ "$(id -u)" -eq 0 ]; then
        DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "$formatter"
    else
        echo "check-format: $formatter is missing; install it with apt-get install $formatter" >&2
        exit 1
    fi
fi
mapfile -t files < <(git ls-files '*.cpp' '*.h')
if [ "${1:-}" = "--fix" ]; then
    "$formatter" -i "${files[@]}"
    exit 0
fi
if ! "$formatter" --dry-run --Werror "${files[@]}"; then
    echo "check-format: the files above differ from .clang-format; run scripts/check-format.sh --fix" >&2
    exit 1
fi
echo "check-format: ${#files[@]} files formatted as .clang-format says"

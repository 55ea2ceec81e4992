#!/usr/bin/env bash
# Every line of the README's "Using it" block, read from README.md now, runs as written
# from the repository's layout: in a scratch folder holding scenes/ and tests/ (links to the
# source's) and build/bin/illum (a link to the built binary), top to bottom, each line
# exiting 0 and writing something (a file, or text on stdout). ILLUM_MAX_WIDTH keeps
# the renders small (docs/scene-format.md, Limits); mpirun may run as root and put more
# ranks than cores.
# Usage: readme_lines.sh ILLUM SOURCE_DIR WORK_DIR MPI(on|off)
set -u
illum=$1 source=$2 work=$3 mpi=$4
rm -rf "$work" && mkdir -p "$work/build/bin"
ln -s "$source/scenes" "$work/scenes"
ln -s "$source/tests" "$work/tests"  # a clone has it too (its example data)
ln -s "$illum" "$work/build/bin/illum"

# The lines between the first ```sh after "## Using it" and its closing ```.
mapfile -t lines < <(awk '/^## Using it/ {section = 1; next}
    section && /^```sh/ {inside = 1; next}
    inside && /^```/ {exit}
    inside && NF {print}' "$source/README.md")
if [ "${#lines[@]}" -lt 10 ]; then
    echo "FAILED: found ${#lines[@]} lines in README.md's \"Using it\" block"
    exit 1
fi

export ILLUM_MAX_WIDTH=64
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
failures=0 ran=0
cd "$work" || exit 1
for line in "${lines[@]}"; do
    if [[ $line == mpirun* && $mpi != on ]]; then
        echo "left out (no MPI plugin or mpirun in this build): $line"
        continue
    fi
    touch .stamp  # what the line writes is newer (nanosecond times)
    bash -c "$line" > .stdout 2> .stderr
    status=$?
    ran=$((ran + 1))
    written=$(find . -path ./scenes -prune -o -type f -newer .stamp \
        ! -name '.std*' -print | wc -l)
    if [ $status -ne 0 ]; then
        echo "FAILED (exit $status): $line"
        sed 's/^/    /' .stderr | head -5
        failures=$((failures + 1))
    elif [ "$written" -eq 0 ] && [ ! -s .stdout ]; then
        echo "FAILED (wrote nothing): $line"
        failures=$((failures + 1))
    fi
done
echo "$ran README lines run, $failures failed"
[ $failures -eq 0 ]

#!/usr/bin/env bash
# Proves the README's two commands on a clean machine: a minimal Debian bookworm root
# (mmdebstrap --variant=minbase) with a clean clone of HEAD inside, a command run there as
# root, its exit status and wall time printed. Exits non-zero if either fails.
# When both commands begin with the same set-up (the text before their first " && "),
# the test command runs first, on the clean root, and the render command after it in the
# same root: its set-up, the one just proven from nothing, finds nothing missing and the
# build up to date, and its render runs. That saves a second root's download and build
# (about 7 minutes) and proves the same. Commands with different set-ups get a clean
# root each.
# A fresh clone on a developer's machine is not a clean machine: packages installed by
# hand hide a missing install step; here nothing is installed but Debian's minimal base.
#
# Usage (as root): scripts/check-fresh-machine.sh [--keep-going]
#   ILLUM_FRESH_DIR   where the roots are made (default: a new folder under /var/tmp)
# The host's apt archive cache (/var/cache/apt/archives) is shared with the roots, so a
# second run downloads little. Everything made is unmounted and deleted on every exit.
set -euo pipefail
cd "$(dirname "$0")/.."
repo="$(pwd)"

if [ "$(id -u)" -ne 0 ]; then
    echo "check-fresh-machine: must run as root (mmdebstrap, mount, chroot)" >&2
    exit 2
fi
if ! command -v mmdebstrap >/dev/null; then
    echo "check-fresh-machine: installing mmdebstrap"
    apt-get update -q
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends mmdebstrap
fi

# The README's first two ```sh blocks, one command each: read, not retyped.
mapfile -t commands < <(awk '/^```sh$/ {inside = 1; next} /^```/ {inside = 0}
                            inside && NF {print; if (++n == 2) exit}' README.md)
if [ ${#commands[@]} -ne 2 ]; then
    echo "check-fresh-machine: README.md must open with two \`\`\`sh blocks of one command" >&2
    exit 2
fi

work="$(mktemp -d "${ILLUM_FRESH_DIR:-/var/tmp}/illum-fresh.XXXXXX")"
mounts=()  # mounted points, innermost last

child=""   # the step running now (mmdebstrap or the chroot), in the background

# Every process whose root is one of ours (apt and dpkg ignore SIGINT; the chroot's shell
# would go on to the build), then the step itself.
stop_processes() {
    local proc root
    for proc in /proc/[0-9]*; do
        root=$(readlink "$proc/root" 2>/dev/null) || continue
        case "$root" in "$work"/*) kill -KILL "${proc#/proc/}" 2>/dev/null || true ;; esac
    done
    if [ -n "$child" ]; then
        kill -TERM "$child" 2>/dev/null || true
        wait "$child" 2>/dev/null || true
    fi
}

# Runs "$@" so that a signal interrupts it at once: `wait` returns to the traps, where a
# foreground command would make bash wait for it to end.
run_step() {
    "$@" &
    child=$!
    local rc=0
    wait "$child" || rc=$?
    child=""
    return "$rc"
}

cleanup() {
    local status=$?
    trap - EXIT INT TERM
    stop_processes
    for ((i = ${#mounts[@]} - 1; i >= 0; i--)); do
        umount -l "${mounts[i]}" 2>/dev/null || true
    done
    # Never delete through a mount that is still there (the host's /dev or apt cache).
    if findmnt -rn -o TARGET | grep -qF "$work/"; then
        echo "check-fresh-machine: mounts remain under $work; left in place" >&2
    else
        rm -rf --one-file-system "$work"
    fi
    exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

mount_in() {  # mount_in ROOT POINT ARGS...: mount ARGS on ROOT/POINT, remembered
    local root="$1" point="$2"
    shift 2
    mkdir -p "$root$point"
    mount "$@" "$root$point"
    mounts+=("$root$point")
}

# One clean root with a clone of HEAD in /root/illum, at $root.
make_root() {
    root="$work/$1"
    local start=$SECONDS
    run_step mmdebstrap --quiet --variant=minbase bookworm "$root"
    mount_in "$root" /proc -t proc proc
    mount_in "$root" /sys -t sysfs sysfs
    mount_in "$root" /dev --bind /dev
    mount_in "$root" /dev/pts --bind /dev/pts
    mount_in "$root" /var/cache/apt/archives --bind /var/cache/apt/archives
    cp /etc/resolv.conf "$root/etc/resolv.conf"
    git clone --quiet --no-hardlinks "$repo" "$root/root/illum"
    echo "check-fresh-machine: root $1 ready in $((SECONDS - start)) s"
}

status=0
names=(render tests)
setup_of() { printf '%s' "${1%% && *}"; }
shared_root=0
[ "$(setup_of "${commands[0]}")" = "$(setup_of "${commands[1]}")" ] && shared_root=1
run_command() {  # run_command INDEX: the README's command INDEX in $root
    local i=$1 start=$SECONDS rc=0
    echo "== check-fresh-machine: ${names[i]}: ${commands[i]}"
    run_step chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin \
        LANG=C.UTF-8 /bin/bash -c "cd /root/illum && ${commands[i]}" || rc=$?
    echo "== check-fresh-machine: ${names[i]}: exit status $rc in $((SECONDS - start)) s"
    [ "$rc" -eq 0 ] || status=1
    if [ "$rc" -eq 0 ] && [ "$i" -eq 0 ] && [ ! -s "$root/root/illum/default.png" ]; then
        echo "== check-fresh-machine: render: exit 0 but no default.png"
        status=1
    fi
}
drop_root() {  # this root's mounts go now, so that the next command starts from nothing
    local m
    for ((m = ${#mounts[@]} - 1; m >= 0; m--)); do umount -l "${mounts[m]}"; done
    mounts=()
    rm -rf --one-file-system "$root"
}
if [ "$shared_root" -eq 1 ]; then
    echo "== check-fresh-machine: both commands set up with '$(setup_of "${commands[0]}")':" \
        "the tests on a clean root, then the render in it"
    make_root clean
    run_command 1
    run_command 0
    drop_root
else
    for i in 0 1; do
        make_root "${names[i]}"
        run_command "$i"
        drop_root
    done
fi
if [ "$status" -eq 0 ]; then
    echo "check-fresh-machine: both README commands passed on a clean bookworm root"
else
    echo "check-fresh-machine: FAILED (see the exit statuses above)"
fi
exit "$status"

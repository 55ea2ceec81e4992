#!/usr/bin/env bash
# Distributed runs under mpirun (docs/scaling.md): the same bytes as one process on 2 and
# 3 ranks, the summary's shares, sweeps over ranks (one textured), frames, and faults
# that end the run non-zero within a bound, with one message and no output file.
# Usage: mpi_test.sh ILLUM SOURCE_DIR WORK_DIR [MODELS_DIR]
set -u
illum=$1 source=$2 work=$3 models=${4:-$source/../shared/models}
rm -rf "$work" && mkdir -p "$work"
failures=0 passes=0
check() {  # check NAME CONDITION...
    local name=$1; shift
    if "$@"; then passes=$((passes + 1)); else echo "FAILED: $name"; failures=$((failures + 1)); fi
}
# As root in CI, and more ranks than cores; every run bounded by `timeout`.
mpi() {  # mpi SECONDS NP ARGS...
    local seconds=$1 np=$2; shift 2
    timeout "$seconds" mpirun --allow-run-as-root --oversubscribe -np "$np" "$@"
}
errors() { grep -c "^illum: error:" "$1"; }

# --- The same bytes as one process, on 2 and 3 ranks, at 1 and 2 threads a rank.
fog="$source/scenes/glass-sphere-fog.json"
"$illum" render "$fog" --width 320 --height 180 -o "$work/fog-1.exr" -q
"$illum" render "$fog" --width 320 --height 180 -o "$work/fog-1.png" -q
for np in 2 3; do
    for threads in 1 2; do
        mpi 120 $np "$illum" render "$fog" --width 320 --height 180 --threads $threads \
            -o "$work/fog-$np.exr" 2> "$work/fog-$np.log"
        check "fog on $np ranks x $threads threads exits 0" test $? -eq 0
        check "fog on $np ranks x $threads threads: same EXR bytes" cmp -s "$work/fog-1.exr" "$work/fog-$np.exr"
    done
    check "summary names $np ranks and their shares" \
        grep -Eq "$np ranks: [0-9]+%(/[0-9]+%){$((np - 1))} of 240 tiles" "$work/fog-$np.log"
done
mpi 120 3 "$illum" render "$fog" --width 320 --height 180 -o "$work/fog-3.png" -q
check "fog on 3 ranks: same PNG bytes" cmp -s "$work/fog-1.png" "$work/fog-3.png"

# Lights with a shape (a quad, a disc, a sphere, a strip and the sky), shadows on, auto samples:
# the same bytes on 2 ranks.
cat > "$work/shaped.json" <<'JSON'
{"camera": {"eye": [0, 3, 6], "lookAt": [0, 0.5, 0], "width": 160, "height": 100},
 "render": {"shadows": true},
 "lights": [
  {"type": "quad", "corner": [-1, 2.5, -0.5], "edge1": [1, 0, 0], "edge2": [0, 0, 1],
   "samples": "auto", "errorTarget": 0.05},
  {"type": "disc", "center": [1.5, 2, 0], "normal": [0, -1, 0], "radius": 0.4},
  {"type": "sphere", "center": [-1.5, 1.5, 1], "radius": 0.3, "intensity": 2,
   "samples": "auto", "errorTarget": 0.05},
  {"type": "strip", "points": [[-2, 0.2, -1], [2, 0.2, -1]], "intensity": 0.5},
  {"type": "environment", "intensity": 0.2, "samples": 8}],
 "objects": [{"type": "quad", "size": [8, 8]},
             {"type": "sphere", "center": [0, 0.6, 0], "radius": 0.6}]}
JSON
"$illum" render "$work/shaped.json" -o "$work/shaped-1.exr" -q
mpi 120 2 "$illum" render "$work/shaped.json" -o "$work/shaped-2.exr" -q
check "lights with a shape on 2 ranks: same bytes" cmp -s "$work/shaped-1.exr" "$work/shaped-2.exr"

# Mesh lights: McGuire's Cornell box lit by its own lamp (MTL Ke, --emissive-lights on),
# auto samples: the same bytes on 2 ranks.
lamp="$source/scenes/cornell-lamp.json"
"$illum" render "$lamp" --width 96 --light-samples auto -o "$work/lamp-1.exr" -q
mpi 120 2 "$illum" render "$lamp" --width 96 --light-samples auto -o "$work/lamp-2.exr" -q
check "mesh lights on 2 ranks: same bytes" cmp -s "$work/lamp-1.exr" "$work/lamp-2.exr"

# The conference room (331,179 triangles, its MTL shared too), when the models are here.
conference="$models/conference/conference.obj.gz"
if [ -f "$conference" ]; then
    cat > "$work/conference.json" <<JSON
{"camera": {"eye": [1500, 500, -900], "lookAt": [0, 150, 0], "up": [0, 1, 0], "fovY": 60,
            "width": 480, "height": 270},
 "ambient": 0.2, "render": {"shading": "phong"},
 "lights": [{"type": "point", "intensity": 0.7, "position": [333, 550, -193]},
            {"type": "point", "intensity": 0.4, "position": [1200, 550, -700]}],
 "objects": [{"type": "mesh", "name": "conference", "file": "$conference"}]}
JSON
    "$illum" render "$work/conference.json" -o "$work/conference-1.exr" -q
    for np in 2 3; do
        mpi 180 $np "$illum" render "$work/conference.json" -o "$work/conference-$np.exr" -q
        check "conference on $np ranks exits 0" test $? -eq 0
        check "conference on $np ranks: same bytes" cmp -s "$work/conference-1.exr" "$work/conference-$np.exr"
    done
else
    echo "note: $conference not found; the conference room's part is left out"
fi

# --- A sweep over ranks: the same rows apart from the times.
sweep_args=(sweep "$fog" --width 96 --height 54 --runs 1 --threads 1
            --vary shading=flat,gouraud,phong --vary transparency=blend,refract
            --reference shading=phong,transparency=refract)
"$illum" "${sweep_args[@]}" -o "$work/sweep-1" > /dev/null 2>&1
mpi 180 2 "$illum" "${sweep_args[@]}" -o "$work/sweep-2" > /dev/null 2> "$work/sweep-2.log"
check "sweep on 2 ranks exits 0" test $? -eq 0
rows() { cut -d, -f1,4,5,6 "$1"; }  # settings, rmse, psnr, max error: not the times
check "sweep on 2 ranks: same rows but the times" \
    cmp -s <(rows "$work/sweep-1/sweep.csv") <(rows "$work/sweep-2/sweep.csv")
check "sweep report says 2 ranks ran side by side" grep -q "Rendered by 2 MPI ranks side by side" "$work/sweep-2/sweep.md"

# --- Frames over ranks: whole frames dealt one at a time, each the same bytes as the one
# process's; the summary gives each rank's count. A bad frame is reported once.
frames="$work/frames"
mkdir -p "$frames/one" "$frames/none" "$frames/fault"
for n in 1 2 3 4; do
    cat > "$frames/f$n.json" <<JSON
{"camera": {"eye": [$n, 1.5, 5], "lookAt": [0, 0.5, 0], "width": 96, "height": 54},
 "ambient": 0.3, "lights": [{"type": "point", "position": [2, 4, 3]}],
 "materials": {"glass": {"transparency": 0.8, "refractiveIndex": 1.5}},
 "objects": [{"type": "checkerboard", "size": [8, 8], "materials": ["default", "glass"]},
             {"type": "sphere", "center": [0, 0.5, 0], "radius": 0.5, "material": "glass"}]}
JSON
done
echo '{"frames": 3, "keys": [{"eye": [0, 1, 5], "lookAt": [0, 0.5, 0]},
                             {"eye": [3, 2, 4], "lookAt": [0, 0.5, 0], "fovY": 60}]}' > "$frames/path.json"
frame_specs=(--frames "$frames/f%d.json:1..4" "$frames/f2.json")
"$illum" render "${frame_specs[@]}" -o "$frames/one/f%d.exr" -q
"$illum" render "$frames/f1.json" --camera-path "$frames/path.json" -o "$frames/one/c%d.png" -q
# A model's quick-look turntable (its frames and contact sheet), and one quick look.
teapot="$source/scenes/meshes/teapot/teapot.obj"
"$illum" render "$teapot" --turntable 4 -o "$frames/one/t%d.png" --width 80 --height 60 -q
"$illum" render "$teapot" -o "$frames/one/teapot.exr" --width 80 --height 60 -q
# A glTF whose buffer is a separate .bin: the ranks parse the .bin rank 0 shares.
gltf="$source/tests/data/gltf/instancing.gltf"
"$illum" render "$gltf" -o "$frames/one/gltf.exr" --width 80 --height 60 -q
for np in 2 3; do
    mkdir -p "$frames/$np"
    mpi 120 $np "$illum" render "${frame_specs[@]}" -o "$frames/$np/f%d.exr" --threads 1 \
        2> "$frames/$np.log"
    check "frames on $np ranks exit 0" test $? -eq 0
    for n in 1 2 3 4 5; do
        check "frames on $np ranks: frame $n the same bytes" cmp -s "$frames/one/f$n.exr" "$frames/$np/f$n.exr"
    done
    check "frames on $np ranks: a line per frame, naming its rank" \
        test "$(grep -c '^illum: frame [1-5]/5 -> .*, rank [0-9]$' "$frames/$np.log")" -eq 5
    check "summary names $np ranks and their frames" \
        grep -Eq "^illum: 5 frames in .*; $np ranks: [0-9]+(/[0-9]+){$((np - 1))} frames$" "$frames/$np.log"
    mpi 120 $np "$illum" render "$frames/f1.json" --camera-path "$frames/path.json" \
        -o "$frames/$np/c%d.png" -q
    check "camera path on $np ranks exits 0" test $? -eq 0
    for n in 1 2 3; do
        check "camera path on $np ranks: frame $n the same bytes" cmp -s "$frames/one/c$n.png" "$frames/$np/c$n.png"
    done
    mpi 120 $np "$illum" render "$teapot" --turntable 4 -o "$frames/$np/t%d.png" --width 80 \
        --height 60 --threads 1 -q
    check "turntable on $np ranks exits 0" test $? -eq 0
    for f in t1 t2 t3 t4 contact-sheet; do
        check "turntable on $np ranks: $f the same bytes" cmp -s "$frames/one/$f.png" "$frames/$np/$f.png"
    done
    mpi 120 $np "$illum" render "$teapot" -o "$frames/$np/teapot.exr" --width 80 --height 60 -q
    check "a quick look on $np ranks: the same bytes" cmp -s "$frames/one/teapot.exr" "$frames/$np/teapot.exr"
    mpi 120 $np "$illum" render "$gltf" -o "$frames/$np/gltf.exr" --width 80 --height 60 -q
    check "a glTF with its .bin on $np ranks: the same bytes" cmp -s "$frames/one/gltf.exr" "$frames/$np/gltf.exr"
done
mpi 60 3 "$illum" render --frames "$frames/f1.json" "$source/tests/bad_scenes/negative_shininess.json" \
    -o "$frames/none/x%d.png" > "$frames/bad.log" 2>&1
check "a bad frame on 3 ranks: exits non-zero" test $? -ne 0
check "a bad frame on 3 ranks: one message" test "$(errors "$frames/bad.log")" -eq 1
check "a bad frame on 3 ranks: names the file and field" grep -q "negative_shininess.json.*shininess" "$frames/bad.log"
check "a bad frame on 3 ranks: leaves no file" test -z "$(ls -A "$frames/none")"
mpi 60 2 -x ILLUM_TEST_FAULT=unreadable-scene@1 "$illum" render "${frame_specs[@]}" \
    -o "$frames/fault/x%d.png" > "$frames/unreadable.log" 2>&1
check "frames, rank 1 cannot read: exits non-zero" test $? -ne 0
check "frames, rank 1 cannot read: one message naming it" \
    test "$(grep -c "^illum: error: rank 1: cannot read the frames' scenes" "$frames/unreadable.log")" -eq 1
check "frames, rank 1 cannot read: at most one illum error" test "$(errors "$frames/unreadable.log")" -eq 1

# --- Faults: non-zero within the bound, one message naming the rank, no output file.
fault() {  # fault NAME FAULT EXPECTED_MESSAGE [ARGS...]
    local name=$1 kind=$2 expected=$3; shift 3
    local out="$work/fault-$name"
    mkdir -p "$out"
    local start=$SECONDS
    mpi 60 2 -x ILLUM_TEST_FAULT="$kind" "$illum" --mpi-timeout 3 render "$fog" \
        --width 320 --height 180 -o "$out/image.exr" "$@" > "$out.log" 2>&1
    local status=$?
    check "$name: exits non-zero" test $status -ne 0
    check "$name: not by the test's timeout" test $status -ne 124
    check "$name: ends within 30 s" test $((SECONDS - start)) -lt 30
    check "$name: leaves no file" test -z "$(ls -A "$out")"
    check "$name: says why" grep -q "$expected" "$out.log"
    check "$name: at most one illum error" test "$(errors "$out.log")" -le 1
}
fault unreadable unreadable-scene@1 "illum: error: rank 1: .*cannot read the scene"
check "unreadable: exactly one message" test "$(errors "$work/fault-unreadable.log")" -eq 1
fault no-bvh no-bvh@1 "illum: error: rank 1: cannot build its BVH"
check "no-bvh: exactly one message" test "$(errors "$work/fault-no-bvh.log")" -eq 1
fault killed kill@1 "process rank 1 .* exited on signal 9"
fault stalled stall@1 "illum: error: rank 1 has handed in none of its [0-9]* tiles for 3 s"
check "stalled: exactly one message" test "$(errors "$work/fault-stalled.log")" -eq 1
# A wrong scene, found by rank 0, is reported once.
mkdir -p "$work/fault-wrong"
mpi 60 3 "$illum" render "$source/tests/bad_scenes/negative_shininess.json" \
    -o "$work/fault-wrong/image.png" > "$work/fault-wrong.log" 2>&1
check "wrong scene: exits non-zero" test $? -ne 0
check "wrong scene: one message" test "$(errors "$work/fault-wrong.log")" -eq 1
check "wrong scene: names the file and field" grep -q "negative_shininess.json.*shininess" "$work/fault-wrong.log"
check "wrong scene: leaves no file" test -z "$(ls -A "$work/fault-wrong")"
# A textured scene: every rank opens the images it was sent, the same bytes as one
# process; an image no rank can read is reported once, by rank 0, before any render.
textured="$source/tests/data/textures/checker_quad.obj"
"$illum" render "$textured" --width 160 --height 120 -o "$work/textured-1.exr" -q
for np in 2 3; do
    mpi 120 $np "$illum" render "$textured" --width 160 --height 120 \
        -o "$work/textured-$np.exr" -q 2> "$work/textured-$np.log"
    check "textures on $np ranks exits 0" test $? -eq 0
    check "textures on $np ranks: same bytes" cmp -s "$work/textured-1.exr" "$work/textured-$np.exr"
done
# A textured sweep: each frame's images come from rank 0's bytes, as render's do. The
# other ranks run in an empty folder, the scene named relative to the folder each rank
# starts in, so that any file one reads from its own disk is missing there.
tsweep="$work/textured-sweep"
mkdir -p "$tsweep/scene" "$tsweep/empty"
cp "$source/tests/data/textures/checker_8x8.png" "$tsweep/scene/"
cat > "$tsweep/scene/floor.json" <<JSON
{"camera": {"eye": [0, 1.5, 2.5], "lookAt": [0, 0, 0]},
 "ambient": 0.2, "lights": [{"type": "point", "position": [1, 3, 2]}],
 "materials": {"floor": {"diffuse": {"texture": "checker_8x8.png", "scale": [2, 2]},
                         "bumpMap": {"texture": "checker_8x8.png", "scale": [2, 2]},
                         "bumpMultiplier": 0.02}},
 "objects": [{"type": "quad", "size": [4, 4], "material": "floor"}]}
JSON
tsweep_args=(sweep floor.json --width 96 --height 54 --runs 1 --threads 1
             --vary texture-filter=closest,bilinear,trilinear --reference texture-filter=anisotropic)
(cd "$tsweep/scene" && "$illum" "${tsweep_args[@]}" -o "$tsweep/out-1" > /dev/null 2>&1)
check "textured sweep in one process exits 0" test -f "$tsweep/out-1/sweep.csv"
(cd "$tsweep/scene" && "$illum" render floor.json --width 96 --height 54 \
    -o "$tsweep/render-1.exr" -q)
for np in 2 3; do
    mpi 180 1 -wdir "$tsweep/scene" "$illum" "${tsweep_args[@]}" -o "$tsweep/out-$np" : \
        -np $((np - 1)) -wdir "$tsweep/empty" "$illum" "${tsweep_args[@]}" \
        -o "$tsweep/out-$np" > /dev/null 2> "$tsweep/sweep-$np.log"
    check "textured sweep on $np ranks, others with no files, exits 0" test $? -eq 0
    check "textured sweep on $np ranks: same rows but the times" \
        cmp -s <(rows "$tsweep/out-1/sweep.csv") <(rows "$tsweep/out-$np/sweep.csv")
    mpi 120 1 -wdir "$tsweep/scene" "$illum" render floor.json --width 96 --height 54 \
        -o "$tsweep/render-$np.exr" -q : -np $((np - 1)) -wdir "$tsweep/empty" \
        "$illum" render floor.json --width 96 --height 54 -o "$tsweep/render-$np.exr" -q
    check "textured render on $np ranks, others with no files: same bytes" \
        cmp -s "$tsweep/render-1.exr" "$tsweep/render-$np.exr"
done
mkdir -p "$work/bad-texture/scene" "$work/bad-texture/out"
cp "$source/tests/data/textures/checker_quad.obj" "$source/tests/data/textures/checker_quad.mtl" \
    "$work/bad-texture/scene/"
for image in $(grep -o '[^ ]*\.png' "$work/bad-texture/scene/checker_quad.mtl"); do
    echo "not a PNG" > "$work/bad-texture/scene/$image"
done
mpi 60 2 "$illum" render "$work/bad-texture/scene/checker_quad.obj" \
    -o "$work/bad-texture/out/image.png" > "$work/bad-texture.log" 2>&1
check "corrupt texture across ranks: exits non-zero" test $? -ne 0
check "corrupt texture across ranks: one message" test "$(errors "$work/bad-texture.log")" -eq 1
check "corrupt texture across ranks: names the image" grep -q "png" "$work/bad-texture.log"
check "corrupt texture across ranks: leaves no file" test -z "$(ls -A "$work/bad-texture/out")"
cp "$tsweep/scene/floor.json" "$work/bad-texture/scene/"
mpi 60 2 "$illum" "${tsweep_args[@]/floor.json/$work/bad-texture/scene/floor.json}" \
    -o "$work/bad-texture/out/sweep" > "$work/bad-texture-sweep.log" 2>&1
check "corrupt texture in a sweep across ranks: exits non-zero" test $? -ne 0
check "corrupt texture in a sweep across ranks: one message" \
    test "$(errors "$work/bad-texture-sweep.log")" -eq 1
check "corrupt texture in a sweep across ranks: names the image" \
    grep -q "checker_8x8.png" "$work/bad-texture-sweep.log"
check "corrupt texture in a sweep across ranks: leaves no folder" \
    test -z "$(ls -A "$work/bad-texture/out")"

echo "mpi_test: $passes passed, $failures failed"
test $failures -eq 0

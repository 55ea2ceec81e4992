#!/usr/bin/env bash
# The illum command end to end: exit codes, messages, output files, determinism.
# Usage: cli_test.sh ILLUM SOURCE_DIR WORK_DIR
set -u
illum=$1 source=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
failures=0 passes=0
check() {  # check NAME CONDITION...
    local name=$1; shift
    if "$@"; then passes=$((passes + 1)); else echo "FAILED: $name"; failures=$((failures + 1)); fi
}

# A small good render: the file exists, carries its metadata, and is the same at any
# thread count.
scene="$source/scenes/default.json"
"$illum" render "$scene" -o "$work/one.png" --width 96 --height 54 --spp 4 --threads 1 2> "$work/one.log"
check "good render exits 0" test $? -eq 0
check "summary line" grep -q "96x54, 4 spp, .* triangles, .* Mrays/s" "$work/one.log"
"$illum" render "$scene" -o "$work/two.png" --width 96 --height 54 --spp 4 --threads 2 -q
check "same bytes at 1 and 2 threads" cmp -s "$work/one.png" "$work/two.png"
# More threads than cores: the same bytes, and no word from TBB about its limit.
"$illum" render "$scene" -o "$work/many.png" --width 96 --height 54 --spp 4 --threads 1024 \
    -q 2> "$work/many.log"
check "same bytes at 1 and 1024 threads" cmp -s "$work/one.png" "$work/many.png"
check "--threads above the cores prints nothing" test ! -s "$work/many.log"
if command -v oiiotool > /dev/null; then
    check "metadata names the scene" sh -c "oiiotool --info -v '$work/one.png' | grep -q 'illum:sceneHash: \"fnv1a64:'"
fi
# The summary's counts in number ("1 sphere"); the raster path, which builds no BVH,
# gives no BVH time.
echo '{"camera": {"eye": [0, 1, 4], "lookAt": [0, 0, 0], "width": 16, "height": 12},
       "lights": [{"type": "directional", "direction": [0, -1, -1]}],
       "objects": [{"type": "sphere", "center": [0, 0.5, 0], "radius": 0.5},
                   {"type": "quad", "size": [4, 4]}]}' > "$work/one-sphere.json"
"$illum" render "$work/one-sphere.json" -o "$work/one-sphere.png" 2> "$work/one-sphere.log"
check "summary: 1 sphere, 2 triangles" grep -q ", 2 triangles, 1 sphere, BVH [0-9.]* ms, render" "$work/one-sphere.log"
"$illum" render "$work/one-sphere.json" -o "$work/one-sphere-raster.png" --renderer raster \
    2> "$work/one-sphere-raster.log"
check "raster summary: no BVH" sh -c "grep -q ', 1 sphere, render [0-9.]* ms, ' '$work/one-sphere-raster.log' && ! grep -q BVH '$work/one-sphere-raster.log'"
"$illum" export "$work/one-sphere.json" -o "$work/one-sphere.glb" 2> "$work/one-sphere-export.log"
check "export's counts in number" grep -q "^illum: 2 meshes, 1 light, 1 material -> " "$work/one-sphere-export.log"
# A textured OBJ's export: its images counted, and a map glTF has no slot for (map_Ka)
# warned of by material and map.
mkdir -p "$work/textured-export"
cp "$source/tests/data/blender/textured/"{scene.obj,checker.png,stripes.png} "$work/textured-export/"
sed 's/^map_Kd checker.png$/map_Kd checker.png\nmap_Ka stripes.png/' \
    "$source/tests/data/blender/textured/scene.mtl" > "$work/textured-export/scene.mtl"
"$illum" export "$work/textured-export/scene.obj" -o "$work/textured-export/out.glb" \
    2> "$work/textured-export.log"
check "export counts texture images" grep -q "^illum: .*, 2 texture images -> " "$work/textured-export.log"
check "export warns of map_Ka" grep -q "^illum: warning: material 'scene.obj:floor': ambient (k_a, MTL map_Ka) map: glTF has no slot" "$work/textured-export.log"
"$illum" render "$scene" -o "$work/out.exr" --width 8 --height 8 -q
check "exr written" test -s "$work/out.exr"
"$illum" render "$scene" -o "$work/out16.tif" --width 8 --height 8 --bit-depth 16 -q
check "16-bit tiff written" test -s "$work/out16.tif"

# Output encodings: EXR compression and half, PNG's level; same pixels where lossless.
"$illum" render "$scene" -o "$work/none.exr" --width 64 --height 36 -q
"$illum" render "$scene" -o "$work/zip.exr" --width 64 --height 36 --exr-compression zip -q
check "zip exr written" test -s "$work/zip.exr"
check "zip exr smaller than none" test "$(stat -c %s "$work/zip.exr")" -lt "$(stat -c %s "$work/none.exr")"
"$illum" render "$scene" -o "$work/half.exr" --width 64 --height 36 --bit-depth 16 -q
check "half exr smaller than float" test "$(stat -c %s "$work/half.exr")" -lt "$(stat -c %s "$work/none.exr")"
if command -v idiff > /dev/null; then
    check "zip exr holds the same floats" idiff -q -fail 0 -warn 0 "$work/none.exr" "$work/zip.exr"
    check "half exr within half precision" idiff -q -fail 0.002 -warn 0.002 "$work/none.exr" "$work/half.exr"
    check "half exr is stored as half" sh -c "oiiotool --info '$work/half.exr' | grep -q half"
fi
"$illum" render "$scene" -o "$work/level0.png" --width 64 --height 36 --png-level 0 -q
"$illum" render "$scene" -o "$work/level9.png" --width 64 --height 36 --png-level 9 -q
check "png level 9 smaller than 0" test "$(stat -c %s "$work/level9.png")" -lt "$(stat -c %s "$work/level0.png")"
if command -v idiff > /dev/null; then
    check "png levels hold the same codes" idiff -q -fail 0 -warn 0 "$work/level0.png" "$work/level9.png"
fi
"$illum" render "$scene" -o "$work/deep.png" --bit-depth 32 2> "$work/deep.log"
check "32-bit png refused" test $? -eq 1
check "32-bit png explained" grep -q "deep.png: --bit-depth: expected 8 or 16, got 32" "$work/deep.log"
check "32-bit png writes nothing" test ! -e "$work/deep.png"
"$illum" render "$scene" -o "$work/x.exr" --exr-compression lzma 2> "$work/lzma.log"
check "unknown exr compression refused" test $? -ne 0
check "unknown exr compression explained" grep -q "exr-compression" "$work/lzma.log"

# Bad input: exit 1, a message naming file and field, and no output file.
bad="$source/tests/bad_scenes/negative_shininess.json"
"$illum" render "$bad" -o "$work/bad.png" 2> "$work/bad.log"
check "bad scene exits 1" test $? -eq 1
check "bad scene message names the file" grep -q "negative_shininess.json" "$work/bad.log"
check "bad scene message names the field" grep -q "shininess" "$work/bad.log"
check "bad scene writes nothing" test ! -e "$work/bad.png"
"$illum" render "$source/no/such/scene.json" -o "$work/missing.png" 2> "$work/missing.log"
check "missing scene exits 1" test $? -eq 1
"$illum" render "$scene" -o "$work/x.bmpx" 2> "$work/ext.log"
check "unknown extension exits 1" test $? -eq 1
check "unknown extension explained" grep -q "unknown output format" "$work/ext.log"
"$illum" render "$scene" -o "$work/x.png" --spp 1025 2> "$work/spp.log"
check "spp above 1024 exits 1" test $? -eq 1
check "spp above 1024 explained" grep -q "^illum: error: --spp: expected an integer in 1..1024, got '1025'" "$work/spp.log"
"$illum" render "$scene" -o "$work/x.png" --width 16384 --height 16384 2> "$work/pixels.log"
check "--width and --height within the pixel limit" test $? -eq 1
check "pixel limit explained" grep -q "width \* height must be at most 67108864 pixels" "$work/pixels.log"
"$illum" sweep "$scene" --vary spp=1,1025 --reference spp=1 -o "$work/sweep-bad" 2> "$work/sweep-spp.log"
check "sweep checks its spp like the scene's" test $? -eq 1
check "sweep spp explained" grep -q "spp.*expected an integer in 1..1024" "$work/sweep-spp.log"
"$illum" render "$scene" -o "$work/x.png" --shading smooth 2> /dev/null
check "unknown shading rejected" test $? -ne 0
check "no partial files left" sh -c "! ls -A '$work' | grep -q partial"

# Outputs that cannot be written fail before any work, naming the path as given: the
# output is checked before the scene is even read (a bad scene is not reported).
expect_early() {  # expect_early NAME TEXT COMMAND...: exit 1, TEXT in the message
    local name=$1 text=$2; shift 2
    "$@" 2> "$work/early.log"
    check "$name exits 1" test $? -eq 1
    check "$name explained" grep -qF -- "$text" "$work/early.log"
    check "$name before the scene is read" sh -c "! grep -q negative_shininess '$work/early.log'"
}
expect_early "missing output folder" "$work/no-such-dir/out.png: cannot write: the folder '$work/no-such-dir' does not exist" \
    "$illum" render "$bad" -o "$work/no-such-dir/out.png"
mkdir -p "$work/a-folder"
expect_early "output is a folder" "$work/a-folder: cannot write: it is a folder" \
    "$illum" render "$bad" -o "$work/a-folder"
touch "$work/a-file"
expect_early "output folder is a file" "is not a folder" \
    "$illum" render "$bad" -o "$work/a-file/out.png"
expect_early "missing --ids folder" "$work/nowhere/ids.exr: cannot write" \
    "$illum" render "$bad" -o "$work/x.png" --ids "$work/nowhere/ids.exr"
expect_early "--diagnostics not exr" "$work/paths.png: named channels need an .exr file" \
    "$illum" render "$bad" -o "$work/x.png" --diagnostics "$work/paths.png"
expect_early "missing --diagnostics folder" "$work/nowhere/paths.exr: cannot write" \
    "$illum" render "$bad" -o "$work/x.png" --diagnostics "$work/nowhere/paths.exr"
expect_early "compare-transparency output folder" "$work/nowhere/cmp.png: cannot write" \
    "$illum" compare-transparency "$bad" -o "$work/nowhere/cmp.png"
expect_early "sweep output under a file" "$work/a-file/sweep: cannot write" \
    "$illum" sweep "$bad" --vary spp=1 --reference spp=1 -o "$work/a-file/sweep"
if [ "$(id -u)" -ne 0 ]; then  # root writes anywhere
    mkdir -p "$work/read-only" && chmod 555 "$work/read-only"
    expect_early "read-only folder" "is not writable" \
        "$illum" render "$bad" -o "$work/read-only/out.png"
fi
check "early failures leave no file" sh -c "! ls -A '$work' | grep -qE 'partial|^x.png$'"

# Transparency: both models, diagnostics channels, the comparison command.
glass="$work/glass.json"
cat > "$glass" <<'JSON'
{ "camera": {"eye": [0, 1, 5], "lookAt": [0, 0.5, 0], "width": 64, "height": 48},
  "ambient": 0.3, "lights": [{"type": "point", "position": [2, 4, 3]}],
  "materials": {"glass": {"transparency": 0.9, "refractiveIndex": 1.5, "specular": 0.5,
                          "shininess": 50},
                "floor": {"diffuse": 0.7}},
  "objects": [{"type": "checkerboard", "size": [8, 8], "materials": ["floor", "default"]},
              {"type": "sphere", "center": [0, 0.8, 0], "radius": 0.8, "material": "glass"}],
  "fog": {"density": 0.05} }
JSON
"$illum" render "$glass" -o "$work/glass.png" --diagnostics "$work/paths.exr" 2> "$work/glass.log"
check "glass render exits 0" test $? -eq 0
check "glass render counts secondary rays" grep -qE ", [1-9][0-9.]*( k| M)? secondary" "$work/glass.log"
# Every ray counted: the total is primary plus secondary, and the rate is of the total.
"$illum" render "$glass" -o "$work/small.png" --width 32 --height 24 2> "$work/small.log"
counts=$(sed -nE 's/.*, ([0-9]+) rays \(([0-9]+) primary, ([0-9]+) secondary.*/\1 \2 \3/p' "$work/small.log")
read -r total primary secondary <<< "$counts"
check "summary counts 768 primary rays" test "${primary:-0}" -eq 768
check "summary counts secondary rays" test "${secondary:-0}" -gt 0
check "summary total is primary + secondary" test "${total:-0}" -eq $(( ${primary:-0} + ${secondary:-0} ))
check "summary rate is in Mrays/s" grep -qE "secondary.*\), [0-9.]+ Mrays/s; " "$work/small.log"
check "summary times the scene and the image" \
    grep -qE "Mrays/s; scene [0-9.]+ ms, image [0-9.]+ ms -> " "$work/small.log"
diagnostics_channels="secondaryRays totalInternalReflections depthCutoffs mirrorRays shadowRays bailouts lightSamples"
if command -v oiiotool > /dev/null; then
    oiiotool --info -v "$work/paths.exr" > "$work/paths.info"
    for channel in $diagnostics_channels; do
        check "diagnostics channel $channel" grep -q "channel list: .*$channel" "$work/paths.info"
    done
fi
# --diagnostics' own help, up to the next option.
"$illum" render --help | awk '/^ *--diagnostics/ {on = 1; print; next}
    on && /^ *-/ {exit} on {print}' | tr -s ' \n' ' ' > "$work/diagnostics-help.txt"
for channel in $diagnostics_channels; do
    check "render --help names diagnostics channel $channel" \
        grep -qF "$channel" "$work/diagnostics-help.txt"
done
# Strip lights: info counts them and their samples; the raster path refuses them; the
# sweep varies their samples.
strips="$source/scenes/strip-soft-shadow.json"
"$illum" info "$strips" --width 64 --height 36 > "$work/strips-info.log"
check "info counts strips" grep -q "^lights with a shape: 1 strip; samples per shaded point 32; 1 cast shadows" "$work/strips-info.log"
check "info measures light samples" grep -qE "^light samples per pixel: [1-9]" "$work/strips-info.log"
check "info counts strip shadows" grep -q "^shadows: 1 shaped light casts them" "$work/strips-info.log"
"$illum" render "$strips" -o "$work/x.png" --renderer raster 2> "$work/strips-raster.log"
check "raster refuses strips" test $? -eq 1
check "raster refusal names the light" grep -qF "lights[0] is a strip light, and the raster path draws none (a light with a shape" "$work/strips-raster.log"
"$illum" sweep "$strips" --vary light-samples=1,auto --reference light-samples=64 \
    --width 48 --height 27 --runs 1 -o "$work/strip-sweep" > /dev/null 2>&1
check "light-samples sweep exits 0" test $? -eq 0
check "light-samples sweep table" grep -q "light-samples=auto" "$work/strip-sweep/sweep.md"
"$illum" render "$glass" -o "$work/blend.png" --transparency blend -q
check "blend render written" test -s "$work/blend.png"
check "blend differs from refract" sh -c "! cmp -s '$work/glass.png' '$work/blend.png'"
"$illum" render "$glass" -o "$work/x.png" --max-depth 101 2> "$work/depth.log"
check "max-depth out of range exits 1" test $? -eq 1
check "max-depth out of range explained" grep -q "max-depth" "$work/depth.log"
"$illum" render "$glass" -o "$work/compact.exr" --bvh compact -q
check "compact BVH render written" test -s "$work/compact.exr"
"$illum" render "$glass" -o "$work/x.png" --bvh small 2> "$work/bvh.log"
check "unknown --bvh exits non-zero" test $? -ne 0
check "unknown --bvh explained" grep -q "bvh" "$work/bvh.log"
"$illum" compare-transparency "$glass" -o "$work/compare.png" > "$work/compare.log" \
    2> "$work/compare.err"
check "compare-transparency exits 0" test $? -eq 0
check "compare prints both times" sh -c "grep -q '^refract: .* ms' '$work/compare.log' && grep -q '^blend: .* ms' '$work/compare.log'"
check "compare prints RMSE and PSNR" grep -q "RMSE .* PSNR .* dB" "$work/compare.log"
check "compare image written" test -s "$work/compare.png"
check "compare of a glass scene gives no such warning" sh -c "! grep -q 'no transparent material' '$work/compare.err'"
"$illum" compare-transparency "$work/one-sphere.json" -o "$work/compare-opaque.png" \
    > "$work/compare-opaque.log" 2> "$work/compare-opaque.err"
check "compare of an opaque scene exits 0" test $? -eq 0
check "compare of an opaque scene says why both are the same" grep -qF \
    "illum: warning: $work/one-sphere.json has no transparent material (transparency > 0): refraction and the blend render the same image" \
    "$work/compare-opaque.err"

# The raster path, and the id/depth images of both paths.
for renderer in raycast raster; do
    "$illum" render "$scene" -o "$work/$renderer.png" --width 96 --height 54 --renderer $renderer \
        --ids "$work/$renderer-ids.exr" 2> "$work/$renderer.log"
    check "$renderer render exits 0" test $? -eq 0
    check "$renderer summary names the path" grep -q "^illum: $renderer," "$work/$renderer.log"
    check "$renderer ids written" test -s "$work/$renderer-ids.exr"
done
"$illum" render "$scene" -o "$work/screen.png" --width 96 --height 54 --renderer raster \
    --interpolation screen -q
check "screen interpolation render written" test -s "$work/screen.png"
"$illum" render "$glass" -o "$work/raster-glass.png" --renderer raster 2> "$work/raster-glass.log"
check "raster warns that it blends" grep -q "basic blend" "$work/raster-glass.log"

# What a scene needs and what it will cost.
"$illum" info "$glass" > "$work/info.txt"
check "info exits 0" test $? -eq 0
check "info lists transparency" grep -q "^transparency: 1 material (1 refracting: " "$work/info.txt"
check "info lists fog" grep -q "^fog: on" "$work/info.txt"
check "info estimates the cost" grep -qE "^expected cost at 64x48 on [0-9]+ threads? \(every core\): about .* ms" "$work/info.txt"
check "info measures the BVH build" grep -q "^BVH build: [0-9]* ms" "$work/info.txt"
check "info estimates the memory" grep -q "^memory: about [0-9.]* MB" "$work/info.txt"
check "info says the glass ball is a medium" grep -q "^thin sheets: none" "$work/info.txt"
check "info: no shadows by default" grep -q "^shadows: none" "$work/info.txt"

# Shadows: --shadows on counts shadow rays; the raster path refuses them by name.
"$illum" info "$scene" --shadows on > "$work/info-shadows.txt"
check "info lists the lights casting shadows" grep -q "^shadows: 3 lights cast them" "$work/info-shadows.txt"
check "info counts shadow rays per pixel" grep -q "^rays per pixel: .* shadow" "$work/info-shadows.txt"
"$illum" render "$scene" -o "$work/shadows.png" --width 96 --height 54 --shadows on 2> "$work/shadows.log"
check "shadowed render exits 0" test $? -eq 0
check "summary counts shadow rays" grep -q "secondary, .* shadow)" "$work/shadows.log"
check "shadows change the picture" sh -c "! cmp -s '$work/shadows.png' '$work/one.png'"
"$illum" render "$scene" -o "$work/raster-shadows.png" --width 96 --height 54 \
    --renderer raster --shadows on 2> "$work/raster-shadows.log"
check "raster refuses shadows" test $? -eq 1
check "raster names the light" grep -q "lights\[0\] casts shadows" "$work/raster-shadows.log"
check "raster writes nothing then" test ! -e "$work/raster-shadows.png"
cat > "$work/pane.json" <<'JSON'
{ "camera": {"eye": [0, 1, 5], "lookAt": [0, 0.5, 0], "width": 32, "height": 24},
  "materials": {"pane": {"transparency": 0.7, "refractiveIndex": 1.5}},
  "objects": [{"type": "quad", "material": "pane", "transform": {"rotate": [90, 0, 0]}},
              {"type": "box", "material": "pane", "transform": {"translate": [2, 0, 0]}}],
  "fog": {"density": 0.05} }
JSON
"$illum" info "$work/pane.json" > "$work/info-pane.txt"
check "info counts the open pane as a thin sheet" grep -q "^thin sheets: 2 triangles, 0 spheres" "$work/info-pane.txt"
"$illum" info "$scene" > "$work/info-default.txt"
check "info says no secondary rays for opaque scenes" grep -q "no secondary ray is traced" "$work/info-default.txt"

# illum check: missing references, then --update once, then passing; a reference of
# another picture fails with exit 1 and its own line; JUnit parsed back; the report.
checkdir="$work/check"
mkdir -p "$checkdir/scenes" "$checkdir/refs"
cp "$source/scenes/default.json" "$source/scenes/cornell-box.json" "$checkdir/scenes/"
ln -s "$source/scenes/meshes" "$checkdir/scenes/meshes"
echo '{"scenes": {"default": {"width": 48}, "cornell-box": {"width": 32}}}' > "$checkdir/refs/check.json"
"$illum" check "$checkdir/scenes" --references "$checkdir/refs" > "$checkdir/missing.log"
check "check without references exits 1" test $? -eq 1
check "check names the missing reference" grep -q "^missing reference *default .*--update" "$checkdir/missing.log"
"$illum" check "$checkdir/scenes" --references "$checkdir/refs" --update > "$checkdir/update.log"
check "check --update exits 0" test $? -eq 0
check "check --update adds both" test "$(grep -c '^added' "$checkdir/update.log")" -eq 2
"$illum" check "$checkdir/scenes" --references "$checkdir/refs" --update > "$checkdir/update2.log"
check "a second --update changes nothing" test "$(grep -c '^unchanged' "$checkdir/update2.log")" -eq 2
"$illum" check "$checkdir/scenes" --references "$checkdir/refs" -j 2 \
    --report "$checkdir/report" --junit "$checkdir/pass.xml" > "$checkdir/pass.log"
check "check passes after --update" test $? -eq 0
check "check prints the numbers" grep -q "^pass *default *RMSE 0.00000" "$checkdir/pass.log"
check "check writes the report" test -s "$checkdir/report/index.html"
"$illum" render "$checkdir/scenes/cornell-box.json" --width 48 --height 27 -q -o "$checkdir/refs/default.png"
"$illum" check "$checkdir/scenes" --references "$checkdir/refs" --junit "$checkdir/fail.xml" > "$checkdir/fail.log"
check "check of another picture exits 1" test $? -eq 1
check "check says FAIL" grep -q "^FAIL *default" "$checkdir/fail.log"
check "check still checks the other scene" grep -q "^pass *cornell-box" "$checkdir/fail.log"
check "FAIL names a fail limit it went over" grep -Eq "^FAIL *default .*  \((failpercent|hardfail|failrmse): " "$checkdir/fail.log"
"$illum" check "$checkdir/scenes" --references "$checkdir/refs" --failpercent 100 --failrmse 1e9 \
    --hardfail 0.1 --junit "$checkdir/hard.xml" > "$checkdir/hard.log"
check "FAIL over hardfail alone names it" grep -Eq "^FAIL *default .*  \(hardfail: max [0-9.]+ > 0\.1\)$" "$checkdir/hard.log"
check "JUnit's failure message names the limit" grep -Eq "<failure message=\"hardfail: max [0-9.]+ &gt; 0\.1\"" "$checkdir/hard.xml"
"$illum" check "$checkdir/scenes" --references "$checkdir/refs" --failpercent 100 --failrmse 1e9 \
    --warnpercent 100 --hardwarn 0.1 > "$checkdir/warn.log"
check "a warning alone exits 0" test $? -eq 0
check "warn names the warn limit" grep -Eq "^warn *default .*  \(hardwarn: max [0-9.]+ > 0\.1\)$" "$checkdir/warn.log"
if command -v python3 > /dev/null; then
    junit_counts() {  # tests failures errors, then the test case names
        python3 -c 'import sys, xml.etree.ElementTree as E
s = E.parse(sys.argv[1]).getroot().find("testsuite")
print(s.get("tests"), s.get("failures"), s.get("errors"), " ".join(sorted(c.get("name") for c in s.iter("testcase"))))' "$1"
    }
    check "JUnit of a pass parses back" test "$(junit_counts "$checkdir/pass.xml")" = "2 0 0 cornell-box default"
    check "JUnit of a failure parses back" test "$(junit_counts "$checkdir/fail.xml")" = "2 1 0 cornell-box default"
fi
"$illum" render "$checkdir/scenes/cornell-box.json" --width 20 --height 20 -q -o "$checkdir/refs/cornell-box.png"
printf 'not an image' > "$checkdir/refs/default.png"
"$illum" check "$checkdir/scenes" --references "$checkdir/refs" > "$checkdir/bad.log"
check "size mismatch and corrupt reference exit 1" test $? -eq 1
check "size mismatch has its line" grep -q "^size mismatch *cornell-box *render is 32x32 (check.json's width 32), reference 20x20$" "$checkdir/bad.log"
check "corrupt reference has its line" grep -q "^bad reference *default .*default.png" "$checkdir/bad.log"
# --width and --scale over check.json's widths: default's 48 again (the reference is
# good), cornell-box's 32 no longer; both sizes named, and where the render's came from.
"$illum" render "$checkdir/scenes/default.json" --width 48 --height 27 -q -o "$checkdir/refs/default.png"
"$illum" check "$checkdir/scenes" --references "$checkdir/refs" --width 48 > "$checkdir/width.log"
check "--width: a size mismatch exits 1" test $? -eq 1
check "--width over check.json's width" grep -q "^pass *default " "$checkdir/width.log"
check "--width mismatch names both sizes" grep -q "^size mismatch *cornell-box *render is 48x48 (--width 48), reference 20x20$" "$checkdir/width.log"
"$illum" check "$checkdir/scenes/default.json" --references "$checkdir/refs" --scale 0.05 > "$checkdir/scale.log"
check "--scale 0.05 of 960x540 is check.json's 48x27" grep -q "^pass *default *RMSE 0.00000" "$checkdir/scale.log"
"$illum" check "$checkdir/scenes/default.json" --references "$checkdir/refs" --scale 0.1 > "$checkdir/scale2.log"
check "--scale mismatch names both sizes" grep -q "^size mismatch *default *render is 96x54 (--scale 0.1), reference 48x27$" "$checkdir/scale2.log"
for refusal in "--width 0|--width: expected an integer in 1..16384, got '0'" "--width 16385|--width: expected an integer in 1..16384, got '16385'" \
        "--scale 0|--scale: expected a finite number > 0, got 0" "--scale -1|--scale: expected a finite number > 0, got -1" \
        "--scale nan|--scale: expected a finite number > 0, got nan" "--width 40 --scale 2|--width excludes --scale"; do
    flags=${refusal%%|*} text=${refusal#*|}
    # shellcheck disable=SC2086
    "$illum" check "$checkdir/scenes" --references "$checkdir/refs" $flags > /dev/null 2> "$checkdir/refused.log"
    check "check $flags refused" test $? -eq 1
    check "check $flags explained" grep -qF -- "$text" "$checkdir/refused.log"
done
"$illum" check "$checkdir/nothing.json" --references "$checkdir/refs" 2> "$checkdir/nothing.log"
check "check of a missing scene file exits 1" test $? -eq 1
check "check names the missing scene file" grep -q "nothing.json: no such scene file" "$checkdir/nothing.log"
"$illum" check "$checkdir/scenes" --references "$checkdir/refs" --failpercent 200 2> "$checkdir/percent.log"
check "check refuses a percentage over 100" grep -q "failpercent: expected a percentage" "$checkdir/percent.log"
# Instruction sets (engine/core/isa.h): --isa before or after the subcommand, for every
# command, over ILLUM_ISA; the images record it; bad names, from either, exit 1 naming
# the allowed ones. (An ISA the CPU lacks is refused the same way; untested on a CPU that
# has them all.)
"$illum" --isa sse4 render "$scene" -o "$work/sse4.png" --width 64 --height 36 2> "$work/sse4.log"
check "--isa sse4 renders" test $? -eq 0
check "--isa sse4 writes the image" test -s "$work/sse4.png"
"$illum" render "$scene" -o "$work/avx2.png" --width 64 --height 36 --isa avx2 -q
check "--isa after the subcommand" test $? -eq 0
if command -v oiiotool > /dev/null; then
    check "metadata records the ISA" sh -c "oiiotool --info -v '$work/sse4.png' | grep -q 'isa=sse4'"
fi
ILLUM_ISA=sse4 "$illum" --isa avx2 info "$scene" --width 32 --height 18 > "$work/isa-info.txt"
check "--isa overrides ILLUM_ISA" grep -q "^settings: .* isa=avx2" "$work/isa-info.txt"
ILLUM_ISA=sse4 "$illum" info "$scene" --width 32 --height 18 > "$work/env-info.txt"
check "ILLUM_ISA sets it" grep -q "^settings: .* isa=sse4" "$work/env-info.txt"
"$illum" --isa avx3 render "$scene" -o "$work/avx3.png" --width 8 --height 8 2> "$work/avx3.log"
check "unknown --isa exits 1" test $? -eq 1
check "unknown --isa explained" grep -q -- '--isa: unknown instruction set "avx3": expected avx512, avx2 or sse4' "$work/avx3.log"
check "unknown --isa writes nothing" test ! -e "$work/avx3.png"
ILLUM_ISA=sse42 "$illum" render "$scene" -o "$work/sse42.png" --width 8 --height 8 2> "$work/sse42.log"
check "unknown ILLUM_ISA exits 1" test $? -eq 1
check "unknown ILLUM_ISA explained" grep -q "ILLUM_ISA=sse42: unknown instruction set; expected avx512, avx2 or sse4" "$work/sse42.log"
ILLUM_ISA=sse42 "$illum" --isa sse4 render "$scene" -o "$work/sse42.png" --width 8 --height 8 -q
check "--isa overrides a bad ILLUM_ISA" test $? -eq 0

# Frames: --frames over a pattern and a list, --camera-path; each frame the same bytes as
# its scene rendered alone. Bad input exits 1, with a message, before any frame is written.
frames="$work/frames"
mkdir -p "$frames/shots" "$frames/out" "$frames/hand" "$frames/none"
case $illum in /*) illum_path=$illum ;; *) illum_path=$PWD/$illum ;; esac
# A scene on one line, as a camera path's frames are written (compact JSON, the camera's
# eye, lookAt, up and fovY as floats), so that a frame's scene can be written by hand:
# scene_line EYE FOVY.
scene_line() {
    printf '{"camera":{"eye":[%s],"lookAt":[0.0,0.5,0.0],"width":96,"height":54,"up":[0.0,1.0,0.0],"fovY":%s},"ambient":0.3,"lights":[{"type":"point","position":[2,4,3]}],"materials":{"red":{"diffuse":[0.7,0.1,0.1],"specular":0.5,"shininess":20}},"objects":[{"type":"checkerboard","size":[8,8],"materials":["red","default"]},{"type":"sphere","center":[0,0.5,0],"radius":0.5,"material":"red"}]}\n' "$1" "$2"
}
scene_line "0.0,1.0,5.0" 45.0 > "$frames/shots/f01.json"
scene_line "1.5,1.0,4.0" 45.0 > "$frames/shots/f02.json"
scene_line "-2.0,2.0,4.0" 60.0 > "$frames/shots/f03.json"
"$illum" render --frames "$frames/shots/f%02d.json:1..3" -o "$frames/out/p%d.png" --spp 4 \
    2> "$frames/pattern.log"
check "frames over a pattern exit 0" test $? -eq 0
check "a line per frame" test "$(grep -c '^illum: frame [1-3]/3 -> .*/out/p[1-3].png, [0-9.]* ms$' "$frames/pattern.log")" -eq 3
check "frames summary" grep -qE "^illum: 3 frames in [0-9.]+ s" "$frames/pattern.log"
for n in 1 2 3; do
    "$illum" render "$frames/shots/f0$n.json" -o "$frames/single$n.png" --spp 4 -q
    check "pattern frame $n: the same bytes as its scene alone" cmp -s "$frames/single$n.png" "$frames/out/p$n.png"
done
"$illum" render --frames "$frames/shots/f03.json" "$frames/shots/f01.json" --spp 4 \
    -o "$frames/out/l%03d.png" -q 2> "$frames/list.log"
check "frames over a list exit 0" test $? -eq 0
check "-q prints no frame lines" test ! -s "$frames/list.log"
check "list frame 1: the first file" cmp -s "$frames/single3.png" "$frames/out/l001.png"
check "list frame 2: the second file" cmp -s "$frames/single1.png" "$frames/out/l002.png"
# A camera path of 3 frames: the middle one halfway between the keys, fovY from the
# scene at the first key; each as its camera written by hand into the scene.
scene_line "0.0,0.0,9.0" 40.0 > "$frames/scene.json"
echo '{"frames": 3, "keys": [{"eye": [0, 1, 5], "lookAt": [0, 0.5, 0]},
                             {"eye": [2, 1, 5], "lookAt": [0, 0.5, 0], "fovY": 50}]}' > "$frames/path.json"
(cd "$frames" && "$illum_path" render scene.json --camera-path path.json -o out/c%d.png -q)
check "camera path exits 0" test $? -eq 0
n=1
for camera in "0.0,1.0,5.0 40.0" "1.0,1.0,5.0 45.0" "2.0,1.0,5.0 50.0"; do
    scene_line $camera > "$frames/hand/scene.json"
    (cd "$frames/hand" && "$illum_path" render scene.json -o "../single-c$n.png" -q)
    check "camera path frame $n: the same bytes as its camera written by hand" \
        cmp -s "$frames/single-c$n.png" "$frames/out/c$n.png"
    n=$((n + 1))
done
check "camera path frames differ" sh -c "! cmp -s '$frames/out/c1.png' '$frames/out/c2.png'"
# The pattern's folders are made, once everything is checked; one that cannot be is
# refused before any work, naming it.
(cd "$frames" && "$illum_path" render scene.json --camera-path path.json -o new/sub/c%d.png -q)
check "frames make their folder" cmp -s "$frames/out/c3.png" "$frames/new/sub/c3.png"
echo "a file" > "$frames/blocked"
"$illum" render "$frames/scene.json" --camera-path "$frames/path.json" \
    -o "$frames/blocked/sub/c%d.png" -q 2> "$frames/blocked.log"
check "a folder that cannot be made exits 1" test $? -eq 1
check "a folder that cannot be made is named" grep -qF "$frames/blocked/sub: cannot write: '$frames/blocked' is not a folder" "$frames/blocked.log"
(cd "$frames" && "$illum_path" render "$bad" --camera-path path.json -o later/c%d.png -q 2> /dev/null)
check "a bad scene makes no folder" test ! -e "$frames/later"
expect_refusal() {  # expect_refusal NAME TEXT ARGS...: exit 1, TEXT in the message, no file
    local name=$1 text=$2; shift 2
    "$illum" render "$@" 2> "$frames/refused.log"
    check "$name exits 1" test $? -eq 1
    check "$name explained" grep -qF -- "$text" "$frames/refused.log"
    check "$name writes nothing" test -z "$(ls -A "$frames/none")"
}
shots="$frames/shots"
expect_refusal "several frames to one file" "needs a %d or %0Nd for the frame number: 2 frames" \
    --frames "$shots/f01.json" "$shots/f02.json" -o "$frames/none/x.png"
expect_refusal "two frames to the same file" "frames 1 and 2 (of 3) would both write $frames/none/d1.png" \
    --frames "$shots/f01.json" "$shots/f%02d.json:1..2" -o "$frames/none/d%d.png"
expect_refusal "a scene and --frames" "give either a scene file or --frames, not both" \
    "$shots/f01.json" --frames "$shots/f02.json" -o "$frames/none/x%d.png"
expect_refusal "neither a scene nor --frames" "render: give a scene file, or --frames SPEC..." \
    -o "$frames/none/x.png"
expect_refusal "a pattern without its range" "has a frame number (%d) but no range" \
    --frames "$shots/f%02d.json" -o "$frames/none/x%d.png"
expect_refusal "--ids with frames" "--ids: not with --frames" \
    --frames "$shots/f01.json" -o "$frames/none/x%d.png" --ids "$frames/none/ids.exr"
expect_refusal "a bad frame among good ones" "negative_shininess.json: materials" \
    --frames "$shots/f01.json" "$bad" -o "$frames/none/x%d.png"
expect_refusal "a raster frame it cannot draw" "strip-soft-shadow.json: lights[0] is a strip light" \
    --frames "$shots/f01.json" "$strips" -o "$frames/none/x%d.png" --renderer raster
echo '{"frames": 3, "keys": [{"eye": [0, 1, 5], "lookAt": [0, 0.5, 0]},
                             {"eye": [2, 1], "lookAt": [0, 0.5, 0]}]}' > "$frames/bad-path.json"
expect_refusal "a bad camera path field" "bad-path.json: keys[1].eye: expected [x, y, z] of finite numbers, got [2,1]" \
    "$frames/scene.json" --camera-path "$frames/bad-path.json" -o "$frames/none/x%d.png"

# Quick look: a model file with no scene file (docs/scene-format.md, Quick look). Every
# model in scenes/meshes renders with finite pixels and the model, not the background,
# at the centre; a turntable writes its frames and a contact sheet, the same bytes at any
# thread count, frame 1 the same as the quick look alone; bad uses are refused before
# any output.
quick="$work/quick"
mkdir -p "$quick/none"  # t1/ and t2/ the turntables make
# The sum of the channels' means over a patch WxH+X+Y of an image.
patch_sum() { oiiotool "$1" --cut "$2" --printstats 2> /dev/null | awk '/Stats Avg:/ {print $3 + $4 + $5}'; }
models=$(cd "$source/scenes/meshes" && find . -name '*.obj' -o -name '*.obj.gz' | sort)
check "scenes/meshes has models" test -n "$models"
for model in $models; do
    name=$(echo "$model" | tr '/.' '__')
    "$illum" render "$source/scenes/meshes/$model" -o "$quick/$name.exr" --width 160 --height 120 \
        2> "$quick/$name.log"
    check "quick look of $model exits 0" test $? -eq 0
    check "quick look of $model: no non-finite pixels" sh -c "! grep -q non-finite '$quick/$name.log'"
    if command -v oiiotool > /dev/null; then
        check "quick look of $model: finite floats" sh -c \
            "oiiotool '$quick/$name.exr' --printstats | grep -q 'NanCount: 0 0 0' && oiiotool '$quick/$name.exr' --printstats | grep -q 'InfCount: 0 0 0'"
        centre=$(patch_sum "$quick/$name.exr" 4x4+78+58) corner=$(patch_sum "$quick/$name.exr" 4x4+0+0)
        check "quick look of $model: the model at the centre, not the background" \
            awk -v a="$centre" -v b="$corner" 'BEGIN { d = a - b; exit !(a != "" && (d > 0.01 || d < -0.01)) }'
    fi
done
teapot="$source/scenes/meshes/teapot/teapot.obj"
"$illum" render "$teapot" -o "$quick/teapot.png" 2> "$quick/teapot.log"
check "quick look at its default size" grep -q "640x480" "$quick/teapot.log"
"$illum" render "$teapot" -o "$quick/teapot-w.png" --width 200 2> "$quick/teapot-w.log"
check "quick look: --width alone keeps 4:3" grep -q "200x150" "$quick/teapot-w.log"
"$illum" render "$teapot" -o "$quick/teapot-1.png" --width 80 --height 60 --threads 1 -q
"$illum" render "$teapot" -o "$quick/teapot-2.png" --width 80 --height 60 --threads 2 -q
check "quick look: same bytes at 1 and 2 threads" cmp -s "$quick/teapot-1.png" "$quick/teapot-2.png"
"$illum" info "$source/scenes/meshes/bunny/stanford-bunny.obj.gz" > "$quick/info.txt" 2>&1
check "info of a model exits 0" test $? -eq 0
check "info of a model counts its triangles and the floor's" grep -q "geometry: .* triangles in 2 meshes" "$quick/info.txt"
for threads in 1 2; do
    "$illum" render "$teapot" --turntable 5 -o "$quick/t$threads/t%02d.png" --width 80 --height 60 \
        --threads $threads 2> "$quick/turn$threads.log"
    check "turntable at $threads threads exits 0" test $? -eq 0
done
check "turntable writes its 5 frames and a contact sheet" \
    test "$(ls "$quick/t1" | tr '\n' ' ')" = "contact-sheet.png t01.png t02.png t03.png t04.png t05.png "
check "a line per turntable frame" test "$(grep -c '^illum: frame [1-5]/5 -> .*/t1/t0[1-5].png' "$quick/turn1.log")" -eq 5
check "turntable names its contact sheet" grep -q "^illum: contact sheet -> .*/t1/contact-sheet.png" "$quick/turn1.log"
for f in t01 t02 t03 t04 t05 contact-sheet; do
    check "turntable $f: the same bytes at 1 and 2 threads" cmp -s "$quick/t1/$f.png" "$quick/t2/$f.png"
done
check "turntable frame 1 is the quick look alone" cmp -s "$quick/teapot-1.png" "$quick/t1/t01.png"
check "turntable frames differ" sh -c "! cmp -s '$quick/t1/t01.png' '$quick/t1/t02.png'"
if command -v oiiotool > /dev/null; then
    check "contact sheet wider than a frame" sh -c "oiiotool --info '$quick/t1/contact-sheet.png' | grep -Eq ' ([2-9][0-9][0-9]|[0-9]{4,}) x '"
fi
"$illum" render "$teapot" --turntable 1 -o "$quick/one.png" --contact-sheet "$quick/sheet.jpg" \
    --width 40 --height 30 -q
check "turntable of one frame, contact sheet named" test -s "$quick/one.png" -a -s "$quick/sheet.jpg"
expect_quick_refusal() {  # NAME TEXT ARGS...: exit 1, TEXT on stderr, nothing written
    local name=$1 text=$2; shift 2
    "$illum" "$@" 2> "$quick/refused.log"
    check "$name exits 1" test $? -eq 1
    check "$name explained" grep -qF -- "$text" "$quick/refused.log"
    check "$name writes nothing" test -z "$(ls -A "$quick/none")"
}
none="$quick/none"
expect_quick_refusal "--turntable 0" "--turntable: expected a frame count in 1..360, got 0" \
    render "$teapot" --turntable 0 -o "$none/t%d.png"
expect_quick_refusal "--turntable 361" "--turntable: expected a frame count in 1..360, got 361" \
    render "$teapot" --turntable 361 -o "$none/t%d.png"
expect_quick_refusal "--camera on an OBJ" "--camera: chooses a glTF file's camera; '$teapot' is an OBJ" \
    render "$teapot" --camera 0 -o "$none/x.png"
expect_quick_refusal "info --camera on an OBJ" "is an OBJ, which has none" \
    info "$teapot" --camera main
expect_quick_refusal "--camera on a scene file" "--camera: chooses a glTF file's camera; '$scene' is a scene file" \
    render "$scene" --camera 0 -o "$none/x.png"
expect_quick_refusal "--quick-look on a scene file" "--quick-look: for a model file" \
    render "$scene" --quick-look -o "$none/x.png"
expect_quick_refusal "--turntable on a scene file" "--turntable: needs a model file" \
    render "$scene" --turntable 3 -o "$none/t%d.png"
expect_quick_refusal "--turntable with --camera-path" "--turntable: not with --camera-path" \
    render "$teapot" --turntable 3 --camera-path "$frames/path.json" -o "$none/t%d.png"
expect_quick_refusal "--camera-path on a model" "--camera-path: needs a scene file (JSON)" \
    render "$teapot" --camera-path "$frames/path.json" -o "$none/t%d.png"
expect_quick_refusal "--contact-sheet without --turntable" "--contact-sheet: only with --turntable" \
    render "$teapot" --contact-sheet "$none/c.png" -o "$none/x.png"
expect_quick_refusal "a turntable's frames to one file" "needs a %d or %0Nd for the frame number: 3 frames" \
    render "$teapot" --turntable 3 -o "$none/x.png"
# The camera flags (settings-table entries --eye, --look-at, --fov; the quick look's
# --azimuth, --elevation, --distance): they move the camera, and bad values are refused.
"$illum" render "$teapot" -o "$quick/az0.png" --width 80 --height 60 --azimuth 0 -q
"$illum" render "$teapot" -o "$quick/az90.png" --width 80 --height 60 --azimuth 90 -q
check "--azimuth turns the quick look's camera" sh -c "! cmp -s '$quick/az0.png' '$quick/az90.png'"
"$illum" render "$scene" -o "$quick/eye.png" --width 80 --eye 0,3,9 --fov 30 -q
check "--eye and --fov on a scene file render" test -s "$quick/eye.png"
"$illum" info "$scene" --eye 0,3,9 --look-at 0,1,0 --fov 30 > "$quick/eye-info.txt" 2>&1
check "the summary carries --eye, --look-at, --fov" grep -q "eye=0,3,9 lookAt=0,1,0 fovY=30" "$quick/eye-info.txt"
expect_quick_refusal "--eye with two numbers" "--eye: expected three numbers X,Y,Z, got '1,2'" \
    render "$teapot" --eye 1,2 -o "$none/x.png"
expect_quick_refusal "--look-at not a number" "--look-at: expected three numbers X,Y,Z, got '1,a,2'" \
    render "$scene" --look-at 1,a,2 -o "$none/x.png"
expect_quick_refusal "--fov 180" "--fov: expected a number in (0, 180), got '180'" \
    render "$teapot" --fov 180 -o "$none/x.png"
expect_quick_refusal "--look-at at the eye" "--look-at: must differ from the eye" \
    render "$scene" --eye 1,2,3 --look-at 1,2,3 -o "$none/x.png"
expect_quick_refusal "--azimuth on a scene file" "--azimuth: for a model file's quick look" \
    render "$scene" --azimuth 10 -o "$none/x.png"
expect_quick_refusal "--elevation 90" "--elevation" \
    render "$teapot" --elevation 90 -o "$none/x.png"
expect_quick_refusal "--distance 0" "--distance" \
    render "$teapot" --distance 0 -o "$none/x.png"
expect_quick_refusal "a contact sheet over a frame" "is frame 2's output too" \
    render "$teapot" --turntable 3 -o "$none/t%d.png" --contact-sheet "$none/t2.png"
expect_quick_refusal "a missing model" "no/such/model.obj: cannot open the model file" \
    render "$source/no/such/model.obj" -o "$none/x.png"

# Blender's glass: a closed ball of transmission without a volume is a thin sheet, with
# a warning naming --gltf-volume closed, which makes it a medium that refracts.
ball="$source/tests/data/gltf/glass_ball.gltf"
"$illum" info "$ball" > "$quick/ball-info.txt" 2> "$quick/ball-info.log"
check "glass ball: thin by default, warned of" grep -q "nodes\[0\]: closed, with KHR_materials_transmission.*--gltf-volume closed reads closed meshes as media" "$quick/ball-info.log"
check "glass ball: info calls it thin, not refracting" grep -q "^transparency: 1 material (0 refracting; 1 thin, bending nothing: glass_ball.gltf:glass)" "$quick/ball-info.txt"
"$illum" info "$ball" --gltf-volume closed > "$quick/ball-closed.txt" 2> "$quick/ball-closed.log"
check "glass ball closed: no warning" test ! -s "$quick/ball-closed.log"
check "glass ball closed: info says it refracts" grep -q "^transparency: 1 material (1 refracting: glass_ball.gltf:glass)" "$quick/ball-closed.txt"
"$illum" render "$ball" -o "$quick/ball-spec.png" --width 80 --height 60 -q 2> /dev/null
"$illum" render "$ball" -o "$quick/ball-closed.png" --width 80 --height 60 -q --gltf-volume closed
check "glass ball: the medium changes the image" sh -c "! cmp -s '$quick/ball-spec.png' '$quick/ball-closed.png'"
"$illum" render "$ball" -o "$quick/ball-explicit.png" --width 80 --height 60 -q --gltf-volume spec 2> /dev/null
check "glass ball: spec is the default" cmp -s "$quick/ball-spec.png" "$quick/ball-explicit.png"
"$illum" export "$ball" --gltf-volume closed -o "$quick/ball.glb" 2> /dev/null
check "export takes --gltf-volume" test -s "$quick/ball.glb"
"$illum" compare-transparency "$ball" --gltf-volume closed -o "$quick/ball-ct.png" --width 40 --height 30 -q
check "compare-transparency takes --gltf-volume" test -s "$quick/ball-ct.png"
expect_quick_refusal "--gltf-volume foo" "--gltf-volume: expected spec or closed, got 'foo'" \
    render "$ball" --gltf-volume foo -o "$none/x.png"
expect_quick_refusal "--gltf-volume on a scene file" "--gltf-volume: for a glTF file given as the scene" \
    render "$scene" --gltf-volume closed -o "$none/x.png"
expect_quick_refusal "--gltf-volume on an OBJ" "--gltf-volume: for a glTF file (.gltf, .glb); '$teapot' is an OBJ" \
    info "$teapot" --gltf-volume closed
echo '{"camera": {"eye": [0, 0, 5], "lookAt": [0, 0, 0]},
       "objects": [{"type": "gltf", "file": "'"$ball"'", "volume": "solid"}]}' > "$quick/solid.json"
expect_quick_refusal "volume solid" "objects[0].volume: unknown glTF volume rule 'solid'; expected one of: spec, closed" \
    info "$quick/solid.json"
# A whole-scene glTF has shadows on (its own lights here); --shadows off wins.
"$illum" info "$source/tests/data/gltf/quad.gltf" > "$quick/quad-info.txt"
check "a whole-scene glTF casts shadows" grep -q "^shadows: 1 light casts them" "$quick/quad-info.txt"
"$illum" info "$source/tests/data/gltf/quad.gltf" --shadows off > "$quick/quad-off.txt"
check "--shadows off turns a glTF's shadows off" grep -q "^shadows: none" "$quick/quad-off.txt"

# A birefringent crystal: the same bytes at any thread count, named in the feature
# report, its three keys checked, and export's warning about a turned axis.
calcite="$source/scenes/calcite.json"
"$illum" render "$calcite" -o "$work/calcite1.png" --width 120 --height 90 --threads 1 -q
"$illum" render "$calcite" -o "$work/calcite2.png" --width 120 --height 90 --threads 2 -q
check "calcite: same bytes at 1 and 2 threads" cmp -s "$work/calcite1.png" "$work/calcite2.png"
"$illum" info "$calcite" > "$work/calcite-info.txt"
check "info counts the birefringent material" grep -q "1 birefringent: two rays into each" "$work/calcite-info.txt"
"$illum" render "$source/tests/bad_scenes/crystal_missing_axis.json" -o "$work/crystal.png" 2> "$work/crystal.log"
check "a crystal without its axis exits 1" test $? -eq 1
check "a crystal without its axis names the field" grep -q "materials.calcite.opticAxis" "$work/crystal.log"
check "a crystal without its axis writes nothing" test ! -e "$work/crystal.png"
"$illum" export "$calcite" -o "$work/calcite.gltf" 2> "$work/calcite-export.log"
check "export of a turned crystal exits 0" test $? -eq 0
check "export warns about the turned axis" grep -q "1 object turns a birefringent material's optic axis" "$work/calcite-export.log"

# Halftone and dithering (docs/scene-format.md, Halftone): only the levels, the same bytes at
# any thread count, 256 levels the ordinary image, the settings in the metadata, bad
# options named; `illum halftone` on files; the sweep keys.
ht="$work/halftone" && mkdir -p "$ht"
"$illum" render "$scene" -o "$ht/plain.png" --width 96 --height 54 -q
for method in dots bayer floyd-steinberg blue-noise; do
    "$illum" render "$scene" -o "$ht/$method-1.png" --width 96 --height 54 --threads 1 -q \
        --halftone "$method"
    check "halftone $method exits 0" test $? -eq 0
    "$illum" render "$scene" -o "$ht/$method-2.png" --width 96 --height 54 --threads 2 -q \
        --halftone "$method"
    check "halftone $method: same bytes at 1 and 2 threads" cmp -s "$ht/$method-1.png" "$ht/$method-2.png"
    # Black and white are tones: halftoning the output again changes no pixel.
    "$illum" halftone "$ht/$method-1.png" "$ht/$method-again.png" --halftone "$method" -q
    check "illum halftone $method exits 0" test $? -eq 0
    "$illum" render "$scene" -o "$ht/$method-256.png" --width 96 --height 54 -q \
        --halftone "$method" --levels 256
    if command -v idiff > /dev/null; then
        check "halftone $method holds only black and white" \
            idiff -q -fail 0 -warn 0 "$ht/$method-1.png" "$ht/$method-again.png"
        check "halftone $method differs from the render" \
            sh -c "! idiff -q -fail 0 -warn 0 '$ht/plain.png' '$ht/$method-1.png' > /dev/null"
        check "halftone $method with 256 levels is the ordinary image" \
            idiff -q -fail 0 -warn 0 "$ht/plain.png" "$ht/$method-256.png"
    fi
done
if command -v oiiotool > /dev/null; then
    "$illum" render "$scene" -o "$ht/meta.png" --width 32 --height 18 -q --halftone bayer \
        --levels 4 --halftone-matrix 4 --halftone-grey
    check "halftone in the metadata" sh -c "oiiotool --info -v '$ht/meta.png' | grep -q 'halftone=bayer levels=4 matrix=4 channels=grey'"
    "$illum" halftone "$ht/plain.png" "$ht/meta2.png" --halftone dots --halftone-cell 8 -q
    check "illum halftone keeps the render's metadata" sh -c "oiiotool --info -v '$ht/meta2.png' | grep -q 'illum:sceneHash'"
    check "illum halftone adds its settings" sh -c "oiiotool --info -v '$ht/meta2.png' | grep -q 'halftone=dots levels=2 cell=8 angle=45 channels=rgb'"
fi
"$illum" render "$scene" -o "$ht/tones.exr" --width 32 --height 18 -q --halftone floyd-steinberg
check "halftone to EXR exits 0" test $? -eq 0
"$illum" halftone "$ht/tones.exr" "$ht/tones-again.exr" --halftone floyd-steinberg -q
if command -v idiff > /dev/null; then
    check "an EXR's tones are tones" idiff -q -fail 0 -warn 0 "$ht/tones.exr" "$ht/tones-again.exr"
fi
expect_halftone_refusal() {  # NAME MESSAGE ARGS...
    local name=$1 message=$2; shift 2
    rm -f "$ht/bad.png"
    "$illum" render "$scene" -o "$ht/bad.png" --width 16 --height 16 "$@" 2> "$ht/bad.log"
    check "$name refused" test $? -eq 1
    check "$name explained" grep -qF -- "$message" "$ht/bad.log"
    check "$name writes nothing" test ! -e "$ht/bad.png"
}
expect_halftone_refusal "one level" "--levels: expected an integer from 2 to 65536, got '1'" \
    --halftone bayer --levels 1
expect_halftone_refusal "levels not a number" "--levels: expected an integer from 2 to 65536, got 'two'" \
    --halftone bayer --levels two
expect_halftone_refusal "an unknown method" "--halftone: unknown method 'stipple'; expected off, dots, bayer, floyd-steinberg, blue-noise" \
    --halftone stipple
expect_halftone_refusal "levels without a method" "--levels: needs --halftone METHOD" --levels 4
expect_halftone_refusal "a cell for bayer" "--halftone-cell: only with --halftone dots, not bayer" \
    --halftone bayer --halftone-cell 4
expect_halftone_refusal "a large cell" "--halftone-cell: expected an integer from 2 to 32, got '64'" \
    --halftone dots --halftone-cell 64
expect_halftone_refusal "a matrix of 6" "--halftone-matrix: expected 2, 4, 8 or 16, got '6'" \
    --halftone bayer --halftone-matrix 6
expect_halftone_refusal "an angle out of range" "--halftone-angle: expected degrees in [-360, 360], got '720'" \
    --halftone dots --halftone-angle 720
"$illum" halftone "$source/no/such.png" "$ht/x.png" --halftone dots 2> "$ht/missing.log"
check "illum halftone of a missing file refused" test $? -eq 1
check "illum halftone names the missing file" grep -q "no/such.png" "$ht/missing.log"
"$illum" halftone "$ht/plain.png" "$ht/x.png" 2> /dev/null
check "illum halftone needs --halftone" test $? -ne 0
"$illum" sweep "$scene" --vary halftone=off,bayer,blue-noise --vary levels=2,4 --reference spp=1 \
    --width 32 --height 18 --runs 1 -o "$ht/sweep" 2> /dev/null > /dev/null
check "sweep over halftone keys" grep -q "halftone=blue-noise levels=4" "$ht/sweep/sweep.md"
"$illum" sweep "$scene" --vary halftone-matrix=3 --reference spp=1 -o "$ht/sweep-bad" 2> "$ht/sweep-bad.log"
check "sweep halftone key checked" grep -q "halftone-matrix: expected 2, 4, 8 or 16, got '3'" "$ht/sweep-bad.log"

# Help explains every flag.
"$illum" --help > "$work/help.txt"
check "illum --help" grep -q "render" "$work/help.txt"
check "illum --help lists --isa" grep -q -- "--isa" "$work/help.txt"
"$illum" render --help > "$work/render-help.txt"
"$illum" check --help > "$work/check-help.txt"
for flag in --references --update --report --junit --fail --failpercent --hardfail --failrmse \
            --warn --warnpercent --hardwarn --jobs --threads --reference-format; do
    check "check --help lists $flag" grep -q -- "$flag" "$work/check-help.txt"
done
for flag in --width --height --spp --threads --shading --specular --transparency \
            --max-depth --diagnostics --renderer --interpolation --ids --bit-depth --bvh \
            --output --frames --camera-path --turntable --contact-sheet --camera --quick-look \
            --halftone --levels --halftone-cell --halftone-angle --halftone-matrix --halftone-grey; do
    check "render --help lists $flag" grep -q -- "$flag" "$work/render-help.txt"
done

# One settings table: every command that renders takes every override, with the same
# errors; the command line's own errors are "illum: error: ..." with exit status 1.
for command in render info compare-transparency sweep check; do
    case $command in
        sweep) args=("$scene" --vary spp=1 --reference spp=1 -o "$work/table-sweep") ;;
        check) args=("$scene" --references "$work/table-refs") ;;
        info) args=("$scene") ;;
        *) args=("$scene" -o "$work/table-$command.png") ;;
    esac
    "$illum" "$command" --help > "$work/table-help.txt"
    for flag in --width --spp --shading --specular --transparency --max-depth --bvh \
                --shadows --fresnel --adc-bailout --renderer --interpolation \
                --sphere-segments --light-samples --light-error-target --threads; do
        check "$command --help lists $flag" grep -q -- "$flag" "$work/table-help.txt"
    done
    if [ "$command" != check ]; then  # check's own --width and --scale size its renders
        check "$command --help lists --height" grep -q -- "--height" "$work/table-help.txt"
    fi
    "$illum" "$command" "${args[@]}" --width abc > "$work/table.out" 2> "$work/table.log"
    check "$command --width abc exits 1" test $? -eq 1
    check "$command --width abc explained" grep -q "^illum: error: --width: expected an integer in 1..16384, got 'abc'" "$work/table.log"
    "$illum" "$command" "${args[@]}" --shading smooth 2> "$work/table.log" > /dev/null
    check "$command --shading smooth exits 1" test $? -eq 1
    check "$command --shading smooth explained" grep -q "^illum: error: --shading: expected one of: flat, gouraud, fast-phong, phong, got 'smooth'" "$work/table.log"
    "$illum" "$command" "${args[@]}" --no-such-flag 2> "$work/table.log" > /dev/null
    check "$command unknown flag exits 1" test $? -eq 1
    check "$command unknown flag explained" grep -q "^illum: error: .*--no-such-flag" "$work/table.log"
done
# The commands that render nothing: their own errors too.
"$illum" export "$scene" -o "$work/x.glb" --no-such-flag 2> "$work/own.log" > /dev/null
check "export unknown flag exits 1" test $? -eq 1
check "export unknown flag explained" grep -q "^illum: error: .*--no-such-flag" "$work/own.log"
"$illum" halftone "$work/one.png" "$work/x.png" --halftone bayer --no-such-flag 2> "$work/own.log"
check "halftone unknown flag exits 1" test $? -eq 1
check "halftone unknown flag explained" grep -q "^illum: error: .*--no-such-flag" "$work/own.log"
"$illum" halftone "$work/one.png" "$work/ht.png" --halftone bayer --levels x 2> "$work/own.log"
check "halftone --levels x exits 1" test $? -eq 1
check "halftone --levels x explained" grep -q "^illum: error: --levels" "$work/own.log"
"$illum" render "$scene" 2> "$work/no-output.log"
check "a missing -o exits 1" test $? -eq 1
check "a missing -o explained" grep -q "^illum: error: --output is required" "$work/no-output.log"
"$illum" 2> "$work/no-command.log"
check "no subcommand exits 1" test $? -eq 1
check "no subcommand explained" grep -q "^illum: error: " "$work/no-command.log"
# A misspelt flag or command: the nearest one suggested, the program's flags too.
"$illum" render "$scene" --widht 64 -o "$work/typo.png" 2> "$work/typo.log"
check "a misspelt flag exits 1" test $? -eq 1
check "a misspelt flag gets its suggestion" grep -q "^illum: error: .*--widht (did you mean '--width'?)$" "$work/typo.log"
check "a misspelt flag writes nothing" test ! -e "$work/typo.png"
"$illum" info "$scene" --treads 1 2> "$work/typo.log"
check "info's misspelt flag gets its suggestion" grep -q "(did you mean '--threads'?)$" "$work/typo.log"
"$illum" rendr "$scene" 2> "$work/typo.log"
check "a misspelt command gets its suggestion" grep -q "^illum: error: .*(did you mean 'render'?)$" "$work/typo.log"
"$illum" render "$scene" --zzzzzz -o "$work/typo.png" 2> "$work/typo.log"
check "a flag like no other gets no suggestion" sh -c "! grep -q 'did you mean' '$work/typo.log'"
"$illum" render --help > /dev/null
check "--help exits 0" test $? -eq 0
"$illum" info "$scene" --threads 1 --width 64 --transparency blend --fresnel exact > "$work/info-one.txt"
check "info takes --threads, --transparency and --fresnel" test $? -eq 0
check "info says how many threads its estimate is for" grep -q "^expected cost at 64x36 on 1 thread: about" "$work/info-one.txt"
check "info's settings carry the overrides" grep -q "^settings: .*transparency=blend .*fresnel=exact" "$work/info-one.txt"
# illum check takes the render overrides: a reference made with one renders alike with it,
# and fails without it.
mkdir -p "$work/override-refs"
"$illum" check "$scene" --references "$work/override-refs" --update --width 48 --shading flat > /dev/null
"$illum" check "$scene" --references "$work/override-refs" --width 48 --shading flat > "$work/override-check.log"
check "check with the same override passes" test $? -eq 0
"$illum" check "$scene" --references "$work/override-refs" --width 48 > "$work/override-check.log"
check "check without the override fails" test $? -eq 1
"$illum" check "$scene" --references "$work/override-refs" --width 48 --shadows on --renderer raster > "$work/override-check.log"
check "check renders through the raster path when asked" grep -q "bad scene .*the raster path draws none" "$work/override-check.log"

"$illum" compare-transparency "$scene" -o "$work/ct.png" --transparency blend 2> "$work/ct.log"
check "compare-transparency refuses --transparency" grep -q "^illum: error: --transparency: compare-transparency renders both models" "$work/ct.log"
"$illum" compare-transparency "$scene" -o "$work/ct.png" --renderer raster 2> "$work/ct.log"
check "compare-transparency refuses the raster path" grep -q "^illum: error: --renderer raster: compare-transparency" "$work/ct.log"

# --width or --height alone keeps the scene's aspect ratio (960x540 for the default).
"$illum" render "$scene" -o "$work/aspect.png" --width 480 --spp 1 2> "$work/aspect.log"
check "--width alone keeps the aspect" grep -q "480x270" "$work/aspect.log"
"$illum" render "$scene" -o "$work/aspect.png" --height 100 --spp 1 2> "$work/aspect.log"
check "--height alone keeps the aspect" grep -q "178x100" "$work/aspect.log"
"$illum" render "$scene" -o "$work/aspect.png" --width 64 --height 64 --spp 1 2> "$work/aspect.log"
check "both sides as given" grep -q "64x64" "$work/aspect.log"
"$illum" sweep "$scene" --vary width=48,96 --reference width=96 --runs 1 -o "$work/aspect-sweep" > /dev/null 2>&1
check "the sweep takes a width alone" grep -q "width=48" "$work/aspect-sweep/sweep.md"
"$illum" sweep "$scene" --vary no-such-key=1 --reference spp=1 -o "$work/bad-key" 2> "$work/bad-key.log"
check "an unknown sweep key lists the table's" grep -q "unknown sweep key 'no-such-key'; expected one of: renderer, interpolation, width, height, spp" "$work/bad-key.log"

# Exposure and tone mapping (docs/scene-format.md, "Exposure and tone mapping"): clip at
# exposure 0 is the default's bytes; a curve changes a PNG and leaves an EXR's pixels;
# each stop doubles an EXR; auto prints a value that, given back, gives the same bytes,
# in a render and in frames alike; bad values exit 1 naming the flag, key or sweep key.
tone="$work/tone"
mkdir -p "$tone"
small=(--width 48 --spp 1)
"$illum" render "$scene" -o "$tone/plain.png" "${small[@]}" -q
"$illum" render "$scene" -o "$tone/clip.png" "${small[@]}" --tone-map clip --exposure 0 -q
check "clip at exposure 0 is the default's bytes" cmp -s "$tone/plain.png" "$tone/clip.png"
"$illum" render "$scene" -o "$tone/aces.png" "${small[@]}" --tone-map aces -q
check "aces changes the PNG" sh -c "! cmp -s '$tone/plain.png' '$tone/aces.png'"
if command -v oiiotool > /dev/null; then
    check "the metadata names the curve" sh -c "oiiotool --info -v '$tone/aces.png' | grep -q 'toneMap=aces'"
    "$illum" render "$scene" -o "$tone/plain.exr" "${small[@]}" -q
    "$illum" render "$scene" -o "$tone/aces.exr" "${small[@]}" --tone-map pbr-neutral -q
    check "a tone curve leaves the EXR's pixels" sh -c "oiiotool '$tone/plain.exr' '$tone/aces.exr' --diff --fail 0 > /dev/null"
    "$illum" render "$scene" -o "$tone/up2.exr" "${small[@]}" --exposure 2 -q
    check "two stops multiply the EXR by 4" sh -c "oiiotool '$tone/plain.exr' --mulc 4 '$tone/up2.exr' --diff --fail 0 > /dev/null"
fi
"$illum" render "$scene" -o "$tone/auto.png" "${small[@]}" --exposure auto 2> "$tone/auto.log"
check "auto exposure exits 0" test $? -eq 0
stops=$(sed -n 's/^illum: .*auto.png: auto exposure \(-\{0,1\}[0-9.]*\) stops (--exposure .* fixes it)$/\1/p' "$tone/auto.log")
check "auto exposure prints its stops" test -n "$stops"
"$illum" render "$scene" -o "$tone/fixed.png" "${small[@]}" --exposure "$stops" -q
check "the printed exposure gives the same bytes" cmp -s "$tone/auto.png" "$tone/fixed.png"
"$illum" render "$scene" -o "$tone/auto-flag.png" "${small[@]}" --auto-exposure -q
check "--auto-exposure is --exposure auto" cmp -s "$tone/auto.png" "$tone/auto-flag.png"
"$illum" render "$scene" -o "$tone/x.png" "${small[@]}" --auto-exposure --exposure 1 2> "$tone/bad.log"
check "--auto-exposure with --exposure exits 1" test $? -eq 1
check "--auto-exposure with --exposure explained" grep -q "^illum: error: --exposure excludes --auto-exposure" "$tone/bad.log"
"$illum" render --frames "$frames/shots/f01.json" "$frames/shots/f02.json" -o "$tone/f%d.png" \
    --exposure auto --tone-map reinhard 2> "$tone/frames.log"
check "auto exposure per frame, printed" test "$(grep -c 'f[12].png: auto exposure' "$tone/frames.log")" -eq 2
"$illum" render "$frames/shots/f02.json" -o "$tone/single2.png" --exposure auto --tone-map reinhard -q
check "a frame's auto exposure is its scene's alone" cmp -s "$tone/single2.png" "$tone/f2.png"
"$illum" render "$scene" -o "$tone/x.png" --tone-map foo 2> "$tone/bad.log"
check "--tone-map foo exits 1" test $? -eq 1
check "--tone-map foo explained" grep -q "^illum: error: --tone-map: expected one of: clip, reinhard, aces, pbr-neutral, got 'foo'" "$tone/bad.log"
"$illum" render "$scene" -o "$tone/x.png" --exposure 21 2> "$tone/bad.log"
check "--exposure 21 exits 1" test $? -eq 1
check "--exposure 21 explained" grep -q "^illum: error: --exposure: expected a number in \[-20, 20\] or auto, got '21'" "$tone/bad.log"
printf '{"camera": {"eye": [0, 0, 5], "lookAt": [0, 0, 0]}, "render": {"toneMap": 3}}' > "$tone/bad.json"
"$illum" render "$tone/bad.json" -o "$tone/x.png" 2> "$tone/bad.log"
check "render.toneMap: 3 exits 1" test $? -eq 1
check "render.toneMap: 3 explained" grep -q "bad.json: render.toneMap: expected a string, got a number" "$tone/bad.log"
check "no image from a bad tone value" test ! -e "$tone/x.png"
"$illum" sweep "$scene" --vary tone-map=clip,aces,pbr-neutral exposure=0,1 --reference tone-map=clip \
    --runs 1 "${small[@]}" -o "$tone/sweep" > /dev/null 2>&1
check "the sweep varies tone-map and exposure" grep -q "tone-map=pbr-neutral exposure=1" "$tone/sweep/sweep.md"
# illum check compares what render writes: a reference made with a curve holds render's
# pixels, passes with the curve and fails without it.
"$illum" check "$scene" --references "$tone/refs" --update --width 48 --tone-map aces --exposure 1 > /dev/null
"$illum" check "$scene" --references "$tone/refs" --width 48 --tone-map aces --exposure 1 > "$tone/check.log"
check "check with the same curve passes" test $? -eq 0
"$illum" check "$scene" --references "$tone/refs" --width 48 > "$tone/check.log"
check "check without the curve fails" test $? -eq 1
if command -v oiiotool > /dev/null; then
    "$illum" render "$scene" -o "$tone/check-render.png" --width 48 --tone-map aces --exposure 1 -q
    check "check's reference is render's image" sh -c "oiiotool '$tone/refs/default.png' '$tone/check-render.png' --diff --fail 0 > /dev/null"
fi
"$illum" sweep "$scene" --vary tone-map=foo --reference spp=1 -o "$tone/bad-sweep" 2> "$tone/bad.log"
check "a bad sweep tone-map exits 1" test $? -eq 1
check "a bad sweep tone-map explained" grep -q "tone-map: expected one of: clip, reinhard, aces, pbr-neutral, got 'foo'" "$tone/bad.log"

echo "cli: $passes passed, $failures failed"
test "$failures" -eq 0

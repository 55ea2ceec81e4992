#!/usr/bin/env python3
"""What a model feature's code costs a scene that does not use it (docs/performance.md).

Usage (from the repository root):

    python3 bench/feature_cost.py [--models ../shared/models] [--rounds 5]
                                  [--build-root build-features] [--threads N]
                                  [--only check|time] [--no-build]

The renderer is compiled with every feature (engine/core/model_features.h) and skips at
run time what a scene does not use. This script builds illum_bench_features ten times in
--build-root: the full build, and bench-only builds (CMake's ILLUM_BENCH_LEAVE_OUT,
engine/core/compiled_features.h) without each of the eight features and without all of
them. Only the render path's three files differ between the builds, so with ccache the
other nine cost a few minutes.

  check  The example scenes in scenes/, small, in Phong and Gouraud: a build without a
         feature a scene does not use renders the same bytes as the full build, and one
         without a feature the scene uses does not (so the feature really is out of that
         build, and the first check means something). Exits 1 if either fails.
  time   The conference room from --models at 1920x1080: for each feature, a scene
         without it rendered by the full build and by the build without the feature,
         and, for scale, the scene with it. The builds' processes are interleaved round
         after round, each rendering its scenes --repetitions times a round; each figure
         is the median over all its renders.
"""

import argparse
import os
import statistics
import subprocess
import sys

FEATURES = [  # CMake's name, model_features.h's bit, what the table calls it
    ("spot-cones", 1 << 0, "spot cones"),
    ("radial-attenuation", 1 << 1, "radial attenuation"),
    ("fog", 1 << 2, "fog"),
    ("transmission", 1 << 3, "transmission (K_t blend, secondary rays, media)"),
    ("vertex-shading", 1 << 4, "vertex shading (flat, Gouraud, fast Phong)"),
    ("shadows", 1 << 5, "shadows"),
    ("mirror-reflection", 1 << 6, "mirror reflection and Fresnel"),
    ("strip-lights", 1 << 7, "strip lights"),
]
ALL_BITS = (1 << 8) - 1
# Left out of the lane core only: a scene shaded from its vertices alone (Gouraud
# meshes, no spheres) keeps them.
LANE_CORE_ONLY = (1 << 0) | (1 << 1) | (1 << 7)

# Rows of the time table: feature, the scene without it, what that is, the scene with
# it, what that is.
K_T = "K_t 0.3 everywhere, maxDepth 1"
ROWS = [
    ("spot-cones", "opaque", "point lights", "spots", "spot lights, 70 deg, a_e 4"),
    ("radial-attenuation", "opaque", "a0 = 1, a1 = a2 = 0", "attenuated",
     "a = (1, 1e-4, 1e-7)"),
    ("fog", "opaque", "opaque, no fog", "fogged", "fog 1e-4"),
    ("fog", "transparent", "transparent, no fog", "transparent-fogged",
     "transparent, fog 1e-4"),
    ("transmission", "opaque", "opaque, no fog", "transparent", K_T),
    ("transmission", "fogged", "opaque, fog", "transparent-fogged",
     "transparent, fog 1e-4"),
    ("vertex-shading", "opaque", "Phong shading", "gouraud", "Gouraud shading"),
    ("shadows", "opaque", "no shadows", "shadowed", "shadows from both lights"),
    ("mirror-reflection", "opaque", "opaque, no fog", "mirrored",
     "k_r 0.2 everywhere, maxDepth 1"),
    ("mirror-reflection", "transparent", "transparent, Fresnel off",
     "transparent-fresnel", "transparent, exact Fresnel"),
    ("strip-lights", "opaque", "no strips", "stripped",
     "a strip between the lights, 16 samples"),
    ("all", "opaque", "none of them", "everything", "all eight"),
]


def build(root, leave_out, jobs):
    """Configures and builds illum_bench_features without `leave_out` ('' for none)."""
    directory = os.path.join(root, leave_out or "full")
    configure = ["cmake", "-S", ".", "-B", directory, "-DCMAKE_BUILD_TYPE=Release",
                 "-DILLUM_BUILD_TESTS=OFF", "-DILLUM_BUILD_APPS=OFF",
                 "-DILLUM_MPI=OFF", f"-DILLUM_BENCH_LEAVE_OUT={leave_out}"]
    if subprocess.run(["which", "ccache"], capture_output=True).returncode == 0:
        configure.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
    subprocess.run(configure, check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", directory, "-j", str(jobs), "--target",
                    "illum_bench_features"], check=True, stdout=subprocess.DEVNULL)
    return os.path.join(directory, "bin", "illum_bench_features")


def output_lines(command):
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"feature_cost: {' '.join(command)} failed:\n{done.stderr}")
    return [line.split() for line in done.stdout.splitlines() if line.strip()]


def check(binaries):
    """The byte check over the example scenes; returns the number of failures."""
    renders = {}  # build -> scene -> (used bits, lane shaded, hash)
    for leave_out, binary in binaries.items():
        renders[leave_out] = {name: (int(used), lane == "1", digest) for name, used, lane,
                              digest in output_lines([binary, "--example-scenes",
                                                      "scenes"])}
    full = renders[""]
    failures = checks = 0
    for leave_out, bit, label in FEATURES + [("all", ALL_BITS, "all eight")]:
        for scene, (used, lane_shaded, digest) in full.items():
            same = renders[leave_out][scene][2] == digest
            if not used & bit:
                checks += 1
                if not same:
                    failures += 1
                    print(f"FAIL {scene}: {label} is not used, yet leaving it out changed "
                          "the image")
            elif leave_out != "all" and (lane_shaded or not bit & LANE_CORE_ONLY):
                checks += 1
                if same:
                    failures += 1
                    print(f"FAIL {scene}: {label} is used, yet leaving it out changed "
                          "nothing")
    used_somewhere = unused_somewhere = 0
    for used, _, _ in full.values():
        used_somewhere |= used
        unused_somewhere |= ~used & ALL_BITS
    if used_somewhere != ALL_BITS or unused_somewhere != ALL_BITS:
        failures += 1
        print("FAIL: the example scenes do not use and leave out every feature between "
              f"them (used {used_somewhere:#x}, left out {unused_somewhere:#x})")
    print(f"byte check: {checks - failures} of {checks} renders as expected"
          f" over {len(full)} scene renders and {len(binaries) - 1} bench-only builds")
    return failures


def time_rows(binaries, args):
    needed = {"": set()}
    for leave_out, without, _, with_scene, _ in ROWS:
        needed[""] |= {without, with_scene}
        needed.setdefault(leave_out, set()).add(without)
    needed["control"] = {"opaque"}  # the full build again, as a separate series
    times = {key: {} for key in needed}
    hashes = {key: {} for key in needed}
    keys = sorted(needed)
    common = ["--models", args.models, "--repetitions", str(args.repetitions)]
    if args.threads:
        common += ["--threads", str(args.threads)]
    for round_index in range(args.rounds):
        for k in range(len(keys)):  # a new starting point each round
            key = keys[(k + round_index) % len(keys)]
            binary = binaries["" if key == "control" else key]
            for name, digest, *ms in output_lines(
                    [binary, "--scenes", ",".join(sorted(needed[key]))] + common):
                times[key].setdefault(name, []).extend(float(m) for m in ms)
                hashes[key][name] = digest
        print(f"round {round_index + 1} of {args.rounds} done", file=sys.stderr)
        print_table(times, hashes, round_index + 1, args.repetitions)


def print_table(times, hashes, rounds, repetitions):
    """The table over the rounds so far (each round's, so that a stopped run keeps it)."""
    median = {key: {name: statistics.median(v) for name, v in scenes.items()}
              for key, scenes in times.items()}
    labels = {name: label for name, _, label in FEATURES}
    labels["all"] = "all eight"
    print(f"\nMedian of {rounds} rounds x {repetitions} renders, ms\n")
    print("| feature | scene without it | illum (skips it) ms | compiled without it ms | "
          "illum / compiled without | same bytes | scene with it | with it ms |")
    print("|---|---|---|---|---|---|---|---|")
    rows = ROWS + [("control", "opaque", "none of them", "everything", "all eight")]
    for leave_out, without, without_label, with_scene, with_label in rows:
        skipped, left = median[""][without], median[leave_out][without]
        same = hashes[""][without] == hashes[leave_out][without]
        label = ("(control: the full build against itself)" if leave_out == "control"
                 else labels[leave_out])
        print(f"| {label} | {without_label} | {skipped:.1f} | {left:.1f} | "
              f"{skipped / left:.3f} | {'yes' if same else 'NO'} | {with_label} | "
              f"{median[''][with_scene]:.1f} |", flush=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--models", default="../shared/models")
    parser.add_argument("--build-root", default="build-features")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--repetitions", type=int, default=3)
    parser.add_argument("--threads", type=int, default=0)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--only", choices=["check", "time"])
    parser.add_argument("--no-build", action="store_true",
                        help="run the builds already in --build-root as they are")
    args = parser.parse_args()
    binaries = {}
    for leave_out in [""] + [name for name, _, _ in FEATURES] + ["all"]:
        if args.no_build:
            binaries[leave_out] = os.path.join(args.build_root, leave_out or "full", "bin",
                                               "illum_bench_features")
            continue
        print(f"building {leave_out or 'the full build'}", file=sys.stderr)
        binaries[leave_out] = build(args.build_root, leave_out, args.jobs)
    failures = 0
    if args.only != "time":
        failures = check(binaries)
    if args.only != "check":
        time_rows(binaries, args)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""illum as users run it: one whole process per image, from a script or a Makefile.

Usage (from the repository root, after building illum in Release):

    python3 bench/whole_process.py                  # every table below
    python3 bench/whole_process.py --runs 5 --models ../shared/models --only renders
    python3 bench/whole_process.py --baseline /tmp/illum-old --only fixed

Three tables, each figure the median of --runs runs (wall clock, time.perf_counter around
the process), the runs of a row interleaved so that a drifting machine skews no ratio:
  fixed    the fixed cost: a 16x16 render of scenes/attenuation-row.json (with
           --baseline, the same for another illum binary, side by side);
  renders  1920x1080 renders whose BVH build plus render takes 0.1 s or more: the whole
           process against the BVH + render the summary line reports, for PNG and EXR
           (scenes/glass-sphere-fog.json at 4 spp, scenes/default.json at 16 spp, and the
           conference room from --models at 1 spp, its scene written to a temporary);
  formats  the image writing of one 1080p render in each format and encoding: the
           summary line's "image" time, MB/s of the pixel data handed to the writer
           (3 channels at the output's depth) and the file's size.
"""

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

SUMMARY = re.compile(r"BVH ([0-9.]+) ms, render ([0-9.]+) ms.*; scene ([0-9.]+) ms, "
                     r"image ([0-9.]+) ms")


def run(command):
    """Wall seconds of one whole process, and its stderr."""
    start = time.perf_counter()
    done = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                          text=True)
    seconds = time.perf_counter() - start
    if done.returncode != 0:
        sys.exit(f"whole_process: {' '.join(command)} failed:\n{done.stderr}")
    return seconds, done.stderr


def parts(stderr):
    """(BVH, render, scene, image) seconds from illum's summary line."""
    match = SUMMARY.search(stderr)
    if not match:
        sys.exit(f"whole_process: no summary line in:\n{stderr}")
    return tuple(float(value) / 1e3 for value in match.groups())


def render_command(illum, scene, output, extra):
    return [illum, "render", scene, "-o", output, "--threads", "2"] + extra


def conference_scene(models, folder):
    """The conference room as bench/bench_scenes.h frames it, as a scene file."""
    mesh = os.path.join(os.path.abspath(models), "conference", "conference.obj.gz")
    if not os.path.exists(mesh):
        return None
    scene = {
        "camera": {"eye": [1500, 500, -900], "lookAt": [0, 150, 0], "up": [0, 1, 0],
                   "fovY": 60, "width": 1920, "height": 1080},
        "ambient": 0.2,
        "render": {"spp": 1, "shading": "phong"},
        "lights": [{"type": "point", "intensity": 0.7, "position": [333, 550, -193]},
                   {"type": "point", "intensity": 0.4, "position": [1200, 550, -700]}],
        "materials": {"grey": {"ambient": 0.1, "diffuse": 0.7, "specular": 0.3,
                               "shininess": 32}},
        "objects": [{"type": "mesh", "name": "conference", "file": mesh,
                     "material": "grey"}],
    }
    path = os.path.join(folder, "conference.json")
    with open(path, "w") as out:
        json.dump(scene, out)
    return path


def fixed_table(args, folder):
    scene = "scenes/attenuation-row.json"
    binaries = [("illum", args.illum)] + ([("baseline", args.baseline)]
                                          if args.baseline else [])
    times = {name: [] for name, _ in binaries}
    for _ in range(args.runs + 1):  # the first round warms the file cache
        for name, binary in binaries:
            seconds, _ = run(render_command(binary, scene,
                                            os.path.join(folder, "fixed.png"),
                                            ["--width", "16", "--height", "16"]))
            times[name].append(seconds)
    print("\n| binary | 16x16 whole process s |\n|---|---|")
    for name, binary in binaries:
        print(f"| {name} ({binary}) | {statistics.median(times[name][1:]):.3f} |")
    if args.baseline:
        ratio = statistics.median(a / b for a, b in zip(times["illum"][1:],
                                                        times["baseline"][1:]))
        print(f"\nillum / baseline, pair by pair: {ratio:.3f}")


def renders_table(args, folder):
    cases = [("glass-sphere-fog, 4 spp", "scenes/glass-sphere-fog.json", ["--spp", "4"]),
             ("default, 16 spp", "scenes/default.json", ["--spp", "16"])]
    conference = conference_scene(args.models, folder)
    if conference:
        cases.append(("conference room, 1 spp", conference, []))
    else:
        print(f"(no conference room under {args.models}: --models DIR)")
    print("\n| scene | output | whole process s | BVH + render s | whole / (BVH + render) "
          "| scene read s | image written s |\n|---|---|---|---|---|---|---|")
    for label, scene, extra in cases:
        rows = {"png": [], "exr": []}
        for round_ in range(args.runs + 1):
            for kind in rows:
                output = os.path.join(folder, "render." + kind)
                seconds, stderr = run(render_command(
                    args.illum, scene, output,
                    ["--width", "1920", "--height", "1080"] + extra))
                if round_ > 0:
                    rows[kind].append((seconds,) + parts(stderr))
        for kind, samples in rows.items():
            whole = statistics.median(s[0] for s in samples)
            core = statistics.median(s[1] + s[2] for s in samples)
            ratio = statistics.median(s[0] / (s[1] + s[2]) for s in samples)
            read = statistics.median(s[3] for s in samples)
            written = statistics.median(s[4] for s in samples)
            print(f"| {label} | {kind.upper()} | {whole:.3f} | {core:.3f} | {ratio:.2f} | "
                  f"{read:.3f} | {written:.3f} |")


def formats_table(args, folder):
    scene = "scenes/glass-sphere-fog.json"
    encodings = [("PNG 8-bit, level 2 (default)", "png", []),
                 ("PNG 8-bit, level 6 (zlib's default)", "png", ["--png-level", "6"]),
                 ("PNG 8-bit, level 9", "png", ["--png-level", "9"]),
                 ("PNG 16-bit, level 2", "png", ["--bit-depth", "16"]),
                 ("TIFF 8-bit (Deflate)", "tif", []),
                 ("JPEG (quality 98)", "jpg", []),
                 ("EXR float, none (default)", "exr", []),
                 ("EXR float, rle", "exr", ["--exr-compression", "rle"]),
                 ("EXR float, zips", "exr", ["--exr-compression", "zips"]),
                 ("EXR float, zip", "exr", ["--exr-compression", "zip"]),
                 ("EXR float, piz", "exr", ["--exr-compression", "piz"]),
                 ("EXR float, dwaa (lossy)", "exr", ["--exr-compression", "dwaa"]),
                 ("EXR half, none", "exr", ["--bit-depth", "16"]),
                 ("EXR half, zip", "exr", ["--bit-depth", "16", "--exr-compression", "zip"]),
                 ("EXR half, piz", "exr", ["--bit-depth", "16", "--exr-compression", "piz"])]
    print("\n| encoding | image written ms | MB/s of pixel data | file MB |\n"
          "|---|---|---|---|")
    pixels = 1920 * 1080 * 3
    for label, kind, extra in encodings:
        depth = 1
        if "16" in extra or "16-bit" in label:
            depth = 2
        if kind == "exr" and "--bit-depth" not in extra:
            depth = 4
        output = os.path.join(folder, "format." + kind)
        samples = []
        for _ in range(args.runs):
            _, stderr = run(render_command(args.illum, scene, output,
                                           ["--width", "1920", "--height", "1080"] + extra))
            samples.append(parts(stderr)[3])
        written = statistics.median(samples)
        megabytes = pixels * depth / 1e6
        print(f"| {label} | {written * 1e3:.1f} | {megabytes / written:.0f} | "
              f"{os.path.getsize(output) / 1e6:.2f} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--illum", default="build/bin/illum")
    parser.add_argument("--baseline", help="another illum binary for the fixed cost")
    parser.add_argument("--models", default="../shared/models")
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--only", choices=["fixed", "renders", "formats"])
    args = parser.parse_args()
    load = os.getloadavg()[0]
    print(f"{args.illum}, 2 threads, median of {args.runs} runs; load average {load:.2f}"
          + (" (other processes compete: times inflated)" if load > 0.5 else ""))
    with tempfile.TemporaryDirectory() as folder:
        for name, table in [("fixed", fixed_table), ("renders", renders_table),
                            ("formats", formats_table)]:
            if args.only in (None, name):
                table(args, folder)


if __name__ == "__main__":
    main()

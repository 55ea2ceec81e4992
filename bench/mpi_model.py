#!/usr/bin/env python3
"""Predict how `mpirun -np P illum render` scales, from one machine's per-tile costs.

Usage (from the repository root, after building illum_tile_costs in Release):

    build/bin/illum_tile_costs scenes/glass-sphere-fog.json --build-threads 2 \\
        --csv fog.csv
    python3 bench/mpi_model.py fog.csv --bvh-seconds 0.0165 --parse-seconds 0.0038 \\
        --render-setup-seconds 0.0287 --scene-bytes 2315 --threads 2 \\
        --bandwidth 1.25e9,1.25e10 --frames 240 --svg fog.svg

illum_tile_costs prints these four parameters of its run on its last line.
For each rank count P (--ranks) and each --bandwidth it prints one row: the predicted
seconds of each part of a distributed render of one image, their total, the speed-up
against P = 1 and the efficiency (speed-up / P), and what limits it most. With
--frames F, a second table: F frames, each rendered whole by one rank, dealt one at a
time. With --svg, the speed-ups against P on log axes.

The model (docs/scaling.md states it with its results):
  broadcast  rank 0's scene bytes along a binomial tree: ceil(log2 P) levels, each
             costing (latency per piece of <= --piece-bytes + bytes / bandwidth). Pieces
             are not pipelined through the tree: in a binomial tree rank 0 itself sends
             the whole bytes once per level, so its last child cannot have them sooner.
  setup      --parse-seconds + --bvh-seconds + --render-setup-seconds (a render's time
             outside its tiles), the same on every rank: they do not shrink with P.
             Every rank starts rendering when the last one is ready.
  render     an event simulation of the dealing: P ranks of --threads workers; a worker
             takes its rank's next tile and is busy for the tile's measured cost (the
             same per thread as measured on 1 thread). A rank holding (queued + running)
             half of --in-hand x threads tiles or fewer asks rank 0 for the rest, one
             request at a time, carrying the pixels of the tiles finished since its last
             request (--pixel-bytes each). A request reaches rank 0 after the latency,
             its bytes through rank 0's one incoming link, first come first served;
             rank 0 serves requests one at a time, --service seconds each, answering
             min(wanted, --most, max(1, tiles left // (2 P))) tiles in index order, and
             the answer reaches the rank after the latency. Rank 0 deals to itself
             through the same queue, without latency or link. A rank told "no more"
             sends the pixels it still has once its last tile is done.
             The render's seconds split into: work, the tile seconds / (P threads);
             idle, the mean rank's finish (its last tile done) minus the work: workers
             waiting for tiles; imbalance, the last rank's finish minus the mean; tail,
             rank 0 holding every pixel minus the last rank's finish.
  gather     rank 0's link busy with the other ranks' pixels (at least their share of
             w h 12 / bandwidth); it overlaps the render, only the tail is added.
  total      broadcast + setup + render (+ --write-seconds, the same for every P).
  limit      the largest of broadcast, setup, work, imbalance, rank 0's dealing (its
             requests x --service), rank 0's link busy and the longest job. The render
             is no shorter than the work, the dealing, the link's busy time or the
             longest job (tile or frame), so the largest of them bounds the speed-up.
Frames (--frames F): jobs of one frame each, one worker per rank, a rank asking when it
holds none, w h 12 bytes per frame back to rank 0. A frame takes --frame-seconds, or the
image on one rank: its tiles in index order on --threads threads (no dealing) plus the
render setup. The scene is shared and read, and its BVH built, once per rank for all
frames (a camera path, not moving geometry).
"""

import argparse
import collections
import csv
import heapq
import itertools
import math
import os
import sys

GBIT = 1e9 / 8  # bytes/s in 1 Gbit/s

Tile = collections.namedtuple("Tile", "index pixels seconds")


def read_tiles(path):
    """The tiles of a tile-costs CSV (tile,x0,y0,x1,y1,seconds), and the image's size."""
    tiles, width, height = [], 0, 0
    with open(path, newline="") as source:
        for row in csv.DictReader(source):
            x0, y0, x1, y1 = (int(row[k]) for k in ("x0", "y0", "x1", "y1"))
            tiles.append(Tile(int(row["tile"]), (x1 - x0) * (y1 - y0),
                              float(row["seconds"])))
            width, height = max(width, x1), max(height, y1)
    if not tiles:
        sys.exit(f"mpi_model: no tiles in {path}")
    tiles.sort(key=lambda t: t.index)
    return tiles, width, height


def tree_levels(ranks):
    """Levels of a binomial tree over `ranks` ranks: ceil(log2 P)."""
    return (ranks - 1).bit_length()


def broadcast_seconds(ranks, scene_bytes, bandwidth, latency, piece_bytes=256 << 20):
    """Until the last rank has rank 0's bytes: each level sends them whole, in pieces."""
    pieces = max(1, math.ceil(scene_bytes / piece_bytes))
    return tree_levels(ranks) * (pieces * latency + scene_bytes / bandwidth)


def local_render_seconds(costs, threads):
    """One rank's render, no dealing: tiles in index order to the first free thread."""
    free = [0.0] * threads
    for cost in costs:
        heapq.heappush(free, heapq.heappop(free) + cost)
    return max(free)


Dealing = collections.namedtuple(
    "Dealing", "makespan finishes requests link_seconds work")


def simulate(costs, job_bytes, ranks, workers, in_hand, most, latency, bandwidth,
             service):
    """The dealing of jobs (costs[i] seconds, job_bytes[i] result bytes) to `ranks` ranks
    of `workers` workers each, as the module's docstring says. Times from the render's
    start; `finishes` is each rank's last job done (0 with none)."""
    events, order = [], itertools.count()
    DONE, ARRIVE, ANSWER = 0, 1, 2

    def push(time, kind, rank, payload):
        heapq.heappush(events, (time, next(order), kind, rank, payload))

    left = collections.deque(range(len(costs)))  # not dealt yet, in index order
    server_free = link_free = link_seconds = 0.0
    requests = 0
    queued = [collections.deque() for _ in range(ranks)]
    running, pending = [0] * ranks, [0] * ranks  # jobs running; result bytes unsent
    asking, closed = [False] * ranks, [False] * ranks
    finishes, delivered = [0.0] * ranks, [0.0] * ranks

    def send(rank, time, size):
        """When `size` bytes sent by `rank` at `time` are all at rank 0."""
        nonlocal link_free, link_seconds
        if rank == 0:
            return time
        link_free = max(time + latency, link_free) + size / bandwidth
        link_seconds += size / bandwidth
        if size:
            delivered[rank] = link_free
        return link_free

    def step(rank, time):
        """Start jobs on free workers, ask for more, or send what is left when done."""
        while running[rank] < workers and queued[rank]:
            job = queued[rank].popleft()
            running[rank] += 1
            push(time + costs[job], DONE, rank, job)
        held = running[rank] + len(queued[rank])
        if not closed[rank] and not asking[rank] and held <= in_hand // 2:
            asking[rank] = True
            push(send(rank, time, pending[rank]), ARRIVE, rank, in_hand - held)
            pending[rank] = 0
        if closed[rank] and held == 0 and pending[rank]:
            send(rank, time, pending[rank])
            pending[rank] = 0

    for rank in range(ranks):
        step(rank, 0.0)
    while events:
        time, _, kind, rank, payload = heapq.heappop(events)
        if kind == DONE:
            running[rank] -= 1
            finishes[rank] = time
            if rank != 0:
                pending[rank] += job_bytes[payload]
        elif kind == ARRIVE:  # served in order of arrival
            server_free = max(time, server_free) + service
            requests += 1
            count = min(payload, most, max(1, len(left) // (2 * ranks)), len(left))
            jobs = [left.popleft() for _ in range(count)]
            push(server_free + (latency if rank else 0.0), ANSWER, rank, jobs)
            continue
        else:  # ANSWER
            asking[rank] = False
            if payload:
                queued[rank].extend(payload)
            else:
                closed[rank] = True
        step(rank, time)
    delivered[0] = finishes[0]
    return Dealing(max(delivered + finishes), finishes, requests, link_seconds,
                   sum(costs) / (ranks * workers))


Row = collections.namedtuple(
    "Row", "ranks broadcast setup work idle imbalance tail gather dealer longest total")


def predict(costs, job_bytes, ranks, workers, in_hand, setup, args, bandwidth):
    """One row of a table: a run on `ranks` ranks, `setup` seconds on each first."""
    dealing = simulate(costs, job_bytes, ranks, workers, in_hand, args.most, args.latency,
                       bandwidth, args.service)
    mean = sum(dealing.finishes) / ranks
    last = max(dealing.finishes)
    broadcast = broadcast_seconds(ranks, args.scene_bytes, bandwidth, args.latency,
                                  args.piece_bytes)
    return Row(ranks, broadcast, setup, dealing.work, mean - dealing.work, last - mean,
               dealing.makespan - last, dealing.link_seconds,
               dealing.requests * args.service, max(costs),
               broadcast + setup + dealing.makespan + args.write_seconds)


def limit(row):
    """What limits the total most (the module's docstring, "limit")."""
    candidates = [("broadcast", row.broadcast), ("setup (read, BVH)", row.setup),
                  ("work", row.work), ("imbalance", row.imbalance),
                  ("dealing (rank 0 busy)", row.dealer),
                  ("gather (rank 0's link busy)", row.gather),
                  ("longest job", row.longest)]
    return max(candidates, key=lambda c: c[1])[0]


def table(title, rows):
    base = next(r for r in rows if r.ranks == 1).total
    print(f"\n{title}\n")
    print("| ranks | broadcast s | setup s | render s | = work s | + idle s | "
          "+ imbalance s | + gather tail s | link busy s | dealer busy s | total s | "
          "speed-up | efficiency | limit |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        render = r.work + r.idle + r.imbalance + r.tail
        print(f"| {r.ranks} | {r.broadcast:.4f} | {r.setup:.4f} | {render:.4f} | "
              f"{r.work:.4f} | {r.idle:.4f} | {r.imbalance:.4f} | {r.tail:.4f} | "
              f"{r.gather:.4f} | {r.dealer:.4f} | {r.total:.4f} | {base / r.total:.1f} | "
              f"{base / r.total / r.ranks:.2f} | {limit(r)} |")


def write_svg(path, series, title):
    """Speed-up against ranks on log2 axes, one polyline with markers per (label,
    [(P, S)], colour, dash)."""
    width, height, left, right, top, bottom = 720, 460, 70, 220, 40, 60
    most = max(p for _, points, _, _ in series for p, _ in points)
    least = min(s for _, points, _, _ in series for _, s in points)
    top_exp = max(1, math.ceil(math.log2(most)))
    low_exp = min(0, math.floor(math.log2(least)))  # below 1 when a speed-up is

    def x(p):
        return left + (width - left - right) * math.log2(p) / top_exp

    def y(s):
        fraction = (math.log2(s) - low_exp) / (top_exp - low_exp)
        return height - bottom - (height - top - bottom) * fraction

    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
           f'font-family="sans-serif" font-size="12">',
           f'<rect width="{width}" height="{height}" fill="white"/>',
           f'<text x="{left}" y="24" font-size="14">{title}</text>']
    for e in range(top_exp + 1):
        v = 2 ** e
        out.append(f'<line x1="{x(v):.1f}" y1="{top}" x2="{x(v):.1f}" '
                   f'y2="{height - bottom}" stroke="#ddd"/>')
        out.append(f'<text x="{x(v):.1f}" y="{height - bottom + 16}" '
                   f'text-anchor="middle">{v}</text>')
    for e in range(low_exp, top_exp + 1):
        v = 2.0 ** e
        out.append(f'<line x1="{left}" y1="{y(v):.1f}" x2="{width - right}" '
                   f'y2="{y(v):.1f}" stroke="#ddd"/>')
        out.append(f'<text x="{left - 6}" y="{y(v) + 4:.1f}" '
                   f'text-anchor="end">{v:g}</text>')
    out.append(f'<text x="{(left + width - right) / 2}" y="{height - 20}" '
               f'text-anchor="middle">ranks P</text>')
    out.append(f'<text x="18" y="{(top + height - bottom) / 2}" text-anchor="middle" '
               f'transform="rotate(-90 18 {(top + height - bottom) / 2})">'
               f'speed-up against P = 1</text>')
    out.append(f'<line x1="{x(1):.1f}" y1="{y(1):.1f}" x2="{x(2 ** top_exp):.1f}" '
               f'y2="{y(2 ** top_exp):.1f}" stroke="#888" stroke-dasharray="4 4"/>')
    legend = [("ideal (speed-up P)", "#888", "4 4")]
    for label, points, colour, dash in series:
        line = " ".join(f"{x(p):.1f},{y(s):.1f}" for p, s in points)
        out.append(f'<polyline points="{line}" fill="none" stroke="{colour}" '
                   f'stroke-width="2" stroke-dasharray="{dash}"/>')
        out.extend(f'<circle cx="{x(p):.1f}" cy="{y(s):.1f}" r="3" fill="{colour}"/>'
                   for p, s in points)
        legend.append((label, colour, dash))
    for k, (label, colour, dash) in enumerate(legend):
        ly = top + 10 + 20 * k
        out.append(f'<line x1="{width - right + 12}" y1="{ly}" x2="{width - right + 36}" '
                   f'y2="{ly}" stroke="{colour}" stroke-width="2" '
                   f'stroke-dasharray="{dash}"/>')
        out.append(f'<text x="{width - right + 42}" y="{ly + 4}">{label}</text>')
    out.append("</svg>")
    with open(path, "w") as svg:
        svg.write("\n".join(out) + "\n")


def number_list(text, kind):
    return [kind(float(v)) for v in text.split(",") if v]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv", help="illum_tile_costs --csv output")
    parser.add_argument("--bvh-seconds", type=float, default=0.0)
    parser.add_argument("--parse-seconds", type=float, default=0.0,
                        help="reading the scene from the shared bytes, per rank")
    parser.add_argument("--render-setup-seconds", type=float, default=0.0,
                        help="a render's time outside its tiles, per rank")
    parser.add_argument("--write-seconds", type=float, default=0.0,
                        help="rank 0 writing the image (the same for every P)")
    parser.add_argument("--scene-bytes", type=float, default=0.0)
    parser.add_argument("--piece-bytes", type=float, default=256 << 20)
    parser.add_argument("--bandwidth", default="1.25e9",
                        help="bytes/s per link, comma-separated for several tables "
                             "(default 1.25e9, 10 Gbit/s)")
    parser.add_argument("--latency", type=float, default=5e-6, help="seconds a message")
    parser.add_argument("--service", type=float, default=20e-6,
                        help="rank 0's seconds per request")
    parser.add_argument("--threads", type=int, default=2, help="per rank")
    parser.add_argument("--in-hand", type=int, default=8,
                        help="a rank holding half this x threads tiles or fewer asks "
                             "for the rest (engine/cluster/distributed_render.cpp)")
    parser.add_argument("--most", type=int, default=16,
                        help="tiles in one answer at most")
    parser.add_argument("--ranks", default=",".join(str(2 ** k) for k in range(11)))
    parser.add_argument("--pixel-bytes", type=int, default=12)
    parser.add_argument("--frames", type=int, default=0, help="also model F frames")
    parser.add_argument("--frame-seconds", type=float,
                        help="one frame on one rank (default: from the tiles)")
    parser.add_argument("--svg", help="write the speed-ups here")
    args = parser.parse_args(argv)

    tiles, width, height = read_tiles(args.csv)
    costs = [t.seconds for t in tiles]
    tile_bytes = [t.pixels * args.pixel_bytes for t in tiles]
    ranks = sorted(set([1] + number_list(args.ranks, int)))
    local = local_render_seconds(costs, args.threads)
    frame_seconds = args.frame_seconds
    if frame_seconds is None:
        frame_seconds = local + args.render_setup_seconds
    setup = args.parse_seconds + args.bvh_seconds  # and, for one image, its render's
    image_bytes = width * height * args.pixel_bytes
    print(f"{args.csv}: {len(tiles)} tiles, {width}x{height}, {sum(costs):.4f} tile "
          f"seconds; one rank of {args.threads} threads without dealing {local:.4f} s")
    print(f"parse {args.parse_seconds} s, BVH {args.bvh_seconds} s, render setup "
          f"{args.render_setup_seconds} s, scene "
          f"{args.scene_bytes:.0f} bytes; latency {args.latency} s, rank 0 "
          f"{args.service} s a request; a rank holds {args.in_hand} x {args.threads} "
          f"tiles, at most {args.most} an answer; {args.pixel_bytes} bytes a pixel, "
          f"image {image_bytes} bytes")
    series = []  # the image in blue, frames in red; a dash pattern per bandwidth
    dashes = ["none", "7 4", "2 3", "9 3 2 3"]
    for k, bandwidth in enumerate(number_list(args.bandwidth, float)):
        dash = dashes[k % len(dashes)]
        gbit = f"{bandwidth / GBIT:g} Gbit/s"
        rows = [predict(costs, tile_bytes, p, args.threads, args.in_hand * args.threads,
                        setup + args.render_setup_seconds, args, bandwidth)
                for p in ranks]
        table(f"One image, {gbit} (image over one link: {image_bytes / bandwidth:.4f} s)",
              rows)
        series.append((f"image, {gbit}", [(r.ranks, rows[0].total / r.total)
                                          for r in rows], "#1f5fb4", dash))
        if args.frames:
            frames = [frame_seconds] * args.frames
            rows = [predict(frames, [image_bytes] * args.frames, p, 1, 1, setup, args,
                            bandwidth) for p in ranks]
            table(f"{args.frames} frames of {frame_seconds:.4f} s, each on one rank, "
                  f"{gbit}", rows)
            series.append((f"{args.frames} frames, {gbit}",
                           [(r.ranks, rows[0].total / r.total) for r in rows],
                           "#c62828", dash))
    if args.svg:
        name = os.path.basename(args.csv)
        write_svg(args.svg, series, f"{name}: predicted speed-up, "
                  f"{args.threads} threads a rank")
        print(f"\nplot: {args.svg}")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Closed forms of bench/mpi_model.py's model (docs/scaling.md): without latency,
service time or a bandwidth limit, equal tiles that divide evenly give speed-up P; one
expensive tile caps it; a broadcast of no bytes costs its tree levels' latency."""

import contextlib
import io
import math
import os
import sys
import tempfile
import unittest

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "bench"))
import mpi_model  # noqa: E402


def render_seconds(costs, ranks, threads, in_hand=2, latency=0.0, bandwidth=math.inf,
                   service=0.0, tile_bytes=3072):
    """The dealt render's seconds until rank 0 holds every tile's pixels."""
    return mpi_model.simulate(costs, [tile_bytes] * len(costs), ranks, threads,
                              in_hand * threads, 16, latency, bandwidth,
                              service).makespan


class EqualTiles(unittest.TestCase):
    def test_speed_up_is_ranks_when_tiles_divide_evenly(self):
        threads, per_worker = 2, 12
        for ranks in (1, 2, 4, 8, 32):
            costs = [1.0] * (ranks * threads * per_worker)
            one = render_seconds(costs, 1, threads)
            self.assertEqual(one, ranks * per_worker)
            self.assertEqual(render_seconds(costs, ranks, threads), per_worker)
            self.assertEqual(one / render_seconds(costs, ranks, threads), ranks)

    def test_one_rank_renders_in_tile_seconds_over_threads(self):
        costs = [0.5] * 64
        self.assertEqual(render_seconds(costs, 1, 4), 8.0)
        self.assertEqual(mpi_model.local_render_seconds(costs, 4), 8.0)

    def test_frames_divide_evenly(self):
        frames = [2.0] * 48
        for ranks in (1, 2, 3, 6, 48):
            seconds = mpi_model.simulate(frames, [0] * 48, ranks, 1, 1, 16, 0.0,
                                         math.inf, 0.0).makespan
            self.assertEqual(seconds, 2.0 * 48 / ranks)


class OneExpensiveTile(unittest.TestCase):
    costs = [100.0] + [1.0] * 99  # 199 tile seconds

    def test_speed_up_capped_by_the_tile(self):
        one = render_seconds(self.costs, 1, 1)
        self.assertEqual(one, 199.0)
        for ranks in (2, 4, 16, 64, 256):
            self.assertLessEqual(one / render_seconds(self.costs, ranks, 1), 1.99)

    def test_cap_reached_when_nothing_waits_behind_it(self):
        # A rank holding one tile per thread has none queued behind the expensive one.
        for ranks in (2, 8, 100):
            self.assertEqual(render_seconds(self.costs, ranks, 1, in_hand=1), 100.0)

    def test_a_tile_held_behind_it_adds_its_cost(self):
        # Holding two, the rank with the expensive tile also holds the next one.
        self.assertEqual(render_seconds(self.costs, 64, 1, in_hand=2), 101.0)


class Broadcast(unittest.TestCase):
    def test_no_bytes_cost_levels_times_latency(self):
        for ranks, levels in ((1, 0), (2, 1), (3, 2), (4, 2), (5, 3), (1000, 10),
                              (1024, 10), (1025, 11)):
            self.assertEqual(mpi_model.tree_levels(ranks), levels)
            self.assertEqual(mpi_model.broadcast_seconds(ranks, 0, 1.25e9, 5e-6),
                             levels * 5e-6)

    def test_bytes_cross_each_level_whole(self):
        # 1 GiB in four 256 MiB pieces: per level, four latencies and the bytes once.
        size = float(1 << 30)
        self.assertAlmostEqual(mpi_model.broadcast_seconds(8, size, 1e9, 1e-3),
                               3 * (4e-3 + size / 1e9))


class Gather(unittest.TestCase):
    def test_free_tiles_take_the_link_time_of_the_other_ranks_pixels(self):
        # Tiles of no cost: the render is rank 0's link receiving the other ranks'
        # pixels; rank 0's own tiles cross no link.
        costs, size, bandwidth = [0.0] * 64, 3072, 1e6
        dealing = mpi_model.simulate(costs, [size] * 64, 4, 1, 2, 16, 0.0, bandwidth,
                                     0.0)
        self.assertGreater(dealing.link_seconds, 0.0)
        self.assertAlmostEqual(dealing.makespan, dealing.link_seconds)
        self.assertLessEqual(dealing.link_seconds, 64 * size / bandwidth)


class CommandLine(unittest.TestCase):
    def test_table_and_plot(self):
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "tiles.csv")
            with open(path, "w") as out:  # a 64x32 image: 4 x 2 tiles of 1 s
                out.write("tile,x0,y0,x1,y1,seconds\n")
                for i in range(8):
                    x0, y0 = 16 * (i % 4), 16 * (i // 4)
                    out.write(f"{i},{x0},{y0},{x0 + 16},{y0 + 16},1\n")
            printed = io.StringIO()
            with contextlib.redirect_stdout(printed):
                mpi_model.main([path, "--threads", "1", "--ranks", "2,4,8", "--latency",
                                "0", "--service", "0", "--bandwidth", "inf",
                                "--frames", "4", "--svg", os.path.join(folder, "s.svg")])
            lines = printed.getvalue().splitlines()
            column = next(line for line in lines
                          if line.startswith("| ranks")).split(" | ").index("speed-up")
            rows = [line.split(" | ") for line in lines if line.startswith("| 8 |")]
            # The image, then the frames.
            self.assertEqual([row[column] for row in rows], ["8.0", "4.0"])
            with open(os.path.join(folder, "s.svg")) as svg:
                self.assertIn("<polyline", svg.read())


if __name__ == "__main__":
    unittest.main()

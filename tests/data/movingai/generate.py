#!/usr/bin/env python3
"""Regenerates the test maps and scen files in this folder.

The maps are drawn from a fixed SplitMix64 stream, so running this again
writes the same bytes. Optimal lengths come from a Dijkstra written here,
independently of the C++ planners: octile costs (1, sqrt 2), no corner
cutting, and water ('W') connecting only to water, as in the Moving AI
benchmarks. tests/scenario/moving_ai_test.cpp re-checks every optimal length
with a second, C++ Dijkstra; `ranav path` must match them for astar and dstar.

    python3 tests/data/movingai/generate.py
"""
import heapq
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
MASK = (1 << 64) - 1


class SplitMix64:
    def __init__(self, seed):
        self.s = seed & MASK

    def next(self):
        self.s = (self.s + 0x9E3779B97F4A7C15) & MASK
        z = self.s
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
        return z ^ (z >> 31)

    def below(self, n):
        return self.next() % n

    def uniform(self):
        return (self.next() >> 11) / float(1 << 53)


def terrain(ch):
    if ch in ".GS":
        return 0
    if ch == "W":
        return 1
    return None  # '@', 'O', 'T'


def dijkstra(rows, sx, sy):
    h, w = len(rows), len(rows[0])
    dist = {(sx, sy): 0.0}
    heap = [(0.0, sx, sy)]
    done = set()
    while heap:
        d, x, y = heapq.heappop(heap)
        if (x, y) in done:
            continue
        done.add((x, y))
        t = terrain(rows[y][x])
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                if dx == 0 and dy == 0:
                    continue
                nx, ny = x + dx, y + dy
                if not (0 <= nx < w and 0 <= ny < h) or terrain(rows[ny][nx]) != t:
                    continue
                if dx and dy and (terrain(rows[y][nx]) != t or terrain(rows[ny][x]) != t):
                    continue
                nd = d + (math.sqrt(2.0) if dx and dy else 1.0)
                if nd < dist.get((nx, ny), math.inf):
                    dist[(nx, ny)] = nd
                    heapq.heappush(heap, (nd, nx, ny))
    return dist


def random_map(rng, w, h, blocked_share):
    rows = []
    for _ in range(h):
        row = ""
        for _ in range(w):
            u = rng.uniform()
            if u < blocked_share:
                row += "@OT"[rng.below(3)]
            else:
                row += ".GS"[rng.below(3)] if rng.below(10) == 0 else "."
        rows.append(row)
    return rows


def lake_map(rng, w, h):
    """Ground with a water lake (reachable only from water), trees and a wall."""
    cx, cy, r = w * 0.6, h * 0.45, min(w, h) * 0.3
    rows = []
    for y in range(h):
        row = ""
        for x in range(w):
            if (x - cx) ** 2 + ((y - cy) * 1.3) ** 2 < r * r:
                row += "T" if rng.below(25) == 0 else "W"
            elif x == w // 4 and y < h - 4:
                row += "@"
            elif rng.below(8) == 0:
                row += "T"
            else:
                row += "."
        rows.append(row)
    return rows


def rooms_map(w, h):
    """Walls every 8 cells with one-cell doors: long detours, many diagonals blocked."""
    rows = []
    for y in range(h):
        row = ""
        for x in range(w):
            wall_x = x % 8 == 7 and (y % 8) != 3
            wall_y = y % 8 == 7 and (x % 8) != 5
            row += "@" if wall_x or wall_y else "."
        rows.append(row)
    return rows


def write(name, rows, rng, problems, water_problems=0):
    h, w = len(rows), len(rows[0])
    with open(os.path.join(HERE, name + ".map"), "w", newline="\n") as f:
        f.write("type octile\nheight %d\nwidth %d\nmap\n" % (h, w))
        for row in rows:
            f.write(row + "\n")
    passable = [(x, y) for y in range(h) for x in range(w) if terrain(rows[y][x]) is not None]
    water = [c for c in passable if rows[c[1]][c[0]] == "W"]
    lines = []
    tries = 0
    while len(lines) < problems + water_problems and tries < 100 * (problems + water_problems):
        tries += 1
        pool = water if len(lines) >= problems else passable
        sx, sy = pool[rng.below(len(pool))]
        gx, gy = pool[rng.below(len(pool))]
        d = dijkstra(rows, sx, sy).get((gx, gy))
        if d is None:
            continue  # the benchmark lists solvable problems only
        lines.append("%d\t%s.map\t%d\t%d\t%d\t%d\t%d\t%d\t%.8f\n" % (int(d // 4), name, w, h, sx, sy, gx, gy, d))
    with open(os.path.join(HERE, name + ".scen"), "w", newline="\n") as f:
        f.write("version 1\n")
        f.writelines(lines)


def main():
    rng = SplitMix64(20261214)
    write("random_40x30", random_map(rng, 40, 30, 0.3), rng, 40)
    write("lake_48x32", lake_map(rng, 48, 32), rng, 40, water_problems=10)
    write("rooms_32x24", rooms_map(32, 24), rng, 30)
    write("open_16x9", ["." * 16 for _ in range(9)], rng, 10)


if __name__ == "__main__":
    main()

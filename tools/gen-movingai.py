#!/usr/bin/env python3
"""tools/gen-movingai.py - maze- and cave-like maps in MovingAI format for the
pairs study (tools/bench-pairs.c), deterministic for a seed.

  maze   a 16 x 20 maze of corridors 3 cells wide between walls 1 cell
         thick (65 x 81 cells), carved by a depth-first walk, then one wall
         in eight between two corridors opened again, so that routes
         branch and meet as they do in game maps and buildings
  cave   120 x 90 cells of rock and open ground: a random fill (45 % rock)
         smoothed five times (a cell is rock when five or more of the nine
         cells of its 3 x 3 block are), the border rock

'@' is blocked, '.' free, as in the MovingAI benchmark maps.

Usage: tools/gen-movingai.py OUTDIR [SEED]   (writes maze-SEED.map, cave-SEED.map)
"""
import os
import random
import sys


def write(path, rows):
    with open(path, "w") as f:
        f.write("type octile\nheight %d\nwidth %d\nmap\n" % (len(rows), len(rows[0])))
        for r in rows:
            f.write("".join("@" if c else "." for c in r) + "\n")


def maze(rng, rows=16, cols=20, corridor=3):
    step = corridor + 1
    h, w = rows * step + 1, cols * step + 1
    grid = [[1] * w for _ in range(h)]

    def carve(r, c):
        y, x = r * step + 1, c * step + 1
        for dy in range(corridor):
            for dx in range(corridor):
                grid[y + dy][x + dx] = 0

    def open_between(r, c, r2, c2):
        y, x = r * step + 1, c * step + 1
        if r2 != r:  # the wall row between them
            wy = y + corridor if r2 > r else y - 1
            for dx in range(corridor):
                grid[wy][x + dx] = 0
        else:
            wx = x + corridor if c2 > c else x - 1
            for dy in range(corridor):
                grid[y + dy][wx] = 0

    seen = [[False] * cols for _ in range(rows)]
    stack = [(0, 0)]
    seen[0][0] = True
    carve(0, 0)
    while stack:
        r, c = stack[-1]
        nbrs = [(r + dr, c + dc) for dr, dc in ((1, 0), (-1, 0), (0, 1), (0, -1))
                if 0 <= r + dr < rows and 0 <= c + dc < cols and not seen[r + dr][c + dc]]
        if not nbrs:
            stack.pop()
            continue
        r2, c2 = rng.choice(nbrs)
        seen[r2][c2] = True
        carve(r2, c2)
        open_between(r, c, r2, c2)
        stack.append((r2, c2))
    for r in range(rows):
        for c in range(cols):
            for r2, c2 in ((r + 1, c), (r, c + 1)):
                if r2 < rows and c2 < cols and rng.random() < 0.125:
                    open_between(r, c, r2, c2)
    return grid


def cave(rng, w=120, h=90, fill=0.45, rounds=5):
    grid = [[1 if (x in (0, w - 1) or y in (0, h - 1) or rng.random() < fill) else 0
             for x in range(w)] for y in range(h)]
    for _ in range(rounds):
        nxt = [row[:] for row in grid]
        for y in range(1, h - 1):
            for x in range(1, w - 1):
                rock = sum(grid[y + dy][x + dx] for dy in (-1, 0, 1) for dx in (-1, 0, 1))
                nxt[y][x] = 1 if rock >= 5 else 0
        grid = nxt
    return grid


def main():
    if len(sys.argv) not in (2, 3):
        sys.stderr.write(__doc__)
        return 2
    out = sys.argv[1]
    seed = int(sys.argv[2]) if len(sys.argv) == 3 else 1
    os.makedirs(out, exist_ok=True)
    write(os.path.join(out, "maze-%d.map" % seed), maze(random.Random(seed)))
    write(os.path.join(out, "cave-%d.map" % seed), cave(random.Random(1000 + seed)))
    return 0


if __name__ == "__main__":
    sys.exit(main())

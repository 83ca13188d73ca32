#!/usr/bin/python3
"""Write a synthetic unit-step run, to measure how the viewer scales.

  synthetic_run.py MAP ROBOTS STEPS SEED OUTDIR [--tasks-every K]

Writes OUTDIR/s.yaml (the robots' starts and goals on MAP) and OUTDIR/p.yaml (their plan): every
robot drives straight runs along free cells of the 4-connected grid, one cell a time step, turning
where it must or at random (about every 8 cells) and now and then waiting a few steps, for STEPS
steps, as robots of a LoRR warehouse run do. Nobody avoids anybody: it is a load for `wfsim view`,
not a plan to validate. Starts are distinct, and so are goals (a robot whose last cell is already
another's goal stops at the latest cell that is not). Seeded, so the same arguments give the same
files.

With --tasks-every K the run is lifelong: each robot drives for STEPS/2 steps and back the same
way to its start (its parking endpoint), and every K steps or so of the way out it picks up a task
and delivers it 50-150 steps later, which the run file's task log records.
"""

import os
import random
import sys


def read_map(path):
    with open(path) as f:
        lines = f.read().split("\n")
    height = int(lines[1].split()[1])
    width = int(lines[2].split()[1])
    rows = lines[4:4 + height]
    free = [[c in ".GSE" for c in row[:width]] for row in rows]
    return width, height, free


def main(argv):
    every = 0
    if len(argv) == 8 and argv[6] == "--tasks-every":
        every = int(argv[7])
        argv = argv[:6]
    if len(argv) != 6:
        sys.exit(__doc__)
    map_path, robots, steps, seed, out = argv[1], int(argv[2]), int(argv[3]), int(argv[4]), argv[5]
    if every:
        steps //= 2
    width, height, free = read_map(map_path)
    rng = random.Random(seed)
    cells = [(x, y) for y in range(height) for x in range(width) if free[y][x]]
    if robots > len(cells):
        sys.exit(f"{map_path}: {len(cells)} free cells, fewer than {robots} robots")
    starts = rng.sample(cells, robots)
    moves = [(1, 0), (-1, 0), (0, 1), (0, -1)]
    goals, paths, tasks = set(), [], []
    parking = set(starts)
    for robot, start in enumerate(starts):
        x, y = start
        direction = rng.choice(moves)
        # Waypoints where the motion changes: (x, y, t).
        points, visited = [(x, y, 0)], [(x, y, 0)]
        t = 0
        while t < steps:
            if rng.random() < 0.02:  # a planned wait of 1-3 steps
                points.append((x, y, t))
                t = min(steps, t + rng.randint(1, 3))
                points.append((x, y, t))
                continue
            nx, ny = x + direction[0], y + direction[1]
            if rng.random() < 0.12 or not (0 <= nx < width and 0 <= ny < height and free[ny][nx]):
                options = [m for m in moves if 0 <= x + m[0] < width and 0 <= y + m[1] < height
                           and free[y + m[1]][x + m[0]]]
                if not options:
                    break
                turn = rng.choice(options)
                if turn != direction:
                    points.append((x, y, t))
                direction = turn
                nx, ny = x + direction[0], y + direction[1]
            x, y, t = nx, ny, t + 1
            visited.append((x, y, t))
        points.append((x, y, t))
        if every:
            # Tasks along the way out, then back the same way.
            k = rng.randint(1, every)
            while k + 150 < len(visited):
                a = visited[k]
                b = visited[k + rng.randint(50, 150)]
                if (a[0], a[1]) not in parking and (b[0], b[1]) not in parking and a[:2] != b[:2]:
                    tasks.append((max(0, a[2] - rng.randint(1, 20)), a, b, robot))
                k += rng.randint(every // 2, every + every // 2)
            back = [(p[0], p[1], 2 * t - p[2]) for p in reversed(points)]
            paths.append(points + back[1:])
            continue
        # The latest cell not yet another robot's goal ends the run.
        k = len(visited) - 1
        while (visited[k][0], visited[k][1]) in goals:
            k -= 1
        end = visited[k]
        goals.add((end[0], end[1]))
        kept = [p for p in points if p[2] < end[2]] + [end]
        paths.append(kept)
    os.makedirs(out, exist_ok=True)
    tasks.sort()
    with open(os.path.join(out, "s.yaml"), "w") as f:
        f.write(f"map: {os.path.relpath(os.path.abspath(map_path), os.path.abspath(out))}\n")
        f.write("agents:\n")
        for i, (start, path) in enumerate(zip(starts, paths)):
            if every:
                f.write(f"  - {{name: agent{i}, start: [{start[0]}, {start[1]}]}}\n")
            else:
                f.write(f"  - {{start: [{start[0]}, {start[1]}], goal: [{path[-1][0]}, {path[-1][1]}]}}\n")
        if every:
            f.write("parking: [" + ", ".join(f"[{c[0]}, {c[1]}]" for c in starts) + "]\n")
            f.write("tasks:\n")
            for k, (release, a, b, _) in enumerate(tasks):
                f.write(f"  - {{name: task{k}, release: {release}, pickup: [{a[0]}, {a[1]}], "
                        f"delivery: [{b[0]}, {b[1]}]}}\n")
    with open(os.path.join(out, "p.yaml"), "w") as f:
        f.write("statistics:\n  algorithm: synthetic\nschedule:\n")
        for i, path in enumerate(paths):
            f.write(f"  agent{i}:\n")
            last = None
            for p in path:
                if p != last:
                    f.write(f"    - {{x: {p[0]}, y: {p[1]}, t: {p[2]}}}\n")
                last = p
        if every:
            f.write("tasks:\n")
            for k, (release, a, b, robot) in enumerate(tasks):
                f.write(f"  task{k}: {{release: {release}, robot: agent{robot}, assigned: {release}, "
                        f"picked_up: {a[2]}, delivered: {b[2]}, plan_time: 0}}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

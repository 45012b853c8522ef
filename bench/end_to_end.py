#!/usr/bin/env python3
"""End-to-end figures of `steadyturn` as a user runs it (issue 12 item 7).

Every figure is of the whole process (start, load, solve, format, write the
output file, exit), from the kernel's rusage of the child (os.wait4): CPU
time is user + system of all its threads, peak memory its maximum resident
set. Wall-clock figures mean something only on an otherwise idle machine;
CPU time is much less disturbed by other programs. The in-process figures
(the solver alone, no file) are bench/map_bench.cpp's (steadyturn_bench).

  /usr/bin/python3 bench/end_to_end.py [--binary build/steadyturn] [--repeat 5] [--skip-800]

Reports, in one run, each against the target or floor of issue 12:
  - 200 x 200 roll x steer map, 1 thread: solved points per CPU-second
  - 200 x 200 roll x speed map, 1 thread: solved points per CPU-second
  - 1 vs 2 threads on the 200 x 200 map: wall-clock speed-up (median of --repeat)
  - the hard grid (roll 5-60, steer -2..8) per point against the 200 x 200 grid
  - 800 x 800 map on 1 and 2 threads: peak memory and CSV size
  - trims per CPU-second from the CLI (`sweep`, three targets), and the
    unreachable target 75 km/h at 30 m
and, before and after them, the machine's clock: steadyturn_bench's
BM_MachineClock (beside the binary), CPU seconds a step of a latency-bound
chain of divisions. The core's speed moves (1.4x within one day here), and
CPU figures move with it: compare runs only at the same clock.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

GRID_200 = ["--roll", "5:54.75:0.25", "--steer", "0.5:6.71875:0.03125"]
# The roll x speed grid of bench/map_bench.cpp as CLI ranges: 200 rolls over
# 5-54.75 deg, 200 speeds over 20-248.85 km/h.
GRID_SPEED_200 = ["--roll", "5:54.75:0.25", "--speed", "20:248.85:1.15km/h"]
GRID_800 = ["--roll", "5:54.9375:0.0625", "--steer", "0.5:6.7421875:0.0078125"]
GRID_HARD = ["--roll", "5:60:0.25", "--steer", "-2:8:0.05"]
TRIM_TARGETS = ["40km/h@30m", "60km/h@40m", "30km/h@120m"]
# 21 variants of the front camber stiffness x 3 targets = 63 trims.
TRIM_SWEEP = ["--set", "front.LKYC=0.9:1.1:0.01"]
UNREACHABLE = ["--speed", "75km/h", "--radius", "30m"]

# Issue 12 "Targets".
TARGET_SOLVED_PER_CPU_S = 200e3
STRETCH_SOLVED_PER_CPU_S = 300e3
TARGET_THREAD_SPEEDUP = 1.8
TARGET_PEAK_MB = 64
TARGET_HARD_RATIO = 2.0
TARGET_TRIMS_PER_S = 10e3  # in-process (issue 12); here whole process
TARGET_UNREACHABLE_MS = 5.0


class Run:
    def __init__(self, cpu_s, wall_s, peak_kb, stdout):
        self.cpu_s, self.wall_s, self.peak_kb, self.stdout = cpu_s, wall_s, peak_kb, stdout


def run(binary, args, allow_failure=False):
    """Runs `binary args`; returns its Run (the child's own rusage, os.wait4)."""
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        start = time.monotonic()
        proc = subprocess.Popen([binary, *args], stdout=out, stderr=err)
        _, status, usage = os.wait4(proc.pid, 0)
        wall = time.monotonic() - start
        proc.returncode = os.waitstatus_to_exitcode(status)
        out.seek(0)
        err.seek(0)
        if proc.returncode != 0 and not allow_failure:
            sys.exit(f"steadyturn {' '.join(args)} failed ({proc.returncode}): {err.read().decode(errors='replace')}")
        return Run(usage.ru_utime + usage.ru_stime, wall, usage.ru_maxrss, out.read().decode(errors="replace"))


def run_map(binary, grid, out_path, threads):
    return run(binary, ["map", *grid, "--threads", str(threads), "-o", out_path])


def count_solved(path):
    solved = points = 0
    with open(path) as f:
        for line in f:
            if line.startswith("#") or line.startswith("status,") or line.startswith("target_speed_kmh,"):
                continue
            points += 1
            solved += line.startswith("solved,") or ",solved," in line[:40]
    return solved, points


def verdict(value, target, higher_is_better=True):
    met = value >= target if higher_is_better else value <= target
    return "met" if met else "NOT met"


def map_rate(binary, name, grid, out, repeat):
    runs = [run_map(binary, grid, out, 1) for _ in range(repeat)]
    solved, points = count_solved(out)
    best = min(r.cpu_s for r in runs)
    rate = solved / best
    print(f"{name}, 1 thread: {points} points, {solved} solved, CSV {os.path.getsize(out) / 1e6:.1f} MB")
    print(f"  whole process: {rate / 1e3:.1f} k solved points per CPU-second (best CPU {best:.3f} s of {repeat}; "
          f"{best / points * 1e6:.2f} us CPU per point)")
    return runs, best / points, rate


def machine_clock(binary):
    """BM_MachineClock's CPU ns a step, from the steadyturn_bench beside `binary` (None without it or it)."""
    bench = os.path.join(os.path.dirname(os.path.abspath(binary)), "steadyturn_bench")
    if not os.access(bench, os.X_OK):
        return None
    run = subprocess.run([bench, "--benchmark_filter=BM_MachineClock", "--benchmark_format=json"],
                         capture_output=True, text=True)
    try:
        benchmarks = json.loads(run.stdout).get("benchmarks", []) if run.returncode == 0 else []
    except json.JSONDecodeError:  # a bench older than BM_MachineClock prints no JSON
        benchmarks = []
    return benchmarks[0]["cpu_s_per_step"] * 1e9 if benchmarks else None


def print_clock(when, binary):
    ns = machine_clock(binary)
    reading = "no steadyturn_bench with BM_MachineClock beside the binary" if ns is None else f"{ns:.2f} ns a step"
    print(f"machine clock {when}: {reading}")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--binary", default="build/steadyturn")
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--skip-800", action="store_true", help="leave out the 800 x 800 maps (0.45 GB CSV each)")
    options = parser.parse_args()
    binary = options.binary
    print_clock("before", binary)

    with tempfile.TemporaryDirectory(prefix="steadyturn-bench-") as tmp:
        out = os.path.join(tmp, "map.csv")
        one, per_point_200, rate = map_rate(binary, "200x200 roll x steer map", GRID_200, out, options.repeat)
        print(f"  target >= {TARGET_SOLVED_PER_CPU_S / 1e3:.0f} k (stretch {STRETCH_SOLVED_PER_CPU_S / 1e3:.0f} k): "
              f"{verdict(rate, TARGET_SOLVED_PER_CPU_S)} (where the time goes and the floors: docs/map.md)")

        two = [run_map(binary, GRID_200, out, 2) for _ in range(options.repeat)]
        wall1 = statistics.median(r.wall_s for r in one)
        wall2 = statistics.median(r.wall_s for r in two)
        speedup = wall1 / wall2
        print(f"200x200 map, 1 vs 2 threads (wall, median of {options.repeat}): {wall1:.3f} s vs {wall2:.3f} s, "
              f"speed-up {speedup:.2f}x (target >= {TARGET_THREAD_SPEEDUP}x on an idle machine: "
              f"{verdict(speedup, TARGET_THREAD_SPEEDUP)}); CPU {min(r.cpu_s for r in one):.3f} s vs "
              f"{min(r.cpu_s for r in two):.3f} s (best)")

        _, _, speed_rate = map_rate(binary, "200x200 roll x speed map", GRID_SPEED_200, out, min(options.repeat, 3))
        print(f"  target >= {TARGET_SOLVED_PER_CPU_S / 1e3:.0f} k (the roll x steer map's): "
              f"{verdict(speed_rate, TARGET_SOLVED_PER_CPU_S)}")

        hard = run_map(binary, GRID_HARD, out, 1)
        solved, points = count_solved(out)
        ratio = hard.cpu_s / points / per_point_200
        print(f"hard grid {' '.join(GRID_HARD)}, 1 thread: {points} points, {solved} solved, "
              f"{hard.cpu_s / points * 1e6:.2f} us CPU per point = {ratio:.2f}x the 200x200 grid's "
              f"(target <= {TARGET_HARD_RATIO}x: {verdict(ratio, TARGET_HARD_RATIO, False)})")

        # Trims: a whole-process sweep, and one target alone for the start-up
        # cost, so the rate is given both with and without it.
        single = min((run(binary, ["trim", "--speed", "40km/h", "--radius", "30m"]) for _ in range(3)),
                     key=lambda r: r.cpu_s)
        sweep_args = ["sweep", *TRIM_SWEEP] + [a for t in TRIM_TARGETS for a in ("--trim", t)]
        sweep = run(binary, sweep_args + ["-o", os.path.join(tmp, "trims.csv")])
        with open(os.path.join(tmp, "trims.csv")) as f:
            trims = sum(1 for line in f if line.strip() and not line.startswith("#")) - 1
        solved_trims = 0
        with open(os.path.join(tmp, "trims.csv")) as f:
            solved_trims = sum(1 for line in f if ",solved," in line or line.startswith("solved,"))
        marginal = (sweep.cpu_s - single.cpu_s) / max(trims - 1, 1)
        print(f"trims from the CLI: sweep of {trims} trims ({solved_trims} solved; targets {', '.join(TRIM_TARGETS)}) "
              f"{sweep.cpu_s:.3f} s CPU: {trims / sweep.cpu_s:.0f} trims per CPU-second whole process, "
              f"{1 / marginal:.0f}/s without the start-up (one trim's process: {single.cpu_s * 1e3:.1f} ms CPU); "
              f"target >= {TARGET_TRIMS_PER_S:.0f}/s in-process: {verdict(1 / marginal, TARGET_TRIMS_PER_S)}")
        unreachable = min((run(binary, ["trim", *UNREACHABLE], allow_failure=True) for _ in range(3)),
                          key=lambda r: r.cpu_s)
        extra_ms = (unreachable.cpu_s - single.cpu_s) * 1e3
        print(f"unreachable trim {' '.join(UNREACHABLE)}: {unreachable.cpu_s * 1e3:.1f} ms CPU whole process, "
              f"{extra_ms:.1f} ms more than a reachable one (target <= {TARGET_UNREACHABLE_MS} ms: "
              f"{verdict(extra_ms, TARGET_UNREACHABLE_MS, False)})")

        if not options.skip_800:
            for threads in (1, 2):
                r = run_map(binary, GRID_800, out, threads)
                solved, points = count_solved(out)
                print(f"800x800 map, {threads} thread{'s' if threads > 1 else ''}: {points} points, {solved} solved, "
                      f"CSV {os.path.getsize(out) / 1e6:.0f} MB, peak RSS {r.peak_kb / 1e3:.1f} MB "
                      f"(target <= {TARGET_PEAK_MB} MB: {verdict(r.peak_kb / 1e3, TARGET_PEAK_MB, False)}), "
                      f"CPU {r.cpu_s:.2f} s, {solved / r.cpu_s / 1e3:.1f} k solved per CPU-second")
    print_clock("after", binary)


if __name__ == "__main__":
    main()

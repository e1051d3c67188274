"""The speed of tt.sweep here and on a Dask cluster: the tippe top over a
12 x 12 alpha x gamma grid at rtol 1e-8, run on 1 and 2 threads, then on a
LocalCluster of 1 and 2 worker processes of one thread each; every sweep
checked against the first, bit for bit.

    python examples/python/sweep_speed.py [REPEATS]

Needs the package with Dask: pip install './tt-py[dask]'. Prints, for each
way, the best wall time of REPEATS (default 3) sweeps, its runs per second
and per second per core (thread or worker), and the cluster's first sweep
(the workers importing tt) apart, and the time of a sweep of one short
run (what a call costs besides its runs).
"""

import sys
import time

import numpy as np
from distributed import Client, LocalCluster

import tt

GRID = {"alpha": (0.05, 0.6, 12), "gamma": (0.7, 1.4, 12)}
RTOL = 1e-8
ONE_RUN = {"lists": {"mu": [0.3]}, "t_end": 0.01}


def same(a, b):
    return a.names == b.names and all(
        np.array_equal(a[n].view(np.uint64), b[n].view(np.uint64)) if a[n].dtype.kind == "f"
        else np.array_equal(a[n], b[n])
        for n in a.names
    )


def timed(sweep, reference):
    start = time.perf_counter()
    result = sweep()
    wall = time.perf_counter() - start
    if reference is not None and not same(result, reference):
        raise SystemExit("a sweep gave other rows than the first")
    return wall, result


def report(what, cores, walls, runs):
    best = min(walls)
    print(f"{what:<32} {best:8.3f} s  {runs / best:7.1f} runs/s  {runs / best / cores:7.1f} runs/s/core"
          f"   (all: {', '.join(f'{w:.3f}' for w in walls)})")
    return best


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    _, reference = timed(lambda: tt.sweep(grid=GRID, rtol=RTOL, threads=1), None)
    runs = len(reference)
    print(f"{runs} runs, {reference.counts}")
    best = {}
    for threads in (1, 2):
        walls = [timed(lambda: tt.sweep(grid=GRID, rtol=RTOL, threads=threads), reference)[0]
                 for _ in range(repeats)]
        best[f"local {threads}"] = report(f"tt.sweep(threads={threads})", threads, walls, runs)
    one = [timed(lambda: tt.sweep(**ONE_RUN, threads=1), None)[0] for _ in range(repeats)]
    print(f"{'':<32} a sweep of one short run: {min(one) * 1e3:.1f} ms")
    for workers in (1, 2):
        with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                          dashboard_address=None) as cluster, Client(cluster) as client:
            first, _ = timed(lambda: tt.sweep(grid=GRID, rtol=RTOL, client=client), reference)
            walls = [timed(lambda: tt.sweep(grid=GRID, rtol=RTOL, client=client), reference)[0]
                     for _ in range(repeats)]
            name = f"client= ({workers} worker{'s' if workers > 1 else ''} x 1 thread)"
            best[f"dask {workers}"] = report(name, workers, walls, runs)
            one = [timed(lambda: tt.sweep(**ONE_RUN, client=client), None)[0] for _ in range(repeats)]
            print(f"{'':<32} first sweep on the new cluster: {first:.3f} s; "
                  f"a sweep of one short run: {min(one) * 1e3:.1f} ms")
    for kind in ("local", "dask"):
        print(f"{kind}: 1 -> 2 cores: {best[f'{kind} 1'] / best[f'{kind} 2']:.2f}x")
    for n in (1, 2):
        extra = best[f"dask {n}"] - best[f"local {n}"]
        print(f"Dask on {n} core{'s' if n > 1 else ''}: {extra * 1e3:+.0f} ms "
              f"({extra / best[f'local {n}'] * 100:+.1f} %) against tt.sweep(threads={n})")


if __name__ == "__main__":
    main()

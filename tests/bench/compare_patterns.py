#!/usr/bin/env python3
"""Mien's forehead pattern (seed §2.3.1) against numpy evaluating the same formula on the same 100k
layer points, in one run: numpy in float32 and float64 on one thread, Mien on one thread and on all
cores (MIEN_THREADS), each also beside a busy loop on another thread (a core another program holds).
Needs Debian's python3-numpy.

Usage: compare_patterns.py build/tests/bench/bench_detail"""
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np


def mien_ms(bench, dump, threads, busy=False):
    env = dict(os.environ, MIEN_BENCH_DUMP=dump)
    if threads:
        env["MIEN_THREADS"] = str(threads)
    name = "BM_ForeheadPatternBesideABusyCore" if busy else "BM_ForeheadPattern"
    out = subprocess.run([bench, "--benchmark_filter=^%s/" % name, "--benchmark_format=json",
                          "--benchmark_repetitions=5", "--benchmark_report_aggregates_only=true"],
                         env=env, check=True, capture_output=True, text=True).stdout
    for b in json.loads(out)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            return b["real_time"]
    raise RuntimeError("no median in the benchmark's output")


def numpy_ms(x, y, dtype):
    x = (x * 3.0).astype(dtype)  # the forehead's extent: 3 of the function's units across the region
    y = (y * 3.0).astype(dtype)
    a, b, t = dtype(1.0), dtype(6.0), dtype(0.5)

    def f():
        with np.errstate(divide="ignore", invalid="ignore"):
            theta = np.where(x == 0, np.sign(y) * dtype(np.pi / 2), np.arctan(y / x))
        inner = t * np.sin(theta) - np.sin(b * theta)
        return np.exp(a * np.abs(np.sin((x * x + y * y) - inner * inner)))

    best = float("inf")
    for _ in range(20):
        start = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - start)
    return best * 1e3


def main():
    bench = sys.argv[1]
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    with tempfile.TemporaryDirectory() as dump:
        one = mien_ms(bench, dump, 1)
        every = mien_ms(bench, dump, 0)
        one_busy = mien_ms(bench, dump, 1, True)
        every_busy = mien_ms(bench, dump, 0, True)
        pts = np.loadtxt(os.path.join(dump, "pattern_points.csv"), delimiter=",")
    n = len(pts)
    f32 = numpy_ms(pts[:, 0], pts[:, 1], np.float32)
    f64 = numpy_ms(pts[:, 0], pts[:, 1], np.float64)
    print("forehead pattern, %d points (M points/s)" % n)
    print("| Mien, one thread | Mien, all cores | numpy float32 | numpy float64 |")
    print("|---|---|---|---|")
    rate = lambda ms: n / ms / 1e3
    print("| %.1f (%.2f ms) | %.1f (%.2f ms) | %.1f (%.2f ms) | %.1f (%.2f ms) |"
          % (rate(one), one, rate(every), every, rate(f32), f32, rate(f64), f64))
    print("beside a busy core:")
    print("| Mien, one thread | Mien, all cores |")
    print("|---|---|")
    print("| %.1f (%.2f ms) | %.1f (%.2f ms) |" % (rate(one_busy), one_busy, rate(every_busy), every_busy))


if __name__ == "__main__":
    main()

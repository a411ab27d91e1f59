#!/usr/bin/env python3
"""Mien's k-means and average linkage against what a user would reach for, on the same points in one
run: scikit-learn's KMeans (Lloyd, one thread, the same initial centres and iteration count) and
fastcluster's average linkage (the same merge heights). Needs Debian's python3-sklearn and
python3-fastcluster.

Usage: compare_clustering.py build/tests/bench/bench_rig"""
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np


def child_peak_mb(args, env=None):
    """Runs a command and returns (stdout, its own peak resident memory in MB)."""
    with tempfile.TemporaryFile("w+") as out:
        child = subprocess.Popen(args, stdout=out, text=True, env=env)
        _, status, usage = os.wait4(child.pid, 0)
        child.returncode = os.waitstatus_to_exitcode(status)
        if child.returncode != 0:
            raise SystemExit("%s failed with %d" % (args[0], child.returncode))
        out.seek(0)
        return out.read(), usage.ru_maxrss / 1024


def main():
    bench = sys.argv[1]
    from sklearn.cluster import KMeans
    from threadpoolctl import threadpool_limits
    import fastcluster

    with tempfile.TemporaryDirectory() as dump:
        env = dict(os.environ, MIEN_BENCH_DUMP=dump)
        out, _ = child_peak_mb([bench, "--benchmark_filter=BM_KMeansIterations", "--benchmark_format=json"], env)
        runs = {int(b["name"].split("/")[1]): b for b in json.loads(out)["benchmarks"]}
        print("k-means, 32 centres, same initial centres and iterations, one thread")
        print("| points | iterations | Mien ms/iteration | scikit-learn ms/iteration | speed-up | Mien error | scikit-learn error |")
        print("|---|---|---|---|---|---|---|")
        for n in sorted(runs):
            b = runs[n]
            X = np.loadtxt(os.path.join(dump, "kmeans_points_%d.csv" % n), delimiter=",")
            C = np.loadtxt(os.path.join(dump, "kmeans_centres_%d.csv" % n), delimiter=",")
            iters = int(b["iterations"])
            mien_ms = b["real_time"] / iters  # the benchmark reports milliseconds
            best = float("inf")
            with threadpool_limits(1):
                for _ in range(5):
                    t = time.perf_counter()
                    km = KMeans(n_clusters=len(C), init=C, n_init=1, max_iter=iters, tol=0, algorithm="lloyd").fit(X)
                    best = min(best, time.perf_counter() - t)
            sk_ms = best * 1e3 / km.n_iter_
            print("| %d | %d / %d | %.3f | %.3f | %.1f× | %.6g | %.6g |" % (n, iters, km.n_iter_, mien_ms, sk_ms, sk_ms / mien_ms, b["error"], km.inertia_))

        print("\naverage linkage over 3-D points (exact, double precision)")
        print("| points | Mien s | Mien peak MB | fastcluster s | fastcluster peak MB | largest height difference |")
        print("|---|---|---|---|---|---|")
        for n in (2000, 10000, 20000):
            out, mien_mb = child_peak_mb([bench, "--benchmark_filter=BM_AverageLinkagePoints/%d/" % n, "--benchmark_format=json"], env)
            mien_s = json.loads(out)["benchmarks"][0]["real_time"] / 1e3
            script = ("import numpy as np, fastcluster, time, sys\n"
                      "X = np.loadtxt(sys.argv[1], delimiter=',')\n"
                      "t = time.perf_counter(); Z = fastcluster.linkage(X, method='average', metric='euclidean')\n"
                      "print(time.perf_counter() - t); np.savetxt(sys.argv[2], np.sort(Z[:, 2]))\n")
            heights = os.path.join(dump, "fastcluster_%d.csv" % n)
            out, fc_mb = child_peak_mb([sys.executable, "-c", script, os.path.join(dump, "linkage_points_%d.csv" % n), heights])
            fc_s = float(out.strip())
            diff = np.abs(np.loadtxt(heights) - np.loadtxt(os.path.join(dump, "linkage_heights_%d.csv" % n))).max()
            print("| %d | %.2f | %.0f | %.2f | %.0f | %.2g |" % (n, mien_s, mien_mb, fc_s, fc_mb, diff))


if __name__ == "__main__":
    sys.exit(main())

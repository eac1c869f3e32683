"""Two Dask workers against one: shadelab.batch(client=...) on jobs of 50 ms or more.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python/batch_dask.py [--jobs 40]

Starts a LocalCluster of N worker processes (one thread each, on 127.0.0.1, no dashboard) for
N = 1 and 2, runs the same batch (the bunny at 1920x1080 with ssaa 2, one azimuth per job) into
a fresh folder on each, after a warm-up batch that loads the bunny on every worker, and prints
the wall time of each and the ratio. The cluster's start is not timed. A machine with fewer
than two free cores cannot show the speed-up.
"""

import argparse
import os
import shutil
import tempfile
import time

import distributed

import shadelab

BUNNY = "/usr/share/glmark2/models/bunny.obj"


def jobs(count, prefix):
    return [{"mesh": BUNNY, "size": (1920, 1080), "ssaa": 2, "azimuth": i * 360 / count,
             "output": f"{prefix}/{i:03}.png"} for i in range(count)]


def timed(workers, count, folder):
    with distributed.LocalCluster(n_workers=workers, processes=True, threads_per_worker=1,
                                  host="127.0.0.1", dashboard_address=None,
                                  local_directory=os.path.join(folder, "dask")) as cluster, \
            distributed.Client(cluster) as client:
        out = os.path.join(folder, f"out{workers}")
        # Every worker reads the bunny once before the clock starts (two chunks per worker).
        shadelab.batch(jobs(2 * workers * 4, "warm"), out, client=client)
        start = time.perf_counter()
        reports = shadelab.batch(jobs(count, "timed"), out, client=client)
        seconds = time.perf_counter() - start
    assert all(r["status"] == "ok" for r in reports), reports
    frame = sorted(r["ms"] for r in reports)[len(reports) // 2]
    return seconds, frame


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=40)
    args = parser.parse_args()
    folder = tempfile.mkdtemp(prefix="shadelab_dask_bench_")
    try:
        one, frame_one = timed(1, args.jobs, folder)
        two, frame_two = timed(2, args.jobs, folder)
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    print(f"{args.jobs} jobs of bunny 1920x1080 ssaa 2 (median job {frame_one:.1f} ms with one "
          f"worker, {frame_two:.1f} ms with two)")
    print(f"1 worker:  {one:.2f} s  ({args.jobs / one:.1f} jobs/s)")
    print(f"2 workers: {two:.2f} s  ({args.jobs / two:.1f} jobs/s)")
    print(f"ratio: {one / two:.2f}x")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""The scaling model of docs/distributed.md, from tuner_mpi_bench's JSON output.

  mpirun --bind-to none -np 2 build/bin/tuner_mpi_bench --benchmark_repetitions=5 \
      --benchmark_enable_random_interleaving=true --benchmark_out=mpi-bench.json
  /usr/bin/python3 bench/mpi_model.py mpi-bench.json

Measured (medians): the batch of 30 ten-second episodes with oneTBB (1 rank x 2 threads) and
MPI (2 ranks x 1 thread), and the same batch cut to 10-step episodes, whose time is the
per-batch overhead. The model (one thread per rank, rank 0 evaluating; W = 8, the lane group:
a slice is whole lane groups, and a lane group of W candidates costs what W episodes cost):
  g  = a lane group's cost in core-seconds = 2 x (TBB batch time) / 4 (30 candidates: 4 groups)
  size(P, R) = ceil(P / 8 R) rounded up to a multiple of W, n(P, R) = ceil(P / size): the
            slices of a batch of P candidates on R ranks (mpi::slice_size)
  s  = rank 0's cost per slice = (MPI short-batch time) / n(30, 2)
  T(P, R) = ceil(n / R) (size / W) g + s n   a batch's time: each rank's whole slices, then
                                             rank 0's handling of every slice
  E_run(P, R) = (ceil(P / W) g / R) / T(P, R)
  E_campaign(M, R) = M / (R ceil(M / R))    M independent runs, one per rank, no per-batch traffic
"""
import json
import math
import sys


def medians(path):
    with open(path) as f:
        doc = json.load(f)
    out = {}
    for b in doc["benchmarks"]:
        if b.get("aggregate_name") == "median":
            out[b["run_name"].split("/min_time")[0].split("/real_time")[0]] = b
    return out


def seconds(b):
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b["time_unit"]]
    return b["real_time"] * scale


def main():
    m = medians(sys.argv[1])
    tbb, mpi = seconds(m["BM_TbbBatch/0"]), seconds(m["BM_MpiBatch/0"])
    tbb_short, mpi_short = seconds(m["BM_TbbBatch/1"]), seconds(m["BM_MpiBatch/1"])
    print(f"batch of 30: TBB 1x2 {tbb * 1e3:.1f} ms, MPI 2x1 {mpi * 1e3:.1f} ms: "
          f"MPI/TBB throughput {tbb / mpi:.3f}")
    print(f"bytes per batch: sent {m['BM_MpiBatch/0']['bytes_sent/batch']:.0f}, received "
          f"{m['BM_MpiBatch/0']['bytes_received/batch']:.0f} (rank 0's share is not sent)")
    print(f"10-step batch: TBB {tbb_short * 1e6:.0f} us, MPI {mpi_short * 1e6:.0f} us")
    width = int(m["BM_MpiBatch/1"]["lane_group"])

    def slice_size(p, r):  # mpi::slice_size
        balanced = -(-max(1, -(-p // (8 * r))) // width) * width
        if balanced < 2 * width and -(-p // (2 * width)) >= r:
            return 2 * width
        return balanced

    def slices(p, r):
        return -(-p // slice_size(p, r))

    assert slices(30, 2) == int(m["BM_MpiBatch/1"]["slices/batch"]), "slice_size changed"
    g = 2 * tbb / math.ceil(30 / width)
    s = mpi_short / slices(30, 2)
    print(f"lane group cost g = {g * 1e3:.1f} ms core ({width} episodes); per-slice cost on "
          f"rank 0 s = {s * 1e6:.0f} us")

    def e_run(p, r):
        n, size = slices(p, r), slice_size(p, r)
        return (math.ceil(p / width) * g / r) / (math.ceil(n / r) * (size / width) * g + s * n)

    print("\n| ranks | E one run, P = 30 | smallest P with E >= 0.9 | E campaign, 30 runs | "
          "runs for E >= 0.9 |")
    print("|---|---|---|---|---|")
    for r in (8, 64, 512):
        need = next((p for p in range(r, 1000 * r + 1, r) if e_run(p, r) >= 0.9), None)
        camp = 30 / (r * math.ceil(30 / r))
        runs = next(k for k in range(1, 100 * r) if k / (r * math.ceil(k / r)) >= 0.9)
        print(f"| {r} | {e_run(30, r):.2f} | {need if need else '> ' + str(1000 * r)} | "
              f"{camp:.2f} | {runs} |")


if __name__ == "__main__":
    main()

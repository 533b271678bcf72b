#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Benchmarks of the Python module (never part of pass/fail):

1. Ctrl-C delay: SIGINT during long compares (msdm2, exact distance, Hausdorff) on 1.3M
   faces; the time from the signal to KeyboardInterrupt (target <= 1 s).
2. Memory: a compare of 1.3M faces built from numpy arrays against the same compare by the
   command line (peak RSS of each process); the module may add one copy of the input.

    bench/python/run.sh [BUILD]      (BUILD defaults to build/)
"""
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time

import numpy as np

import meshdiff

FINE, COARSE = "gen:icosphere?subdivisions=8", "gen:icosphere?subdivisions=6"


def interrupt_delays():
    base, other = meshdiff.load(FINE), meshdiff.load(COARSE)
    print(f"1. Ctrl-C delay ({base.n_faces} vs {other.n_faces} faces, SIGINT after 0.3 s)")
    cases = [("msdm2", {}), ("distance", {}), ("hausdorff", {"hausdorff.tolerance": 1e-7}),
             ("mean_curvature", {})]
    worst = 0.0
    for metric, params in cases:
        t0 = time.perf_counter()
        meshdiff.compare(base, other, metrics=[metric], params=params)
        full = time.perf_counter() - t0
        sent = []
        timer = threading.Timer(0.3, lambda: (sent.append(time.perf_counter()),
                                              os.kill(os.getpid(), signal.SIGINT)))
        timer.start()
        try:
            meshdiff.compare(base, other, metrics=[metric], params=params)
            print(f"   {metric:<15} finished in {full:.2f} s, before the signal")
        except KeyboardInterrupt:
            delay = time.perf_counter() - sent[0]
            worst = max(worst, delay)
            print(f"   {metric:<15} uninterrupted {full:6.2f} s, KeyboardInterrupt "
                  f"{1000 * delay:7.1f} ms after SIGINT")
        timer.join()
    print(f"   worst delay {1000 * worst:.1f} ms (target <= 1000 ms)")


CHILD = r"""
import sys, numpy as np, meshdiff
V, F, V2, F2 = (np.load(sys.argv[1] + n) for n in ("/V.npy", "/F.npy", "/V2.npy", "/F2.npy"))
before = next(int(l.split()[1]) for l in open("/proc/self/status") if l.startswith("VmRSS"))
r = meshdiff.compare(meshdiff.Mesh(V, F), meshdiff.Mesh(V2, F2), seed=1,
                     keep_fields=sys.argv[2] == "keep")
print(before, V.nbytes + F.nbytes + V2.nbytes + F2.nbytes)
"""


BASELINE_KB = 0


def memory(cli):
    global BASELINE_KB
    t = subprocess.run(["/usr/bin/time", "-f", "%M", sys.executable, "-c",
                        "import numpy, meshdiff"], capture_output=True, text=True, check=True)
    BASELINE_KB = int(t.stderr.strip().splitlines()[-1])
    with tempfile.TemporaryDirectory() as d:
        base, other = meshdiff.load(FINE), meshdiff.load(COARSE)
        meshdiff.save(base, d + "/a.ply")
        meshdiff.save(other, d + "/b.ply")
        for name, m in (("", base), ("2", other)):
            np.save(f"{d}/V{name}.npy", np.array(m.V))
            np.save(f"{d}/F{name}.npy", np.array(m.F, dtype=np.int64))
        del base, other
        print(f"2. Memory, default metrics, {FINE} vs {COARSE}")
        # --report: the full input summaries, as the module's Report has them
        t = subprocess.run(["/usr/bin/time", "-f", "%M", cli, "compare", d + "/a.ply",
                            d + "/b.ply", "--quiet", "--seed", "1", "--report", d + "/r.json"],
                           capture_output=True, text=True, check=True)
        cli_kb = int(t.stderr.strip().splitlines()[-1])
        print(f"   CLI peak RSS (compare --report)    {cli_kb / 1024:8.1f} MB")
        for keep in ("free", "keep"):
            python_run(d, keep, cli_kb)


def python_run(d, keep, cli_kb):
    # both under /usr/bin/time: a child forked from this big process would inherit its
    # peak in ru_maxrss (Linux keeps it across exec)
    t = subprocess.run(["/usr/bin/time", "-f", "%M", sys.executable, "-c", CHILD, d, keep],
                       capture_output=True, text=True, check=True)
    before_kb, input_bytes = (int(v) for v in t.stdout.split())
    peak_kb = int(t.stderr.strip().splitlines()[-1])
    print(f"   Python, keep_fields={keep == 'keep'}:")
    print(f"   Python peak RSS                    {peak_kb / 1024:8.1f} MB "
          f"(interpreter, numpy and the arrays before the compare: {before_kb / 1024:.1f} MB)")
    print(f"   numpy input arrays (one copy)      {input_bytes / 2**20:8.1f} MB")
    extra = peak_kb - cli_kb
    print(f"   Python over the CLI                {extra / 1024:8.1f} MB = "
          f"{1024 * extra / input_bytes:.2f} x the input arrays")
    print(f"   less the interpreter and numpy     {(extra - BASELINE_KB) / 1024:8.1f} MB = "
          f"{1024 * (extra - BASELINE_KB) / input_bytes:.2f} x the input arrays "
          "(allowed: 1)")


if __name__ == "__main__":
    memory(sys.argv[1])
    print()
    interrupt_delays()

"""AllanTools side of bench_adev_vs_allantools.sh (never copies AllanTools).

  adev_allantools.py whole FILE RATE      np.loadtxt + allantools.oadev(taus='octave'),
                                          CSV tau,dev on stdout, timings on stderr
  adev_allantools.py compute FILE RATE R  loadtxt once, then R timed oadev calls;
                                          prints "compute_s <median> min_s <min>"
  adev_allantools.py bench FILE RATE R IMUALIGN BENCH_COMPUTE
                                          both sides R times, alternating; medians
                                          of wall and CPU time, and the ratios
AllanTools is imported from $ALLANTOOLS_DIR (a checkout of github:aewallin/allantools).
"""
import os
import resource
import statistics
import subprocess
import sys
import time

sys.path.insert(0, os.environ["ALLANTOOLS_DIR"])
import numpy as np  # noqa: E402
import allantools  # noqa: E402


def timed(cmd):
    """Runs cmd; returns (wall s, CPU s of the child, stdout)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, check=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, p.stdout


def field(out, name):
    words = out.decode().split()
    return float(words[words.index(name) + 1])


def bench(path, rate, runs, imualign, compute):
    me = [sys.executable, os.path.abspath(__file__)]
    rows = {"imualign whole": [], "allantools whole": [], "imualign compute": [], "imualign compute 2T": [],
            "allantools compute": []}
    for _ in range(runs):
        w, c, out = timed([imualign, "adev", path, "--rate-hz", str(rate), "--kind", "oadev", "--taus", "octave", "--csv"])
        rows["imualign whole"].append((w, c))
        ours = [float(l.split(",")[3]) for l in out.decode().splitlines()[1:]]
        w, c, out = timed(me + ["whole", path, str(rate)])
        rows["allantools whole"].append((w, c))
        theirs = [float(l.split(",")[1]) for l in out.decode().splitlines()]
        rel = max(abs(a - b) / b for a, b in zip(ours, theirs))
        _, _, out = timed([compute, path, str(rate), "3"])
        rows["imualign compute"].append((field(out, "compute_s"), None))
        _, _, out = timed([compute, path, str(rate), "3", "2"])  # the sweep on two threads, as the CLI runs it
        rows["imualign compute 2T"].append((field(out, "compute_s"), None))
        _, _, out = timed(me + ["compute", path, str(rate), "3"])
        rows["allantools compute"].append((field(out, "compute_s"), None))
    med = {k: (statistics.median(w for w, _ in v), statistics.median(c for _, c in v) if v[0][1] is not None else None)
           for k, v in rows.items()}
    print("file %s, %d runs, %d octave taus, largest relative difference of the curves %.2g" % (path, runs, len(ours), rel))
    for k, (w, c) in med.items():
        print("%-20s median wall %8.3f s%s" % (k, w, "" if c is None else ", CPU %.3f s" % c))
    print("ratio whole command (AllanTools / imualign): wall %.1fx, CPU %.1fx" % (
        med["allantools whole"][0] / med["imualign whole"][0], med["allantools whole"][1] / med["imualign whole"][1]))
    print("ratio compute only (phase + octave sweep): %.1fx on one thread, %.1fx with the sweep on two" % (
        med["allantools compute"][0] / med["imualign compute"][0], med["allantools compute"][0] / med["imualign compute 2T"][0]))
    print("load: %s" % open("/proc/loadavg").read().strip())


def main():
    mode, path, rate = sys.argv[1], sys.argv[2], float(sys.argv[3])
    if mode == "bench":
        bench(path, rate, int(sys.argv[4]), sys.argv[5], sys.argv[6])
        return
    t0 = time.perf_counter()
    y = np.loadtxt(path)
    t1 = time.perf_counter()
    if mode == "whole":
        taus, devs, _, _ = allantools.oadev(y, rate=rate, data_type="freq", taus="octave")
        t2 = time.perf_counter()
        sys.stdout.write("".join("%.17g,%.17g\n" % (t, d) for t, d in zip(taus, devs)))
        print("loadtxt_s %.6f oadev_s %.6f" % (t1 - t0, t2 - t1), file=sys.stderr)
        return
    times = []
    for _ in range(int(sys.argv[4])):
        a = time.perf_counter()
        allantools.oadev(y, rate=rate, data_type="freq", taus="octave")
        times.append(time.perf_counter() - a)
    times.sort()
    print("compute_s %.6f min_s %.6f" % (times[len(times) // 2], times[0]))


if __name__ == "__main__":
    main()

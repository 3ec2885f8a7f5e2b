"""Threshold friction velocity u*t of a case by bisection, trials side by side on all cores.

usage: utilities/thresholdSearch CASE [--lower U] [--upper U] [--tolerance DU] [--jobs N]
                                [--np N] [--curve U1,U2,...] [--runner CMD] [--keep-trials]

Each trial is a copy of the case (constant/, system/ and 0/; the bed file and, in the coupled
modes, the mesh constant/polyMesh and a spun-up flow constant/spinUp linked, not copied) with
wind/uStar set by the stock `foamDictionary`, run with `entrainFoam -stopAfter 1 -noVTK` (a trial only
needs to know whether a grain took off within the observation window, endTime). Each round runs
N trials at N points spread evenly inside the bracket [lower, upper] and keeps the part between
the highest u* without entrainment and the lowest u* with it, until upper - lower <= tolerance.
The threshold u*t is the middle of the final bracket (the lowest u* with entrainment lies in it).
--np N runs each trial as its own MPI job on N ranks (`mpirun -np N entrainFoam -parallel`,
docs/parallel.md), and --jobs then defaults to cores / N; in the coupled modes the case must be
decomposed for N ranks (decomposePar; its processor*/ folders are linked into the trials).

Outputs in CASE/postProcessing/threshold/:
  threshold.csv   uStar,entrained,responseTime  (every trial, sorted by uStar)
  threshold.json  uStarThreshold, lower, upper, tolerance, trials, window, wallTime (of the
                  search), trialWallTime (the trials' wall times summed: its cost in core-s)
  responseTime.png  response time of the first lifted grain against u* (the paper's Fig. 3b)
--curve adds trials above the threshold for the response-time curve. --runner replaces
entrainFoam (used by the tests with a synthetic case of known threshold).
"""
import argparse
import concurrent.futures
import os
import shutil
import sys
import time
from pathlib import Path

from . import bisection, cases, dictionary, plots
from .files import write_json
from .tables import write_csv


def log(msg):
    print("thresholdSearch: " + msg, flush=True)


def arguments(argv=None):
    ap = argparse.ArgumentParser(prog="thresholdSearch", description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    ap.add_argument("--lower", type=float, default=0.05, help="u* [m/s] without entrainment (0.05)")
    ap.add_argument("--upper", type=float, default=0.4, help="u* [m/s] with entrainment (0.4)")
    ap.add_argument("--tolerance", type=float, default=0.01, help="final bracket width [m/s] (0.01)")
    ap.add_argument("--jobs", type=int, default=0, help="trials at a time (cores / np)")
    ap.add_argument("--np", type=int, default=1, help="MPI ranks per trial (1: serial)")
    ap.add_argument("--curve", default="", help="extra u* values for the response-time curve")
    ap.add_argument("--runner", default=cases.ENTRAIN_FOAM,
                    help="solver to run (default build/bin/entrainFoam)")
    ap.add_argument("--keep-trials", action="store_true", help="keep the trial folders")
    return ap.parse_args(argv)


def write_outputs(out, results, threshold, lo, hi, tolerance, window, wall_time):
    """threshold.csv, threshold.json and responseTime.png (DESIGN section 9)."""
    results = sorted(results, key=lambda r: r["uStar"])
    write_csv(out / "threshold.csv", ["uStar", "entrained", "responseTime"], results)
    summary = dict(uStarThreshold=threshold, lower=lo, upper=hi, tolerance=tolerance,
                   window=window, trials=len(results), wallTime=wall_time,
                   trialWallTime=sum(r["wall"] for r in results))
    write_json(out / "threshold.json", summary)
    plots.response_time(results, threshold, out / "responseTime.png", window)
    return summary


def main(argv=None):
    cases.setup_environment()
    a = arguments(argv)
    case = Path(a.case).resolve()
    if not (case / "constant" / "demProperties").is_file():
        sys.exit("thresholdSearch: %s is not a case (no constant/demProperties)" % case)
    if a.jobs == 0:
        a.jobs = max(1, (os.cpu_count() or 1) // max(a.np, 1))
    if not (a.lower < a.upper and a.tolerance > 0 and a.jobs >= 1 and a.np >= 1):
        sys.exit("thresholdSearch: need lower < upper, tolerance > 0, jobs >= 1, np >= 1")
    runner = a.runner.split()
    if a.np > 1:
        runner = cases.mpi_runner(a.np, runner)
    out = case / "postProcessing" / "threshold"
    trials = out / "trials"
    trials.mkdir(parents=True, exist_ok=True)
    try:
        window = cases.end_time(case)
    except dictionary.DictionaryError as e:
        sys.exit("thresholdSearch: %s" % e)
    start = time.time()
    results = []

    def batch(points):
        with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
            done = list(pool.map(lambda u: cases.run_trial(case, trials, u, runner), points))
        for r in done:
            t = "t_c = %.4g s" % r["responseTime"] if r["entrained"] else "none in %.3g s" % window
            log("u* = %.5f m/s: %s  (%.0f s)" % (r["uStar"], t, r["wall"]))
        results.extend(done)
        return done

    log("bracket [%g, %g] m/s, tolerance %g m/s, window %g s, %d trials at a time%s"
        % (a.lower, a.upper, a.tolerance, window, a.jobs,
           ", each on %d MPI ranks" % a.np if a.np > 1 else ""))
    try:
        threshold, lo, hi, _ = bisection.search(batch, a.lower, a.upper, a.tolerance, a.jobs,
                                                note=log, window=window)
    except bisection.BracketError as e:
        sys.exit("thresholdSearch: %s" % e)
    curve = [float(u) for u in a.curve.split(",") if u.strip()]
    if curve:
        batch(curve)
    summary = write_outputs(out, results, threshold, lo, hi, a.tolerance, window,
                            time.time() - start)
    if not a.keep_trials:
        shutil.rmtree(trials, ignore_errors=True)
    log("u*t = %.4f m/s (between %.4f and %.4f), %d trials, %.0f s"
        % (threshold, lo, hi, len(results), summary["wallTime"]))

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
  finishedTrials.json  every finished trial (u*, take-offs, response time, wall time) with a
                  fingerprint of the case: a search run again on the same case reuses them
                  (remove the file to run them again); a change of constant/, system/ or 0/,
                  or of the solver (its command line or its executable), runs them again
--curve adds trials above the threshold for the response-time curve. --runner replaces
entrainFoam (used by the tests with a synthetic case of known threshold).
A search stopped by SIGINT, SIGTERM or SIGHUP ends the trials it started (their process groups)
and exits with 128 + the signal's number; what finished is in finishedTrials.json.
"""
import argparse
import concurrent.futures
import hashlib
import json
import os
import shutil
import sys
import threading
import time
from pathlib import Path

from . import bisection, cases, dictionary, plots
from .files import read_json, write_json
from .tables import write_csv

# What a trial's result depends on besides u*: the case's files that the solver reads (the whole
# of constant/: dictionaries, bed, bed summary, mesh, spun-up flow).
TRIAL_INPUTS = ("constant", "system", "0")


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
    # (bondsBroken and failureMode: a crust's bonds broken in the trial and how most of them
    # broke, cases.failure_mode; entrainedCrust: the take-offs that were crust grains;
    # crustTravel, sandTravel [m]: the mean downwind travel of the crust's grains and of the free
    # sand's over the trial. Empty for trials reused from a search that did not record them.)
    extra = ("bondsBroken", "failureMode", "entrainedCrust", "crustTravel", "sandTravel")
    write_csv(out / "threshold.csv", ["uStar", "entrained", "responseTime"] + list(extra),
              [dict(r, **{k: r.get(k) if r.get(k) is not None else "" for k in extra})
               for r in results])
    summary = dict(uStarThreshold=threshold, lower=lo, upper=hi, tolerance=tolerance,
                   window=window, trials=len(results), wallTime=wall_time,
                   trialWallTime=sum(r["wall"] for r in results))
    write_json(out / "threshold.json", summary)
    plots.response_time(results, threshold, out / "responseTime.png", window)
    return summary


def fingerprint(case, runner):
    """A digest of what the trials of this case read (TRIAL_INPUTS, followed through links), of
    the solver's command line and of the programs it names (entrainFoam's executable, which holds
    the project's libraries, or mpirun and it): a rebuilt solver runs the trials again."""
    h = hashlib.sha256(" ".join(runner).encode())
    for word in runner:
        program = shutil.which(word) if os.sep not in word else word
        if program and os.path.isfile(program):
            h.update(Path(program).read_bytes())
    for name in TRIAL_INPUTS:
        top = case / name
        files = sorted(p for p in top.rglob("*") if p.is_file()) if top.is_dir() else [top]
        for f in files:
            h.update(str(f.relative_to(case)).encode())
            h.update(f.read_bytes() if f.is_file() else b"(none)")
    for proc in sorted(case.glob("processor[0-9]*")):
        for f in sorted(p for p in proc.rglob("*") if p.is_file()):
            h.update(str(f.relative_to(case)).encode() + f.read_bytes())
    return h.hexdigest()


class FinishedTrials:
    """postProcessing/threshold/finishedTrials.json: the trials of earlier runs of this search on
    the same case (the same fingerprint), by u*, written again after every trial that ends."""

    def __init__(self, path):
        self.path, self.lock = path, threading.Lock()
        self.key = None
        self.rows = {}

    def load(self, key):
        self.key = key
        old = read_json(self.path)
        if old is not None and old.get("fingerprint") == key:
            self.rows = {float(r["uStar"]): r for r in old.get("trials", [])}
        elif old is not None:
            log("the case changed since %s was written: its %d trials are run again"
                % (self.path.name, len(old.get("trials", []))))
        return self

    def get(self, u):
        r = self.rows.get(u)
        return None if r is None else dict(r, reused=True)

    def add(self, r):
        with self.lock:
            self.rows[r["uStar"]] = {k: r.get(k) for k in ("uStar", "entrained", "responseTime",
                                                           "wall", "bondsBroken", "failureMode",
                                                           "entrainedCrust", "crustTravel",
                                                           "sandTravel")}
            text = json.dumps(dict(fingerprint=self.key, trials=sorted(
                self.rows.values(), key=lambda row: row["uStar"])), indent=1) + "\n"
            tmp = self.path.with_suffix(".json.tmp")
            tmp.write_text(text)
            os.replace(tmp, self.path)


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
    finished = FinishedTrials(out / "finishedTrials.json").load(fingerprint(case, runner))
    if finished.rows:
        log("%d trials of an earlier run of this search are reused (%s)"
            % (len(finished.rows), finished.path))
    cases.stop_on_signals(log)

    def trial(u):
        r = finished.get(u)
        if r is None:
            r = cases.run_trial(case, trials, u, runner)
            finished.add(r)
        return r

    def batch(points):
        with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
            done = list(pool.map(trial, points))
        for r in done:
            t = "t_c = %.4g s" % r["responseTime"] if r["entrained"] else "none in %.3g s" % window
            log("u* = %.5f m/s: %s  (%.0f s%s)"
                % (r["uStar"], t, r["wall"], ", reused" if r.get("reused") else ""))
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

"""Take-off and response-time distributions with gusts, beside the same case without them.

usage: utilities/gustTakeoff OUT --case DIR --threshold U [--mean-threshold U] [--ratios 1.25,1.5]
                             [--seeds 6] [--events 40] [--jobs N] [--runner CMD]

DIR is a case with gusts (wind/turbulence surfaceLayer or kEpsilon) whose threshold with gusts is
U (its u50, e.g. from entrainmentProbability). At each ratio of U, entrainFoam runs the case with
gust seeds 1 .. K until --events grains have taken off (or to endTime), in
OUT/runs/gusts/uStar_<u*>_seed<k>/. With --mean-threshold (the case's u*t without gusts, by
bisection) it also runs the same case with wind/turbulence none at the same ratios of that
threshold, in OUT/runs/mean/uStar_<u*>/: one run per ratio, the mean wind having no draw. So the
distributions are compared at the same distance above each wind's own threshold, as the paper's
Fig. 5 and 6 compare winds. A run done with the same events is kept (resumable).

The response time of a run is the time of its first take-off; with gusts, K runs give K of them
at each ratio. The take-off velocity and angle are those of every event of every run.

Writes in OUT:
  events.csv    wind,seed,uStar,ratio,time,ux,uy,angleDeg: every take-off event
  takeoff.csv   wind,uStarThreshold,ratio,uStar,runs,events,responseMedian,responseMin,
                responseMax,meanUx,sdUx,meanUy,sdUy,meanAngleDeg,sdAngleDeg
  takeoff.png   the take-off angle's and vertical velocity's distributions (gusts against mean)
                and the response times of the runs, per ratio
"""

import argparse
import concurrent.futures
import csv
import os
import sys
from pathlib import Path

import numpy as np

from . import cases, dictionary, plots
from .files import read_json, write_json
from .statistics import mean_sd_sem
from .tables import write_csv

EVENT_COLUMNS = ["wind", "seed", "uStar", "ratio", "time", "ux", "uy", "angleDeg"]
COLUMNS = ["wind", "uStarThreshold", "ratio", "uStar", "runs", "events", "responseMedian",
           "responseMin", "responseMax", "meanUx", "sdUx", "meanUy", "sdUy", "meanAngleDeg",
           "sdAngleDeg"]


class GustTakeoffError(Exception):
    pass


def log(msg):
    print("gustTakeoff: %s" % msg, flush=True)


def parse_ratios(text):
    try:
        ratios = [float(r) for r in text.split(",")]
    except ValueError:
        raise GustTakeoffError("--ratios takes numbers separated by commas, got '%s'" % text)
    if not ratios or min(ratios) <= 0:
        raise GustTakeoffError("--ratios must be positive, got '%s'" % text)
    return ratios


def plan(out, thresholds, ratios, seeds):
    """The runs: (wind, seed, ratio, u*, folder) for the gusts' seeds and the mean wind."""
    runs = []
    for wind, threshold in thresholds.items():
        for ratio in ratios:
            u = round(ratio * threshold, 6)
            for seed in (seeds if wind == "gusts" else [None]):
                name = "uStar_%.6f" % u + ("" if seed is None else "_seed%d" % seed)
                runs.append((wind, seed, ratio, u, out / "runs" / wind / name))
    return runs


def done(folder, events):
    return ((folder / "postProcessing" / "entrainment" / "summary.json").is_file() and
            read_json(folder / "takeoffRequest.json") == dict(events=events))


def run(case, wind, seed, u, folder, events, runner):
    trial = cases.make_trial(case, folder.parent, u, seed)
    if wind == "mean":  # no gusts: the model and its coefficients out (none takes no others)
        dict_path = trial / "constant" / "demProperties"
        model = dictionary.read(dict_path)["wind"]["turbulence"]
        dictionary.set_entry(dict_path, "wind/turbulence", "none")
        if dictionary.lookup(dictionary.read(dict_path), "wind/%sCoeffs" % model) is not None:
            dictionary.remove_entry(dict_path, "wind/%sCoeffs" % model)
    try:
        cases.launch(trial, u, runner, events)
    except RuntimeError as e:
        raise GustTakeoffError(str(e)) from None
    write_json(trial / "takeoffRequest.json", dict(events=events))


def read_events(folder):
    path = folder / "postProcessing" / "entrainment" / "takeoff.csv"
    return list(csv.DictReader(path.open())) if path.is_file() else []


def tabulate(runs, thresholds):
    """Every event, and per wind and ratio the statistics of the runs."""
    events, rows = [], []
    for wind, threshold in thresholds.items():
        for ratio in sorted({r[2] for r in runs}):
            mine = [r for r in runs if r[0] == wind and r[2] == ratio]
            pooled, responses = [], []
            for _, seed, _, u, folder in mine:
                summary = read_json(folder / "postProcessing" / "entrainment" / "summary.json")
                if summary and summary.get("responseTime") is not None:
                    responses.append(float(summary["responseTime"]))
                for e in read_events(folder):
                    pooled.append(e)
                    events.append(dict(wind=wind, seed=seed, uStar=u, ratio=ratio,
                                       time=float(e["time"]), ux=float(e["ux"]),
                                       uy=float(e["uy"]), angleDeg=float(e["angleDeg"])))
            row = dict(wind=wind, uStarThreshold=threshold, ratio=ratio,
                       uStar=round(ratio * threshold, 6), runs=len(mine), events=len(pooled),
                       responseMedian=float(np.median(responses)) if responses else None,
                       responseMin=min(responses) if responses else None,
                       responseMax=max(responses) if responses else None)
            for column, name in (("ux", "Ux"), ("uy", "Uy"), ("angleDeg", "AngleDeg")):
                mean, sd, _ = mean_sd_sem([float(e[column]) for e in pooled])
                row["mean" + name], row["sd" + name] = mean, sd
            rows.append(row)
    return events, rows


def run_all(argv=None):
    ap = argparse.ArgumentParser(prog="gustTakeoff", description=__doc__.split("\n\n")[0])
    ap.add_argument("out")
    ap.add_argument("--case", required=True, help="the case with gusts")
    ap.add_argument("--threshold", type=float, required=True,
                    help="its u*t with gusts (u50) [m/s]")
    ap.add_argument("--mean-threshold", type=float, default=None,
                    help="its u*t without gusts [m/s]: also run it with wind/turbulence none")
    ap.add_argument("--ratios", default="1.25,1.5", help="multiples of each threshold")
    ap.add_argument("--seeds", type=int, default=6, help="gust seeds 1 .. K per ratio")
    ap.add_argument("--events", type=int, default=40, help="take-offs per run at most")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="runs at a time")
    ap.add_argument("--runner", default=cases.ENTRAIN_FOAM,
                    help="solver to run (default build/bin/entrainFoam)")
    a = ap.parse_args(argv)
    out, case = Path(a.out).resolve(), Path(a.case).resolve()
    ratios = parse_ratios(a.ratios)
    if a.seeds < 1 or a.events < 1 or a.jobs < 1:
        raise GustTakeoffError("--seeds, --events and --jobs must be at least 1")
    if a.threshold <= 0 or (a.mean_threshold is not None and a.mean_threshold <= 0):
        raise GustTakeoffError("--threshold and --mean-threshold must be positive [m/s]")
    if not (case / "constant" / "demProperties").is_file():
        raise GustTakeoffError("%s has no constant/demProperties" % case)
    try:
        cases.gust_seed_key(dictionary.read(case / "constant" / "demProperties"))
    except cases.NoGusts as e:
        raise GustTakeoffError("--case %s: %s" % (case, e))
    thresholds = dict(gusts=a.threshold)
    if a.mean_threshold is not None:
        thresholds["mean"] = a.mean_threshold
    runs = plan(out, thresholds, ratios, list(range(1, a.seeds + 1)))
    todo = [r for r in runs if not done(r[4], a.events)]
    log("%d runs (%d to do), %d at a time" % (len(runs), len(todo), a.jobs))
    runner = a.runner.split()
    cases.stop_on_signals(log)
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        futures = {pool.submit(run, case, wind, seed, u, folder, a.events, runner):
                   (wind, u, seed) for wind, seed, _, u, folder in todo}
        for n, f in enumerate(concurrent.futures.as_completed(futures)):
            f.result()
            wind, u, seed = futures[f]
            log("[%d/%d] %s at u* = %g m/s%s done" % (n + 1, len(todo), wind, u,
                                                      "" if seed is None else ", seed %d" % seed))
    events, rows = tabulate(runs, thresholds)
    out.mkdir(parents=True, exist_ok=True)
    write_csv(out / "events.csv", EVENT_COLUMNS, events)
    write_csv(out / "takeoff.csv", COLUMNS, rows)
    plots.gust_takeoff(events, rows, out / "takeoff.png")
    for r in rows:
        if r["events"]:
            log("%s at %.3g u*t (%.4g m/s): %d events in %d runs, angle %.3g ± %.2g deg, "
                "u_y %.3g ± %.2g m/s, response %.3g s (%.3g-%.3g)"
                % (r["wind"], r["ratio"], r["uStar"], r["events"], r["runs"], r["meanAngleDeg"],
                   r["sdAngleDeg"] or 0, r["meanUy"], r["sdUy"] or 0, r["responseMedian"],
                   r["responseMin"], r["responseMax"]))
        else:
            log("%s at %.3g u*t: no take-off" % (r["wind"], r["ratio"]))
    log("wrote %s/events.csv, takeoff.csv and takeoff.png" % out)


def main(argv=None):
    cases.setup_environment()
    try:
        run_all(argv)
    except (GustTakeoffError, dictionary.DictionaryError, cases.Stopped) as e:
        sys.exit("gustTakeoff: %s" % e)

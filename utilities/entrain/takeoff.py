"""Take-off velocities and angles under each wind of cases/coupledVsPrescribed (the paper's Fig. 5
and 6, prescribed against solved wind).

usage: utilities/coupledTakeoff FOLDER [--ratios 1.25,1.5,2] [--events 40] [--jobs N]
                                       [--runner CMD]

FOLDER holds modes/<mode>/ (prescribed, oneWay, twoWay: those present) whose threshold search is
done (postProcessing/threshold/threshold.json, by the case's Allrun). For each mode, entrainFoam
runs the mode's case at each ratio of that mode's u*t until --events grains have taken off (or to
endTime), in modes/<mode>/takeoff/uStar_<u*>/. A run above the highest u* the search tried gets
a fluid step shortened in proportion (or, when the case sets coupling/interval, fewer DEM steps
per fluid step), which keeps the flow's Courant number at most what the search had
(docs/coupling.md, "The fluid step"). Runs done with the same events and fluid step are skipped.

Writes FOLDER/postProcessing/coupledVsPrescribed/
  takeoff.csv   mode,uStarThreshold,uStar,uStarRatio,events,crustEvents,responseTime,
                meanUx,sdUx,semUx,meanUy,sdUy,semUy,meanAngleDeg,sdAngleDeg,semAngleDeg,bondsBroken
  takeoff.png   streamwise take-off velocity and take-off angle against u*/u*t, mean ± standard
                error, one line per mode
"""

import argparse
import concurrent.futures
import csv
import os
import sys
from pathlib import Path

from . import cases, dictionary, plots
from .files import read_json, write_json
from .tables import write_csv

MODES = ["prescribed", "oneWay", "twoWay"]
COLUMNS = ["mode", "uStarThreshold", "uStar", "uStarRatio", "events", "crustEvents",
           "responseTime", "meanUx", "sdUx", "semUx", "meanUy", "sdUy", "semUy", "meanAngleDeg",
           "sdAngleDeg", "semAngleDeg", "bondsBroken"]


class TakeoffError(Exception):
    pass


def log(msg):
    print("coupledTakeoff: " + msg, flush=True)


def fluid_step(case):
    return dictionary.get_number(case / "system" / "controlDict", "deltaT")


def coupling_interval(case):
    """coupling/interval of the case's demProperties (0, or none: derived from deltaT)."""
    value = dictionary.lookup(dictionary.read(case / "constant" / "demProperties"),
                              "coupling/interval")
    return int(dictionary.number(value, "%s/constant/demProperties: coupling/interval" % case)) \
        if value is not None else 0


def request(events, step, interval):
    return dict(events=events, fluidStep=float("%.6g" % step), interval=interval)


def done(folder, wanted):
    """A run is done when it finished with the events and fluid step asked for now."""
    return ((folder / "postProcessing" / "entrainment" / "summary.json").is_file() and
            read_json(folder / "takeoffRequest.json") == wanted)


def run(mode_case, u, wanted, runner):
    """One run at u* with the fluid step (or coupling interval) of `wanted`; returns its folder."""
    trial = cases.make_trial(mode_case, mode_case / "takeoff", u)
    dictionary.set_entry(trial / "system" / "controlDict", "deltaT", "%.6g" % wanted["fluidStep"])
    if wanted["interval"] > 0:  # the fluid step is interval DEM steps: shorten that instead
        dictionary.set_entry(trial / "constant" / "demProperties", "coupling/interval",
                             str(wanted["interval"]))
    try:
        cases.launch(trial, u, runner, wanted["events"])
    except RuntimeError as e:
        raise TakeoffError(str(e)) from None
    write_json(trial / "takeoffRequest.json", wanted)
    return trial


def run_all(argv=None):
    ap = argparse.ArgumentParser(prog="coupledTakeoff", description=__doc__.split("\n\n")[0])
    ap.add_argument("folder")
    ap.add_argument("--ratios", default="1.25,1.5,2", help="multiples of each mode's u*t")
    ap.add_argument("--events", type=int, default=40, help="take-offs per run at most")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="runs at a time")
    ap.add_argument("--runner", default=cases.ENTRAIN_FOAM,
                    help="solver to run (default build/bin/entrainFoam)")
    ap.add_argument("--title", default="take-off under each wind",
                    help="the plot's title (the bed)")
    a = ap.parse_args(argv)
    folder = Path(a.folder).resolve()
    try:
        ratios = [float(r) for r in a.ratios.split(",")]
    except ValueError:
        raise TakeoffError("--ratios takes numbers separated by commas, got '%s'" % a.ratios)
    if not ratios or min(ratios) <= 0:
        raise TakeoffError("--ratios must be positive, got '%s'" % a.ratios)
    if a.events < 1 or a.jobs < 1:
        raise TakeoffError("--events and --jobs must be at least 1")
    runner = a.runner.split()
    searches = {}
    for mode in MODES:
        t = folder / "modes" / mode / "postProcessing" / "threshold"
        if (t / "threshold.json").is_file():
            tried = [float(r["uStar"]) for r in csv.DictReader((t / "threshold.csv").open())]
            searches[mode] = (read_json(t / "threshold.json"), max(tried))
    if not searches:
        raise TakeoffError("no modes/<mode>/postProcessing/threshold/threshold.json under %s: "
                           "run the case's Allrun first" % folder)
    jobs = []
    for mode, (threshold, highest) in searches.items():
        case = folder / "modes" / mode
        step, interval = fluid_step(case), coupling_interval(case)
        for ratio in ratios:
            u = round(ratio * threshold["uStarThreshold"], 6)
            shorter = min(1.0, highest / u)
            wanted = request(a.events, step * shorter,
                             max(1, int(interval * shorter)) if interval > 0 else 0)
            if not done(case / "takeoff" / ("uStar_%.6f" % u), wanted):
                jobs.append((mode, case, u, wanted))
    log("%d runs to do, %d at a time" % (len(jobs), a.jobs))
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        futures = {pool.submit(run, case, u, wanted, runner): (mode, u)
                   for mode, case, u, wanted in jobs}
        for f in concurrent.futures.as_completed(futures):
            f.result()
            log("%s at u* = %g m/s done" % futures[f])
    rows = []
    for mode, (threshold, _) in searches.items():
        for ratio in ratios:
            u = round(ratio * threshold["uStarThreshold"], 6)
            out = folder / "modes" / mode / "takeoff" / ("uStar_%.6f" % u) / "postProcessing" / \
                "entrainment"
            summary = read_json(out / "summary.json")
            row = dict(mode=mode, uStarThreshold=threshold["uStarThreshold"], uStar=u,
                       uStarRatio=ratio, responseTime=summary["responseTime"],
                       bondsBroken=summary["bondsBroken"])
            row.update(cases.takeoff_statistics(out / "takeoff.csv"))
            rows.append(row)
    out = folder / "postProcessing" / "coupledVsPrescribed"
    out.mkdir(parents=True, exist_ok=True)
    write_csv(out / "takeoff.csv", COLUMNS, rows)
    plots.takeoff_by_mode(rows, out / "takeoff.png", a.title, MODES)
    for r in rows:
        if r["events"]:
            log("%s at %.3g u*t: %d events, u = %.3g ± %.2g m/s, angle %.3g ± %.2g deg"
                % (r["mode"], r["uStarRatio"], r["events"], r["meanUx"], r["semUx"] or 0,
                   r["meanAngleDeg"], r["semAngleDeg"] or 0))
        else:
            log("%s at %.3g u*t: no take-off" % (r["mode"], r["uStarRatio"]))
    log("wrote %s/takeoff.csv and takeoff.png" % out)


def main(argv=None):
    cases.setup_environment()
    try:
        run_all(argv)
    except (TakeoffError, dictionary.DictionaryError) as e:
        sys.exit("coupledTakeoff: %s" % e)

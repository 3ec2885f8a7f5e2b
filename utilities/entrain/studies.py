"""Runs a whole sweep case: one sub-case per point, its threshold (and the runs above it), then
the study's table and plots.

usage: utilities/runStudy CASE [POINT ...] [--jobs N] [--runner CMD] [--tables-only] [--dry-run]

CASE holds constant/demProperties, system/controlDict and system/studyDict, which says what
varies (docs/studies.md):

    study       threshold;              // threshold | takeoff | responseTime
    parameters  (crust/strength);       // keys of constant/demProperties set per point
    points      (0 100 200);            // one value per point, or ((v1 v2) ...) for 2 keys
    threshold   { lower 0.05; upper 1; tolerance 0.01; }   // [m/s] thresholdSearch bracket
    fit         linear;                 // threshold studies: linear | plateau | none
    pointSetup  (porousSpinUp . 3.2);   // optional: a function of cases/bin/RunFunctions and
                                        // its arguments, run in each point after its bed
    uStarRatios (1.5 2 3);              // takeoff, responseTime: runs at these multiples of u*t
    events      40;                     // takeoff: each run ends at this many take-offs

A POINT on the command line (the values of the parameters, comma separated: `100` or `100,5`)
replaces the list of the dictionary, to run a subset. Each point is CASE/points/<name>/, a copy of
the case's constant/ and system/ with the parameters set by the stock foamDictionary. When no
parameter changes the sand bed (particles/, bed/, dimension, contact/, numerics/stiffnessScale:
the keys of the bed file's recipe), the points share CASE/constant/bed.dat (made once by
createBed; each point's crust is installed on it when it is loaded). Then
thresholdSearch finds u*t, and for takeoff and responseTime studies entrainFoam runs at the ratios
of u*t (points/<name>/runs/). Points run side by side (--jobs, default all cores); a point that
is done (points/<name>/point.json, written last and atomically) is skipped, and an interrupted one
continues from its last finished step (threshold, then each run). A change of the case's
dictionaries makes the points run again.

Outputs in CASE/postProcessing/: study.csv (one row per point, or per point and u* for the
takeoff and responseTime studies), study.json (the fits), and PNG plots.
"""

import argparse
import concurrent.futures
import csv
import hashlib
import json
import os
import shutil
import sys
import time
from pathlib import Path

from . import cases, dictionary, fits as fitting, plots
from .dictionary import DictionaryError, lookup, number
from .files import read_json, write_atomic, write_json
from .tables import write_csv

STUDIES = ("threshold", "takeoff", "responseTime")
FITS = ("linear", "plateau", "none")
# Keys whose change needs a bed of its own: those of the bed's recipe, which the bed file records
# and createBed and entrainFoam check (the bed is settled with the contact law and relaxed at the
# stiffness scale).
BED_KEYS = ("particles/", "bed/", "dimension", "contact/", "numerics/stiffnessScale")
LABELS = {
    "crust/strength": ("crust strength CS", "G"),
    "crust/thickness": ("crust thickness CT", "D"),
    "particles/diameter": ("grain diameter d", "m"),
}


class StudyError(Exception):
    """A mistake in the case or the command line, reported without a traceback."""


def log(msg):
    print("runStudy: " + msg, flush=True)


# ------------------------------------------------------------------ the study's settings


class Study:
    def __init__(self, case, cli_points):
        self.case = case
        if not case.is_dir():
            raise StudyError("%s: no such case folder" % case)
        for f in ("constant/demProperties", "system/controlDict", "system/studyDict"):
            if not (case / f).is_file():
                raise StudyError("%s is not a study case: it has no %s" % (case, f))
        self.dict_file = case / "system" / "studyDict"
        d = dictionary.parse(self.dict_file.read_text(), str(self.dict_file))
        where = str(self.dict_file)
        self.kind = d.get("study")
        if self.kind not in STUDIES:
            raise StudyError("%s: study must be one of %s, got %s"
                             % (where, " | ".join(STUDIES), self.kind))
        params = d.get("parameters")
        self.parameters = [params] if isinstance(params, str) else params
        if not self.parameters or not all(isinstance(p, str) for p in self.parameters):
            raise StudyError("%s: parameters must list keys of constant/demProperties, "
                             "e.g. parameters (crust/strength);" % where)
        base = dictionary.read(case / "constant" / "demProperties")
        for p in self.parameters:
            where_in_base = dictionary.locate(base, p)
            if where_in_base is None or not isinstance(lookup(base, where_in_base), str):
                raise StudyError("%s: parameter %s is not a key of %s/constant/demProperties"
                                 % (where, p, case))
        if cli_points:
            self.points = [self.point_from_text(t, "command line point") for t in cli_points]
        else:
            listed = d.get("points")
            if not isinstance(listed, list) or not listed:
                raise StudyError("%s: points must be a list, e.g. points (0 100 200);" % where)
            self.points = [self.point_from_list(p, where) for p in listed]
        seen = set()
        for p in self.points:
            if p in seen:
                raise StudyError("point %s is listed twice" % self.point_text(p))
            seen.add(p)
        th = d.get("threshold")
        if not isinstance(th, dict):
            raise StudyError("%s: needs threshold { lower U; upper U; tolerance DU; }" % where)
        self.lower = number(th.get("lower"), where + ": threshold/lower")
        self.upper = number(th.get("upper"), where + ": threshold/upper")
        self.tolerance = number(th.get("tolerance"), where + ": threshold/tolerance")
        if not (0 <= self.lower < self.upper and self.tolerance > 0):
            raise StudyError("%s: threshold needs 0 <= lower < upper and tolerance > 0" % where)
        self.fit = d.get("fit", "none")
        if self.fit not in FITS:
            raise StudyError("%s: fit must be one of %s, got %s" % (where, " | ".join(FITS),
                                                                     self.fit))
        self.ratios = []
        self.events = 1
        if self.kind != "threshold":
            ratios = d.get("uStarRatios")
            ratios = [ratios] if isinstance(ratios, str) else ratios
            if not isinstance(ratios, list) or not ratios:
                raise StudyError("%s: a %s study needs uStarRatios (r1 r2 ...);" % (where,
                                                                                 self.kind))
            self.ratios = [number(r, where + ": uStarRatios") for r in ratios]
            if any(r < 1 for r in self.ratios):
                raise StudyError("%s: uStarRatios must be >= 1 (runs above u*t)" % where)
        if self.kind == "takeoff":
            events = number(d.get("events"), where + ": events")
            if events < 1 or events != int(events):
                raise StudyError("%s: events must be a whole number >= 1" % where)
            self.events = int(events)
        setup = d.get("pointSetup", [])
        self.point_setup = [setup] if isinstance(setup, str) else setup
        if not isinstance(self.point_setup, list) or not all(isinstance(w, str)
                                                             for w in self.point_setup):
            raise StudyError("%s: pointSetup must be a function of cases/bin/RunFunctions and its "
                             "arguments, e.g. pointSetup (porousSpinUp . 3.2);" % where)
        self.shared_bed = not any(p.startswith(BED_KEYS) for p in self.parameters)
        # Anything that changes a point's answer: the case's dictionaries and the search settings.
        digest = hashlib.sha1()
        for f in ("constant/demProperties", "system/controlDict"):
            digest.update((case / f).read_bytes())
        digest.update(json.dumps([self.kind, self.lower, self.upper, self.tolerance,
                                  self.ratios, self.events] +
                                 ([self.point_setup] if self.point_setup else [])).encode())
        self.settings_hash = digest.hexdigest()

    def point_from_list(self, item, where):
        values = item if isinstance(item, list) else [item]
        if len(values) != len(self.parameters):
            raise StudyError("%s: point %s has %d values for the %d parameters %s"
                             % (where, values, len(values), len(self.parameters),
                                " ".join(self.parameters)))
        return tuple(number(v, "%s: point %s" % (where, values)) for v in values)

    def point_from_text(self, text, where):
        values = [v for v in text.split(",")]
        if len(values) != len(self.parameters):
            raise StudyError("%s '%s': give %d comma-separated values, one for each of %s"
                             % (where, text, len(self.parameters), " ".join(self.parameters)))
        return tuple(number(v.strip(), "%s '%s'" % (where, text)) for v in values)

    @staticmethod
    def point_text(point):
        return ",".join("%g" % v for v in point)

    def point_name(self, point):
        return "_".join("%s%g" % (p.split("/")[-1], v) for p, v in zip(self.parameters, point))

    def is_sand(self, point):
        """A point without a crust: no strength or no thickness."""
        values = dict(zip(self.parameters, point))
        return values.get("crust/strength", 1) == 0 or values.get("crust/thickness", 1) == 0

    def label(self, point):
        """The point in words, for legends and the log: "sand", "CS 100 G, CT 5 D"."""
        if self.is_sand(point):
            return "sand"
        parts = []
        for key, v in zip(self.parameters, point):
            label, unit = LABELS.get(key, (key, ""))
            parts.append("%s %g %s" % (label.split()[-1], v, unit))
        return ", ".join(parts)

    @staticmethod
    def axis_label(key):
        label, unit = LABELS.get(key, (key, ""))
        return "%s [%s]" % (label, unit) if unit else label


# ------------------------------------------------------------------ one point


class PointRunner:
    def __init__(self, study, runner, search_jobs, bed_maker):
        self.study = study
        self.runner = runner
        self.search_jobs = search_jobs
        self.bed_maker = bed_maker

    def prepare(self, point, sub):
        """The point's sub-case: the case's files with the parameters set, and its bed."""
        s = self.study
        settings = dict(point=list(point), settingsHash=s.settings_hash)
        if read_json(sub / "settings.json") == settings and (sub / "constant" /
                                                             "bedSummary.json").is_file():
            return
        if sub.exists():
            log("%s: the case changed since it ran, running it again" % sub.name)
            shutil.rmtree(sub)
        (sub / "constant").mkdir(parents=True)
        for f in (s.case / "constant").iterdir():
            target = sub / "constant" / f.name
            if f.name in ("bed.dat", "bed.dat.writing", "bedSummary.json", "bedGeometry"):
                # the shared bed is linked (its summary keeps its creation time); a point that
                # changes the bed makes its own
                if s.shared_bed and f.name == "bed.dat":
                    os.symlink(f.resolve(), target)
                elif s.shared_bed and f.name == "bedSummary.json":
                    shutil.copy2(f, target)
            elif f.is_dir():
                shutil.copytree(f, target, symlinks=True)
            else:
                shutil.copy2(f, target)
        shutil.copytree(s.case / "system", sub / "system",
                        ignore=shutil.ignore_patterns("studyDict"))
        if (s.case / "0").is_dir():
            shutil.copytree(s.case / "0", sub / "0")
        dictionary.set_entries(sub / "constant" / "demProperties",
                               {key: "%.10g" % v for key, v in zip(s.parameters, point)})
        cases.run_logged(self.bed_maker + ["-case", str(sub)], sub, "log.createBed")
        if s.point_setup:
            # what the point needs beyond its bed (a mesh over its surface, a spun-up flow)
            functions = cases.ROOT / "cases" / "bin" / "RunFunctions"
            cases.run_logged(["bash", "-c", '. "%s" && "$@"' % functions, "pointSetup"] +
                             s.point_setup, sub, "log.pointSetup")
        write_atomic(sub / "settings.json", json.dumps(settings) + "\n")

    def threshold(self, sub):
        """thresholdSearch on the sub-case; the bracket is widened when a bound is wrong."""
        s = self.study
        out = sub / "postProcessing" / "threshold" / "threshold.json"
        if read_json(out) is not None:
            return read_json(out)
        lower, upper = s.lower, s.upper
        for attempt in range(4):
            command = [str(cases.UTILITIES / "thresholdSearch"), str(sub), "--lower", "%.6g" % lower,
                       "--upper", "%.6g" % upper, "--tolerance", "%.6g" % s.tolerance,
                       "--jobs", str(self.search_jobs), "--runner", " ".join(self.runner)]
            try:
                cases.run_logged(command, sub, "log.thresholdSearch")
                return read_json(out)
            except RuntimeError as e:
                text = str(e)
                if attempt < 3 and "at the upper bound" in text:
                    lower, upper = upper, 2 * upper  # no take-off at upper: u*t is above it
                elif attempt < 3 and "at the lower bound" in text and lower > 0:
                    lower, upper = 0.5 * lower, lower  # take-off at lower: u*t is below it
                else:
                    raise
                log("%s: bracket moved to [%g, %g] m/s" % (sub.name, lower, upper))
        raise AssertionError("unreachable")

    def extra_runs(self, sub, threshold):
        """Runs at the ratios of u*t: take-off events, or the first take-off's time."""
        s = self.study
        runs = sub / "runs"
        runs.mkdir(exist_ok=True)
        stop_after = s.events if s.kind == "takeoff" else 1
        todo = []
        for ratio in s.ratios:
            u = round(ratio * threshold["uStarThreshold"], 6)
            folder = runs / ("uStar_%.6f" % u)
            if read_json(folder / "postProcessing" / "entrainment" / "summary.json") is None:
                todo.append(u)
        with concurrent.futures.ThreadPoolExecutor(max_workers=self.search_jobs) as pool:
            list(pool.map(lambda u: cases.run_trial(sub, runs, u, self.runner, stop_after),
                          todo))
        results = []
        for ratio in s.ratios:
            u = round(ratio * threshold["uStarThreshold"], 6)
            folder = runs / ("uStar_%.6f" % u) / "postProcessing" / "entrainment"
            summary = read_json(folder / "summary.json")
            row = dict(uStar=u, uStarRatio=ratio, responseTime=summary["responseTime"],
                       bondsBroken=summary["bondsBroken"],
                       simulatedTime=summary["simulatedTime"], wallTime=summary["wallTime"])
            row.update(cases.takeoff_statistics(folder / "takeoff.csv"))
            results.append(row)
        return results

    def __call__(self, point):
        s = self.study
        sub = s.case / "points" / s.point_name(point)
        start = time.time()
        self.prepare(point, sub)
        threshold = self.threshold(sub)
        runs = self.extra_runs(sub, threshold) if s.ratios else []
        bed = read_json(sub / "constant" / "bedSummary.json")
        trials = list(csv.DictReader((sub / "postProcessing" / "threshold" /
                                      "threshold.csv").open()))
        result = dict(name=sub.name, point=list(point), settingsHash=s.settings_hash,
                      uStarThreshold=threshold["uStarThreshold"], lower=threshold["lower"],
                      upper=threshold["upper"], tolerance=threshold["tolerance"],
                      trials=threshold.get("trials"),
                      crustGrains=bed.get("crustGrains"), bonds=bed.get("bonds"),
                      bondRadius=bed.get("bondRadius"),
                      searchTrials=[dict(uStar=float(t["uStar"]), entrained=int(t["entrained"]),
                                         responseTime=float(t["responseTime"])
                                         if t["responseTime"] else None,
                                         bondsBroken=int(t["bondsBroken"])
                                         if t.get("bondsBroken") else None,
                                         failureMode=t.get("failureMode") or "",
                                         **{k: float(t[k]) if t.get(k) else None
                                            for k in ("entrainedCrust", "crustTravel",
                                                      "sandTravel")})
                                    for t in trials],
                      runs=runs, wallTime=time.time() - start)
        write_json(sub / "point.json", result)
        return result


def done_result(study, point):
    result = read_json(study.case / "points" / study.point_name(point) / "point.json")
    if result and result.get("settingsHash") == study.settings_hash:
        return result
    return None


# ------------------------------------------------------------------ table


def table_rows(study, results):
    leaves = [p.split("/")[-1] for p in study.parameters]
    sand = [r["uStarThreshold"] for r in results if study.is_sand(r["point"])]
    rows = []
    for r in results:
        base = dict(zip(leaves, r["point"]))
        base.update(uStarThreshold=r["uStarThreshold"], lower=r["lower"], upper=r["upper"])
        if study.kind == "threshold":
            # How the crust failed at u*t: the trial that took off at the lowest u* (the
            # search's upper bound), the bonds it broke and how most of them broke.
            above = [t for t in r["searchTrials"] if t["entrained"]]
            first = min(above, key=lambda t: t["uStar"]) if above else {}
            base.update(tolerance=r["tolerance"], trials=r["trials"],
                        ratioToSand=r["uStarThreshold"] / sand[0] if sand else None,
                        crustGrains=r["crustGrains"], bonds=r["bonds"],
                        bondRadius=r["bondRadius"], wallTime=r["wallTime"],
                        bondsBrokenAtThreshold=first.get("bondsBroken"),
                        failureMode=first.get("failureMode", ""),
                        crustEntrainedAtThreshold=first.get("entrainedCrust"),
                        crustTravelAtThreshold=first.get("crustTravel"),
                        sandTravelAtThreshold=first.get("sandTravel"))
            rows.append(base)
        elif study.kind == "takeoff":
            for run in r["runs"]:
                row = dict(base)
                for k in ("uStar", "uStarRatio", "events", "crustEvents", "responseTime",
                          "meanUx", "sdUx", "semUx", "meanUy", "sdUy", "semUy",
                          "meanAngleDeg", "sdAngleDeg", "semAngleDeg", "meanSpeed",
                          "bondsBroken"):
                    row[k] = run[k]
                rows.append(row)
        else:
            times = [(t["uStar"], t["responseTime"], "search") for t in r["searchTrials"]
                     if t["entrained"]]
            times += [(run["uStar"], run["responseTime"], "run") for run in r["runs"]
                      if run["responseTime"] is not None]
            for u, tc, source in sorted(times):
                row = dict(base)
                row.update(uStar=u, uStarRatio=u / r["uStarThreshold"], source=source,
                           responseTime=tc)
                rows.append(row)
    return rows


def write_table(path, rows):
    if rows:
        write_csv(path, list(rows[0].keys()), rows)


def fits(study, results):
    out = {}
    if study.kind == "threshold":
        x = [r["point"][0] for r in results]
        y = [r["uStarThreshold"] for r in results]
        if study.fit == "linear":
            out["linear"] = fitting.linear_fit(x, y)
            # The paper's claim is about crusts: the same fit without the sand point.
            crust = [(xi, yi) for r, xi, yi in zip(results, x, y)
                     if not study.is_sand(r["point"])]
            if len(crust) >= 2 and len(crust) < len(x):
                out["linearWithoutSand"] = fitting.linear_fit([c[0] for c in crust], [c[1] for c in crust])
        elif study.fit == "plateau":
            out["plateau"] = fitting.plateau_fit(x, y)
            out["twoSlope"] = fitting.two_slope_fit(x, y)
            out["linear"] = fitting.linear_fit(x, y)
        return out
    for r in results:
        label = study.label(r["point"])
        if study.kind == "takeoff":
            runs = [run for run in r["runs"] if run["events"]]
            u = [run["uStar"] for run in runs]
            out[label] = {k: fitting.linear_fit(u, [run[k] for run in runs])
                          for k in ("meanUx", "meanUy", "meanAngleDeg")}
        else:
            rows = [row for row in table_rows(study, [r]) if row["responseTime"]]
            out[label] = fitting.exponential_fit([row["uStar"] for row in rows],
                                         [row["responseTime"] for row in rows])
    return out


def fit_lines(study, fitted):
    """The fits in words, for the end of the log."""
    lines = []
    if study.kind == "threshold":
        key = study.parameters[0]
        lin, pl = fitted.get("linear"), fitted.get("plateau")
        for name, f in (("linear fit", lin), ("without the sand point",
                                              fitted.get("linearWithoutSand"))):
            if f:
                lines.append("%s: u*t = %.4g m/s + %.4g m/s per unit of %s (R^2 = %.3f)"
                             % (name, f["intercept"], f["slope"], key, f["r2"]))
        if pl:
            lines.append("u*t rises by %.4g m/s per unit of %s up to %s = %.3g, then stays at "
                         "%.4g m/s (rms residual %.2g m/s)"
                         % (pl["slope"], key, key, pl["breakpoint"], pl["plateau"],
                            pl["rmsResidual"]))
        ts = fitted.get("twoSlope")
        if ts:
            lines.append("u*t rises by %.4g m/s per unit of %s up to %s = %.3g, then by %.4g "
                         "(rms residual %.2g m/s)"
                         % (ts["slope"], key, key, ts["breakpoint"], ts["slopeBeyond"],
                            ts["rmsResidual"]))
    elif study.kind == "takeoff":
        for label, f in fitted.items():
            words = ["d%s/du* = %.3g" % (k[4:], f[k]["slope"])
                     for k in ("meanUx", "meanUy", "meanAngleDeg") if f.get(k)]
            lines.append("%s: %s" % (label, ", ".join(words) if words else
                                     "fewer than two runs with take-offs"))
    else:
        for label, f in fitted.items():
            lines.append("%s: t_c = %.3g s exp(-u*/%.3g m/s)" % (label, f["amplitude"],
                                                               f["decayVelocity"])
                         if f else "%s: no exponential decline fitted" % label)
    return lines


# ------------------------------------------------------------------ plots


# ------------------------------------------------------------------ main


def make_shared_bed(study, bed_maker):
    case = study.case
    if (case / "constant" / "bed.dat").is_file():
        return
    log("creating the study's sand bed (log: %s/log.createBed)" % case)
    cases.run_logged(bed_maker + ["-case", str(case)], case, "log.createBed")


def run(argv=None):
    ap = argparse.ArgumentParser(prog="runStudy", description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    ap.add_argument("points", nargs="*", help="points to run instead of the dictionary's list "
                    "(the parameters' values, comma separated)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1,
                    help="runs at a time (default: all cores)")
    ap.add_argument("--runner", default=cases.ENTRAIN_FOAM,
                    help="solver to run (default build/bin/entrainFoam)")
    ap.add_argument("--bed-maker", default=str(cases.BUILD_BIN / "createBed"),
                    help="bed tool (default build/bin/createBed)")
    ap.add_argument("--tables-only", action="store_true",
                    help="run nothing: the table and plots from the points done")
    ap.add_argument("--dry-run", action="store_true",
                    help="check the case and list its points and their state, run nothing")
    a = ap.parse_intermixed_args(argv)
    if a.jobs < 1:
        raise StudyError("--jobs must be at least 1")
    study = Study(Path(a.case).resolve(), a.points)
    if a.dry_run:
        for p in study.points:
            log("%s %s: %s" % (study.kind, study.point_name(p),
                               "done" if done_result(study, p) else "to run"))
        return
    out = study.case / "postProcessing"
    out.mkdir(exist_ok=True)
    # (a stopped study ends its searches and runs, and they theirs: its grace outlasts theirs)
    cases.stop_on_signals(log, grace=30.0)
    start = time.time()
    results, failures = {}, []
    todo = []
    for p in study.points:
        r = done_result(study, p)
        if r is not None:
            results[p] = r
            log("%s: done already" % study.point_name(p))
        elif not a.tables_only:
            todo.append(p)
    if todo:
        bed_maker = a.bed_maker.split()
        if study.shared_bed:
            make_shared_bed(study, bed_maker)
        workers = min(a.jobs, len(todo))
        runner = PointRunner(study, a.runner.split(), max(1, a.jobs // workers), bed_maker)
        log("%s study of %s: %d points to run, %d at a time"
            % (study.kind, study.case.name, len(todo), workers))
        with concurrent.futures.ThreadPoolExecutor(max_workers=workers) as pool:
            futures = {pool.submit(runner, p): p for p in todo}
            for fut in concurrent.futures.as_completed(futures):
                p = futures[fut]
                try:
                    results[p] = fut.result()
                    log("%s: u*t = %.4f m/s (%.0f s)" % (study.point_name(p),
                                                         results[p]["uStarThreshold"],
                                                         results[p]["wallTime"]))
                except Exception as e:  # one failed point must not lose the others
                    failures.append((p, e))
                    log("%s FAILED: %s" % (study.point_name(p), e))
    # The table holds every done point of the dictionary's list and of the command line.
    listed = Study(study.case, []).points
    for p in listed:
        if p not in results:
            r = done_result(study, p)
            if r is not None:
                results[p] = r
    ordered = [results[p] for p in sorted(results)]
    if ordered:
        write_table(out / "study.csv", table_rows(study, ordered))
        fitted = fits(study, ordered)
        pngs = plots.study(study, ordered, fitted, out,
                           lambda r: table_rows(study, [r]))
        summary = dict(study=study.kind, case=study.case.name, parameters=study.parameters,
                       points=[r["point"] for r in ordered], fits=fitted,
                       wallTime=time.time() - start, plots=[p.name for p in pngs])
        write_atomic(out / "study.json", json.dumps(summary, indent=2) + "\n")
        log("wrote %s, %s and %s" % (out / "study.csv", out / "study.json",
                                     ", ".join(p.name for p in pngs)))
        for line in fit_lines(study, fitted):
            log(line)
    if failures:
        raise StudyError("%d point(s) failed: %s" % (len(failures), ", ".join(
            study.point_name(p) for p, _ in failures)))


def main(argv=None):
    cases.setup_environment()
    try:
        run(argv)
    except (StudyError, DictionaryError) as e:
        sys.exit("runStudy: %s" % e)

"""The probability that a grain takes off within the window, against u*, and u*t where it is ½:
a threshold estimator for comparing two settings more finely than one bisection can.

usage: utilities/entrainmentProbability OUT --uStar LO:HI:N --case LABEL=DIR [--case ...]
                                        [--seeds K] [--jobs N] [--runner CMD] [--tables-only]
                                        [--resamples N] [--threshold DIR]

Near u*t the grains' paths are chaotic: a change far below a search's tolerance (another time
step, a grain put to sleep and woken) redraws which grain leaves first and when, so whether a
grain leaves within the window is, trial by trial, a draw. One bisection returns one such draw,
scattered by a few % (docs/speed-accuracy.md). This tool instead runs one trial (entrainFoam
-stopAfter 1) at each of N friction velocities spread evenly over [LO, HI], for every case DIR,
and fits the logistic law

    P(entrained | u*) = 1 / (1 + exp(-(u* - u50) / w))

by maximum likelihood; u50, the u* at which half the trials see a take-off, is the case's
threshold, with a 68 % interval from the profile likelihood. Under gusts (wind/turbulence
surfaceLayer or kEpsilon) a take-off is a draw of the gusts too: --seeds K runs K trials at each
u*, with the gust model's seed 1 .. K (wind/<model>Coeffs/seed), and the law is fitted to all
N K of them: u50 is then the u* of 50 % take-off probability within the window, over the gusts'
draws and the bed's chaos together (docs/gusts.md). Cases are grouped by LABEL (a
setting: e.g. awake=runs/sand_base/points/seed1 sleeping=runs/sand_sleeping/points/seed1); the
cases of two labels that share a bed (constant/bed.dat of the same contents) pair, and the shift of u*t from
the first label to each other one is fitted jointly over the beds: every bed keeps its own u50,
all share one w, the other label's trials see the u50 moved by a shared delta, whose 68 % and 95 %
intervals come from the profile likelihood with drops calibrated by a parametric bootstrap. The trials' cost (entrainFoam's CPU time) is summed per case,
and per pair in total and for the friction velocities below 0.9 times the first label's u50
(where a bed at rest can sleep).

Trials run in OUT/runs/<label>/<n>/uStar_<u*>/ (n: the case's place under its label), one job per
core; a trial already finished for the same case files (constant/, system/, 0/ and the bed's
contents) is kept, so the tool resumes, and a grid of 2N-1 points keeps the first N's trials.
The solver is not part of that check: after a change of entrainFoam, remove OUT/runs. Outputs in OUT:
  trials.csv         label,case,bed,uStar,seed,entrained,responseTime,wallTime,cpuTime
                     (seed empty without --seeds)
  probability.json   per case: u50, its interval, w, trials, cost (entrainFoam's CPU time, or its
                     wall time where a trial did not report it); per label after the first:
                     the joint shift (m/s and % of the first label's mean u50), its intervals,
                     and the cost ratio per bed
  probability.png    the take-offs (0/1) and fitted laws against u*, a panel per bed
--threshold DIR (one case only) also writes the case's u50 in a threshold search's interface
(DESIGN section 9), so the tables and plots of the searches read it: DIR/threshold.json
(uStarThreshold = u50, lower and upper = its 95 % interval, probability true, the 68 % interval,
w, trials) and DIR/threshold.csv (uStar,entrained,responseTime,seed of every trial).
"""

import argparse
import concurrent.futures
import csv
import hashlib
import json
import os
import sys
from pathlib import Path

import numpy as np

from . import cases, dictionary, plots, statistics
from .files import write_json
from .tables import write_csv

COLUMNS = ["label", "case", "bed", "uStar", "seed", "entrained", "responseTime", "wallTime",
           "cpuTime"]
BELOW = 0.9  # trials below this fraction of u50 make the "at rest" cost


class ProbabilityError(Exception):
    pass


def log(msg):
    print("entrainmentProbability: " + msg, flush=True)


def parse_grid(text):
    try:
        lo, hi, n = text.split(":")
        lo, hi, n = float(lo), float(hi), int(n)
    except ValueError:
        raise ProbabilityError("--uStar wants LO:HI:N, e.g. 0.12:0.17:25 (got %r)" % text)
    if not (0 < lo < hi and n >= 3):
        raise ProbabilityError("--uStar: need 0 < LO < HI and N >= 3 (got %r)" % text)
    return [float("%.6f" % (lo + (hi - lo) * k / (n - 1))) for k in range(n)]


def parse_cases(items):
    """[(label, [case dirs in order])], labels in the order first given."""
    groups = {}
    for item in items:
        label, sep, folder = item.partition("=")
        if not sep or not label or not folder:
            raise ProbabilityError("--case wants LABEL=DIR (got %r)" % item)
        case = Path(folder).resolve()
        for need in ("constant/demProperties", "constant/bed.dat", "system/controlDict"):
            if not (case / need).exists():
                raise ProbabilityError("%s has no %s (make the bed first: createBed, or the "
                                       "case's Allrun)" % (case, need))
        groups.setdefault(label, []).append(case)
    if not groups:
        raise ProbabilityError("no --case given")
    for label, folders in groups.items():
        beds = [bed_of(c) for c in folders]
        for b in set(beds):
            if beds.count(b) > 1:
                twins = [str(c) for c, x in zip(folders, beds) if x == b]
                raise ProbabilityError("label %s has two cases on one bed (%s): a bed pairs with "
                                       "one case of each label" % (label, ", ".join(twins)))
    return list(groups.items())


BEDS = {}


def bed_of(case):
    """The bed's identity: a digest of its file's contents (two cases pair when they share it)."""
    path = (case / "constant" / "bed.dat").resolve()
    if path not in BEDS:
        BEDS[path] = hashlib.sha1(path.read_bytes()).hexdigest()[:12]
    return BEDS[path]


# createBed's outputs beside the bed file: they follow from it (and record when it was made).
BED_OUTPUTS = ("bed.dat", "bedSummary.json", "bedGeometry")


def case_digest(case):
    """What a trial's outcome depends on besides u* and the solver: the files that a trial
    copies (constant/, system/, 0/) and the bed's contents. The solver is not part of it: after
    a change of entrainFoam, remove OUT/runs to run the trials again."""
    h = hashlib.sha1()
    for folder in ("constant", "system", "0"):
        for f in sorted((case / folder).glob("*")) if (case / folder).is_dir() else []:
            if f.is_file() and not (folder == "constant" and f.name in BED_OUTPUTS):
                h.update(("%s/%s\n" % (folder, f.name)).encode())
                h.update(f.read_bytes())
    h.update(bed_of(case).encode())
    return h.hexdigest()[:16]


def trial_dir(out, label, index, u, seed=None):
    return out / "runs" / label / str(index) / ("uStar_%.6f" % u +
                                                 ("" if seed is None else "_seed%d" % seed))


def finished(folder, digest):
    summary = folder / "postProcessing" / "entrainment" / "summary.json"
    stamp = folder / "trialOf.json"
    if not (summary.is_file() and stamp.is_file()):
        return None
    if json.loads(stamp.read_text()).get("digest") != digest:
        return None
    s = json.loads(summary.read_text())
    return dict(entrained=int(s["entrained"]), responseTime=s["responseTime"],
                wallTime=float(s["wallTime"]),
                cpuTime=float(s["cpuTime"]) if s.get("cpuTime") is not None else None)


def run_one(runner, out, label, index, case, digest, u, seed=None):
    folder = trial_dir(out, label, index, u, seed)
    done = finished(folder, digest)
    if done is None:
        folder.parent.mkdir(parents=True, exist_ok=True)
        cases.run_trial(case, folder.parent, u, runner, seed=seed)
        (folder / "trialOf.json").write_text(json.dumps(dict(case=str(case), digest=digest)))
        done = finished(folder, digest)
        if done is None:
            raise ProbabilityError("the trial %s wrote no postProcessing/entrainment/summary.json"
                                   % folder)
    return dict(label=label, case=str(case), bed=bed_of(case), uStar=u, seed=seed, **done)


# ------------------------------------------------------------------ the fits


def logistic(u, centre, width):
    """P(entrained | u*) of the law."""
    return 1 / (1 + np.exp(np.clip(-(u - centre) / width, -50, 50)))


def trials_of(rows, label, case):
    """The u* and the outcomes (1: a take-off within the window) of one case's trials."""
    mine = [r for r in rows if r["label"] == label and r["case"] == str(case)]
    return [r["uStar"] for r in mine], [1.0 if r["entrained"] > 0 else 0.0 for r in mine]


def log_likelihood(u, y, centre, width):
    """Sum over trials of log P(y | u*) for every (centre, width) of the broadcast grids."""
    z = (u - centre[..., None]) / width[..., None]
    # log sigma(z) = -log(1 + exp(-z)), written to stay finite at large |z|
    log_p = -np.logaddexp(0.0, -z)
    log_q = -np.logaddexp(0.0, z)
    return (y * log_p + (1 - y) * log_q).sum(axis=-1)


def grids(u):
    """Candidate centres (beyond the trials' range by a quarter of it) and widths, from half the
    spacing of the u* grid (a sharper law cannot be told from it, and letting w go to zero makes
    the fit of trials that a step separates overconfident) to half the range."""
    u = np.asarray(u, float)
    lo, hi = u.min(), u.max()
    span = hi - lo
    spacing = span / max(len(np.unique(u)) - 1, 1)
    centres = np.linspace(lo - 0.25 * span, hi + 0.25 * span, 301)
    widths = np.geomspace(spacing / 2, span / 2, 40)
    return centres, widths


def fit_case(u, y):
    u = np.asarray(u, float)
    y = np.asarray(y, float)
    centres, widths = grids(u)
    ll = log_likelihood(u, y, centres[:, None], widths[None, :])
    profile = ll.max(axis=1)
    k = statistics.flat_top_index(profile)
    lo, hi = statistics.likelihood_interval(centres, profile, 0.5)
    lo95, hi95 = statistics.likelihood_interval(centres, profile, 1.92)
    # at the range's ends: every trial on one side, the law not seen crossing one half
    edge = bool(centres[k] <= u.min() or centres[k] >= u.max())
    return dict(u50=float(centres[k]), width=float(widths[np.argmax(ll[k])]), lower68=lo,
                upper68=hi, lower95=lo95, upper95=hi95, trials=int(len(u)),
                entrained=int(y.sum()), atRangeEdge=edge)


def shift_profile(pairs, centres, widths, reach):
    """The log-likelihood of the pairs, maximised over each bed's centre, for every shift (in
    steps of the centre grid, -reach .. reach) and shared width: an array (shifts, widths), and
    per bed the centre that maximises it."""
    h = centres[1] - centres[0]
    # B's centre c + delta is a point of one extended grid, where B's likelihood is made once.
    extended = centres[0] + h * np.arange(-reach, len(centres) + reach)
    w = widths[None, :]
    total = np.zeros((2 * reach + 1, len(widths)))
    parts = []
    for uA, yA, uB, yB in pairs:
        base = log_likelihood(uA, yA, centres[:, None], w)
        shifted = log_likelihood(uB, yB, extended[:, None], w)
        for k in range(2 * reach + 1):
            total[k] += (base + shifted[k:k + len(centres)]).max(axis=0)
        parts.append((base, shifted))
    return total, parts


def fit_shift(pairs, resamples=200, seed=1):
    """The shared shift delta of u50 from label A to label B over the paired beds.
    pairs: [(uA, yA, uB, yB)] per bed. Each bed has its own u50, all share one width w (the beds
    are of one kind; a width per bed and label would let each fit of a few trials in the
    transition shrink to a step); both are profiled out. The intervals are where the profile
    log-likelihood stays within a drop of its maximum; the drops are calibrated by a parametric
    bootstrap (trials drawn from the fitted laws at the same u*, `resamples` times), since with a
    few trials in each bed's transition the likelihood ratio is wider than its chi-squared limit
    (whose drops, 0.5 and 1.92, are the floor)."""
    allu = np.concatenate([np.concatenate([p[0], p[2]]) for p in pairs])
    span = allu.max() - allu.min()
    centres, widths = grids(allu)
    h = centres[1] - centres[0]
    reach = int(round(0.3 * span / h))
    deltas = h * np.arange(-reach, reach + 1)
    total, parts = shift_profile(pairs, centres, widths, reach)
    profile = total.max(axis=1)
    k = statistics.flat_top_index(profile)
    j = int(np.argmax(total[k]))
    shift, width = float(deltas[k]), float(widths[j])
    beds = [float(centres[np.argmax(base[:, j] + shifted[k:k + len(centres), j])])
            for base, shifted in parts]

    def draw(rng):
        """Trials at the same u* drawn from the fitted laws."""
        drawn = []
        for (uA, _, uB, _), c in zip(pairs, beds):
            pA = logistic(uA, c, width)
            pB = logistic(uB, c + shift, width)
            drawn.append((uA, (rng.random(len(uA)) < pA).astype(float),
                          uB, (rng.random(len(uB)) < pB).astype(float)))
        return drawn

    def ratio(drawn):
        """How far the drawn trials' profile at the fitted shift lies below its maximum."""
        p = shift_profile(drawn, centres, widths, reach)[0].max(axis=1)
        return p.max() - p[k]

    ratios = statistics.parametric_bootstrap(draw, ratio, resamples, seed)
    drop68 = statistics.calibrated_drop(ratios, 0.68, 0.5)
    drop95 = statistics.calibrated_drop(ratios, 0.95, 1.92)
    lo68, hi68 = statistics.likelihood_interval(deltas, profile, drop68)
    lo95, hi95 = statistics.likelihood_interval(deltas, profile, drop95)
    edge = lo95 <= deltas[0] or hi95 >= deltas[-1]
    return dict(delta=shift, lower68=lo68, upper68=hi68, lower95=lo95, upper95=hi95,
                resolution=float(h), width=width, drop68=drop68, drop95=drop95,
                resamples=resamples, atGridEdge=bool(edge))


def cost_key(rows):
    """The trials' CPU time where entrainFoam reported it for every trial, else wall time."""
    return "cpuTime" if rows and all(r["cpuTime"] is not None for r in rows) else "wallTime"


def summarise(rows, groups, resamples=200):
    # in one order, whatever order the trials finished in: the bootstrap's draws follow it
    rows = sorted(rows, key=lambda r: (r["label"], r["case"], r["uStar"], r.get("seed") or 0))
    labels = [label for label, _ in groups]
    key = cost_key(rows)
    cases = {}
    for label, folders in groups:
        for case in folders:
            u, y = trials_of(rows, label, case)
            if not u:
                raise ProbabilityError("no trials of %s (%s) in the table: run it without "
                                       "--tables-only" % (case, label))
            f = fit_case(u, y)
            f.update(label=label, case=str(case), bed=bed_of(case),
                     cost=sum(r[key] for r in rows
                              if r["label"] == label and r["case"] == str(case)))
            cases.setdefault(label, []).append(f)
    first = labels[0]
    shifts = []
    for other in labels[1:]:
        beds = []
        pairs = []
        for fa in cases[first]:
            fb = next((f for f in cases[other] if f["bed"] == fa["bed"]), None)
            if fb is None:
                continue
            data = []
            for f in (fa, fb):
                data += [np.array(v) for v in trials_of(rows, f["label"], f["case"])]
            pairs.append(tuple(data))
            # the cost at rest: the trials of both below BELOW times the reference's u50 (the
            # same friction velocities for both)
            below = []
            for f in (fa, fb):
                below.append(sum(r[key] for r in rows if r["label"] == f["label"] and
                                 r["case"] == f["case"] and r["uStar"] < BELOW * fa["u50"]))
            beds.append(dict(bed=fa["bed"], u50=[fa["u50"], fb["u50"]],
                             cost=[fa["cost"], fb["cost"]], costBelow=below,
                             costRatio=fa["cost"] / fb["cost"] if fb["cost"] > 0 else None,
                             costRatioBelow=below[0] / below[1] if below[1] > 0 else None))
        if not pairs:
            raise ProbabilityError("label %s shares no bed with label %s: nothing to pair"
                                   % (other, first))
        s = fit_shift(pairs, resamples)
        mean_first = sum(b["u50"][0] for b in beds) / len(beds) # of the paired beds
        s.update(label=other, against=first, beds=beds, meanU50=mean_first)
        for name in ("delta", "lower68", "upper68", "lower95", "upper95", "resolution"):
            s[name + "Percent"] = 100 * s[name] / mean_first
        shifts.append(s)
    return dict(labels=labels, cases=cases, shifts=shifts, belowFraction=BELOW, cost=key)


# ------------------------------------------------------------------ outputs


def write_trials(rows, path):
    write_csv(path, COLUMNS, sorted(rows, key=lambda r: (r["label"], r["case"], r["uStar"],
                                                         r.get("seed") or 0)),
              formats=dict(uStar="%.6f", wallTime="%.4g", cpuTime="%.4g"))


def read_csv(path):
    rows = []
    with open(path) as f:
        for r in csv.DictReader(f):
            rows.append(dict(label=r["label"], case=r["case"], bed=r["bed"],
                             uStar=float(r["uStar"]),
                             seed=int(r["seed"]) if r.get("seed") else None,
                             entrained=int(r["entrained"]),
                             responseTime=float(r["responseTime"]) if r["responseTime"] else None,
                             wallTime=float(r["wallTime"]),
                             cpuTime=float(r["cpuTime"]) if r.get("cpuTime") else None))
    return rows


def write_threshold(summary, rows, folder):
    """The one case's u50 as a threshold search's threshold.json and threshold.csv in folder."""
    f = summary["cases"][summary["labels"][0]][0]
    folder.mkdir(parents=True, exist_ok=True)
    write_json(folder / "threshold.json", dict(
        uStarThreshold=f["u50"], lower=f["lower95"], upper=f["upper95"],
        tolerance=f["upper95"] - f["lower95"], trials=f["trials"], probability=True,
        lower68=f["lower68"], upper68=f["upper68"], width=f["width"]))
    ordered = sorted(rows, key=lambda r: (r["uStar"], r.get("seed") or 0))
    write_csv(folder / "threshold.csv", ["uStar", "entrained", "responseTime", "seed"], ordered,
              formats=dict(uStar="%.6f"))


def report(summary):
    for label in summary["labels"]:
        for f in summary["cases"][label]:
            log("%s %s: u50 = %.5f m/s [%.5f, %.5f] (68 %%), [%.5f, %.5f] (95 %%), w = %.2g m/s, "
                "%d of %d trials entrained, %.0f s"
                % (label, f["case"], f["u50"], f["lower68"], f["upper68"], f["lower95"],
                   f["upper95"], f["width"], f["entrained"], f["trials"], f["cost"]))
    for s in summary["shifts"]:
        log("%s against %s: u*t moves by %+.2f %% (68 %%: %+.2f .. %+.2f, 95 %%: %+.2f .. %+.2f)%s"
            % (s["label"], s["against"], s["deltaPercent"], s["lower68Percent"],
               s["upper68Percent"], s["lower95Percent"], s["upper95Percent"],
               "; the interval reaches the edge of the fitted range" if s["atGridEdge"] else ""))
        for b in s["beds"]:
            if b["costRatio"]:
                log("  %s: cost %s / %s = %.2f (below %.2g u50: %s)"
                    % (b["bed"], s["against"], s["label"], b["costRatio"], BELOW,
                       "%.2f" % b["costRatioBelow"] if b["costRatioBelow"] else "-"))


def main(argv=None):
    cases.setup_environment()
    ap = argparse.ArgumentParser(prog="entrainmentProbability", description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("--uStar", required=True, help="LO:HI:N, the friction velocities [m/s]")
    ap.add_argument("--case", action="append", default=[], help="LABEL=DIR (repeat)")
    ap.add_argument("--seeds", type=int, default=0,
                    help="trials per u*, gust seeds 1 .. K (gusts only; 0: one trial, the case's "
                         "own seed)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="trials at a time")
    ap.add_argument("--runner", default=cases.ENTRAIN_FOAM,
                    help="solver to run (default build/bin/entrainFoam)")
    ap.add_argument("--tables-only", action="store_true", help="fit and plot the trials run")
    ap.add_argument("--resamples", type=int, default=200,
                    help="parametric-bootstrap draws that calibrate the intervals (200; 0: the "
                         "chi-squared limit)")
    ap.add_argument("--threshold", type=Path, default=None,
                    help="one case only: also write DIR/threshold.json and threshold.csv (u50 in "
                         "a threshold search's interface)")
    a = ap.parse_args(argv)
    out = Path(a.out).resolve()
    try:
        grid = parse_grid(a.uStar)
        groups = parse_cases(a.case)
        if a.jobs < 1 or a.resamples < 0 or a.seeds < 0:
            raise ProbabilityError("--jobs must be >= 1, --resamples and --seeds >= 0")
        if a.threshold is not None and sum(len(f) for _, f in groups) != 1:
            raise ProbabilityError("--threshold wants exactly one --case")
        seeds = list(range(1, a.seeds + 1)) if a.seeds else [None]
        if a.seeds:
            for _, folders in groups:
                for case in folders:
                    try:
                        cases.gust_seed_key(dictionary.read(case / "constant" / "demProperties"))
                    except cases.NoGusts as e:
                        raise ProbabilityError("--seeds: %s: %s" % (case, e))
        out.mkdir(parents=True, exist_ok=True)
        if a.tables_only:
            if not (out / "trials.csv").is_file():
                raise ProbabilityError("%s has no trials.csv: run it without --tables-only" % out)
            rows = read_csv(out / "trials.csv")
        else:
            runner = a.runner.split()
            work = [(label, k, case, case_digest(case), u, seed)
                    for label, folders in groups for k, case in enumerate(folders) for u in grid
                    for seed in seeds]
            log("%d trials (%d cases x %d u* from %g to %g m/s%s), %d at a time"
                % (len(work), len(work) // (len(grid) * len(seeds)), len(grid), grid[0],
                   grid[-1], " x %d gust seeds" % len(seeds) if a.seeds else "", a.jobs))
            rows = []
            pool = concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs)
            try:
                futures = [pool.submit(run_one, runner, out, *w) for w in work]
                for n, f in enumerate(concurrent.futures.as_completed(futures)):
                    rows.append(f.result())
                    if (n + 1) % 10 == 0 or n + 1 == len(work):
                        log("[%d/%d] trials done" % (n + 1, len(work)))
            finally:
                pool.shutdown(cancel_futures=True) # a failed trial stops those not started
            write_trials(rows, out / "trials.csv")
        summary = summarise(rows, groups, a.resamples)
    except (ProbabilityError, RuntimeError) as e:
        sys.exit("entrainmentProbability: %s" % e)
    write_json(out / "probability.json", summary)
    plots.probability(rows, summary, out / "probability.png", logistic, trials_of)
    if a.threshold is not None:
        write_threshold(summary, rows, a.threshold)
    report(summary)

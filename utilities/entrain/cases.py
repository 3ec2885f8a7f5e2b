"""Case folders and the solver: the project's paths and run-time environment, copies of a case
for one run (a trial), and launching entrainFoam (serial or under mpirun) and the other tools
with their output in log files."""
import csv
import os
import shutil
import signal
import subprocess
import threading
import time
from pathlib import Path

from . import dictionary
from .files import read_json
from .statistics import mean_sd_sem

UTILITIES = Path(__file__).resolve().parent.parent
ROOT = UTILITIES.parent
BUILD_BIN = ROOT / "build" / "bin"
ENTRAIN_FOAM = str(BUILD_BIN / "entrainFoam")


def setup_environment():
    """OpenFOAM's tools need WM_PROJECT_DIR; the project's own tools are found in build/bin."""
    os.environ.setdefault("WM_PROJECT_DIR", dictionary.FOAM_PROJECT_DIR)
    os.environ["PATH"] = str(BUILD_BIN) + os.pathsep + os.environ.get("PATH", "")


def end_time(case):
    """endTime of system/controlDict [s]: the observation window of one run."""
    return dictionary.get_number(Path(case) / "system" / "controlDict", "endTime")


def starts_from_spin_up(entries):
    return dictionary.lookup(entries, "coupling/initialFlow") == "spinUp"


def mpi_runner(ranks, solver):
    """`mpirun -np N solver -parallel`, with what Open MPI needs on a small machine and as root."""
    launcher = ["mpirun", "-np", str(ranks), "--oversubscribe"]
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        launcher.append("--allow-run-as-root")
    return launcher + solver + ["-parallel"]


def _link_processors(case, trial, spin_up):
    """A decomposed coupled case: each processor's mesh (and spin-up) linked, its fields copied."""
    for proc in sorted(case.glob("processor[0-9]*")):
        (trial / proc.name / "constant").mkdir(parents=True)
        for name in ("polyMesh", "spinUp"):
            f = proc / "constant" / name
            if f.is_dir() and (name == "polyMesh" or spin_up):
                os.symlink(f.resolve(), trial / proc.name / "constant" / name)
        if (proc / "0").is_dir():
            shutil.copytree(proc / "0", trial / proc.name / "0")


def make_trial(case, trials, u, seed=None):
    """trials/uStar_<u>: a copy of the case at u* = u. The bed file, the mesh and a spun-up flow
    are linked (large, read only), the rest copied. With a seed (gusts: wind/turbulence other
    than none), trials/uStar_<u>_seed<seed> with the gust model's seed set (gust_seed_key)."""
    case = Path(case)
    trial = Path(trials) / ("uStar_%.6f" % u + ("" if seed is None else "_seed%d" % seed))
    if trial.exists():
        shutil.rmtree(trial)
    (trial / "constant").mkdir(parents=True)
    spin_up = starts_from_spin_up(dictionary.read(case / "constant" / "demProperties"))
    for f in (case / "constant").iterdir():
        if f.name == "bed.dat":
            os.symlink(f.resolve(), trial / "constant" / f.name)
        elif f.name == "polyMesh" and f.is_dir():
            os.symlink(f.resolve(), trial / "constant" / f.name)
        elif f.name == "spinUp" and f.is_dir() and spin_up:
            # shared, read only: a trial that spins up from the log law writes its own
            os.symlink(f.resolve(), trial / "constant" / f.name)
        elif f.is_file():
            shutil.copy2(f, trial / "constant" / f.name)
    shutil.copytree(case / "system", trial / "system")
    if (case / "0").is_dir():
        shutil.copytree(case / "0", trial / "0")
    _link_processors(case, trial, spin_up)
    dictionary.set_entry(trial / "constant" / "demProperties", "wind/uStar", repr(u))
    if seed is not None:
        key = gust_seed_key(dictionary.read(case / "constant" / "demProperties"))
        dictionary.set_entry(trial / "constant" / "demProperties", key, str(int(seed)))
    return trial


class NoGusts(ValueError):
    pass


def gust_seed_key(entries):
    """The key of the gusts' seed in a demProperties (its entries, dictionary.read):
    wind/<model>Coeffs/seed, or wind/seed in the flat layout. NoGusts if wind/turbulence is none
    (a seed then changes nothing: every trial at one u* would repeat the others)."""
    wind = entries.get("wind", {})
    model = wind.get("turbulence", "none") if isinstance(wind, dict) else "none"
    if model == "none":
        raise NoGusts("the case has no gusts (wind/turbulence none): its trials at one u* are "
                      "the same run; seeds need wind/turbulence surfaceLayer or kEpsilon")
    return "wind/%sCoeffs/seed" % model if isinstance(wind.get(model + "Coeffs"), dict) \
        else "wind/seed"


# The solver runs started by launch and not yet ended, each in its own process group (mpirun, which
# ends its ranks when it is ended, Open MPI putting each rank in a group of its own), so that a
# stopped search can end them (stop_running).
_running = set()
_running_lock = threading.RLock()  # (re-entrant: a signal may land while the main thread holds it)
_stopping = threading.Event()


class Stopped(Exception):
    """The search was stopped (SIGINT or SIGTERM) while this trial ran."""


def stop_running(grace=10.0):
    """Ends every solver run that launch started and that is still running: SIGTERM to its process
    group, SIGKILL to what is left after `grace` seconds. Trials launched afterwards refuse to
    start."""
    with _running_lock:
        _stopping.set()
        procs = list(_running)
    for p in procs:
        try:
            os.killpg(p.pid, signal.SIGTERM)
        except ProcessLookupError:
            pass
    deadline = time.time() + grace
    for p in procs:
        try:
            p.wait(timeout=max(0.0, deadline - time.time()))
        except subprocess.TimeoutExpired:
            try:
                os.killpg(p.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            p.wait()


def stop_on_signals(note, grace=10.0):
    """SIGINT, SIGTERM and SIGHUP end the runs this process started (stop_running, which waits
    `grace` seconds before it kills), then the process, with the status 128 + the signal's
    number. The runs are ended before anything is printed: under `| tee` a Ctrl-C ends tee too,
    and a message into its closed pipe must not keep the runs alive."""
    def stop(signum, frame):
        stop_running(grace)
        try:
            note("stopped by %s: the runs it started are ended" % signal.Signals(signum).name)
        except OSError:
            pass
        raise SystemExit(128 + signum)
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(sig, stop)


def _run(command, out, cwd=None):
    """A command in its own process group, known to stop_running until it ends; its status."""
    with _running_lock:
        if _stopping.is_set():
            raise Stopped("%s not started: stopping" % Path(command[0]).name)
        proc = subprocess.Popen(command, cwd=cwd, stdout=out, stderr=subprocess.STDOUT,
                                start_new_session=True)
        _running.add(proc)
    try:
        return proc.wait()
    finally:
        with _running_lock:
            _running.discard(proc)


def launch(trial, u, runner, stop_after=1):
    """Runs the solver on a trial folder (log.entrainFoam), ended at the stop_after-th take-off
    (0: at endTime); a failed run raises RuntimeError with the log's last lines, a run ended by
    stop_running raises Stopped."""
    with open(trial / "log.entrainFoam", "w") as out:  # (_run refuses to start when stopping)
        command = runner + ["-case", str(trial), "-stopAfter", str(stop_after), "-noVTK"]
        rc = _run(command, out)
    if _stopping.is_set() and rc != 0:  # (a trial that ended by itself meanwhile is kept)
        raise Stopped("trial u* = %g ended: the search was stopped" % u)
    if rc != 0:
        tail = (trial / "log.entrainFoam").read_text().splitlines()[-15:]
        raise RuntimeError("trial u* = %g failed (exit %d), %s/log.entrainFoam ends:\n%s"
                           % (u, rc, trial, "\n".join(tail)))


def run_trial(case, trials, u, runner, stop_after=1, seed=None):
    """One run of the case at u* (and gust seed): its entrainment count, response time and wall
    time."""
    trial = make_trial(case, trials, u, seed)
    start = time.time()
    launch(trial, u, runner, stop_after)
    summary = read_json(trial / "postProcessing" / "entrainment" / "summary.json")
    if summary is None:
        raise RuntimeError("trial u* = %g wrote no postProcessing/entrainment/summary.json (%s)"
                           % (u, trial))
    return dict(uStar=u, entrained=int(summary["entrained"]),
                responseTime=summary["responseTime"], wall=time.time() - start, trial=trial,
                bondsBroken=summary.get("bondsBroken"),
                failureMode=failure_mode(summary.get("bondsBrokenBy")),
                entrainedCrust=summary.get("entrainedCrust"),
                crustTravel=summary.get("crustTravel"), sandTravel=summary.get("sandTravel"))


FAILURE_MODES = ("tension", "bending", "shear", "twist")


def failure_mode(by_mode):
    """The mode by which most of a run's bonds broke (summary.json's bondsBrokenBy), "" when none
    broke or the run did not count them."""
    if not by_mode or not any(by_mode.get(m, 0) for m in FAILURE_MODES):
        return ""
    return max(FAILURE_MODES, key=lambda m: (by_mode.get(m, 0), -FAILURE_MODES.index(m)))


def run_logged(command, cwd, log_name):
    """Runs a command with its output in cwd/log_name; a failure raises with the log's end."""
    log_path = Path(cwd) / log_name
    with open(log_path, "w") as out:
        rc = _run(command, out, cwd)
    if _stopping.is_set():
        raise Stopped("%s ended: stopped" % Path(command[0]).name)
    if rc != 0:
        tail = "\n".join(log_path.read_text().splitlines()[-12:])
        raise RuntimeError("%s failed (exit %d); %s ends:\n%s"
                           % (Path(command[0]).name, rc, log_path, tail))
    return log_path.read_text()


def takeoff_statistics(takeoff_csv):
    """A run's take-off events (postProcessing/entrainment/takeoff.csv): their count, those of
    the crust, and the mean, standard deviation and standard error of the velocities and angle."""
    takeoff_csv = Path(takeoff_csv)
    rows = list(csv.DictReader(takeoff_csv.open())) if takeoff_csv.is_file() else []
    stats = dict(events=len(rows), crustEvents=sum(r["group"] == "crust" for r in rows))
    for column, name in (("ux", "Ux"), ("uy", "Uy"), ("angleDeg", "AngleDeg"),
                         ("speed", "Speed")):
        mean, sd, sem = mean_sd_sem([float(r[column]) for r in rows])
        stats["mean" + name], stats["sd" + name], stats["sem" + name] = mean, sd, sem
    return stats

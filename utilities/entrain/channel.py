"""The channel flow above a bed (cases/channelFlow): its initial fields from the DEM's log law
(channelFlowInit) and the check of the solved flow against that law (checkChannelFlow). The two
tools' usage texts follow."""
import argparse
import math
import shutil
import subprocess
import sys
from pathlib import Path

from . import dictionary, plots
from .cases import setup_environment
from .dictionary import DictionaryError
from .fields import read_internal_field, read_patch_value, replace_internal_field
from .files import write_json
from .tables import write_csv

INIT_USAGE = """Initial fields of a channel flow above a bed: the log-law wind of the DEM's prescribed mode.

usage: utilities/channelFlowInit CASE

Reads CASE/constant/bedGeometry (zeroPlane, top, z0, kappa, uStar), writes its derived entry
bodyForce = uStar^2/(top - zeroPlane) (the streamwise drive of system/fvOptions), copies the
boundary-condition templates CASE/0.orig to CASE/0 and fills their internal fields from the cell
centres (stock `postProcess -func writeCellCentres`, so the mesh must exist) with the log layer

    U       = (u*/kappa ln((y - y0)/z0), 0, 0)   for y - y0 > z0, else 0   (docs/entrainment.md)
    k       = u*^2/sqrt(Cmu)
    epsilon = u*^3/(kappa (y - y0 + z0))
    nut     = Cmu k^2/epsilon = kappa u* (y - y0 + z0)

with Cmu = 0.09 (constant/turbulenceProperties). Stops with a message naming the file and entry
when bedGeometry is incomplete.
"""

CHECK_USAGE = """Checks a channel flow above a bed against the DEM's prescribed wind (docs/flow.md).

usage: utilities/checkChannelFlow CASE [--shear-tolerance 0.02] [--profile-tolerance 0.05]
                                       [--profile-fraction 0.2]

Reads the last time of CASE (fields U, k, nut and wallShearStress, ASCII) and constant/bedGeometry,
and asserts, exiting non-zero when one fails:
  (a) the bed shear stress tau/rho, mean of OpenFOAM's wallShearStress over the bed, equals
      uStar^2 within the shear tolerance (2 %); the same stress from the wall function,
      (nu + nut_bed) U_P/y_P, is printed alongside;
  (b) the streamwise velocity of every cell whose centre lies in the lower profile fraction (1/5)
      of the channel follows the prescribed log law u*/kappa ln((y - y0)/z0) (docs/entrainment.md)
      within the profile tolerance (5 %).
The cells next to the bed are compared like any other: their centre y_P is where the wall function
puts the log-law value; nutkAtmRoughWallFunction's law there is u*/kappa ln((y_P - y0 + z0)/z0),
which differs from the DEM's ln((y_P - y0)/z0) by ln(1 + z0/(y_P - y0)), about 2 % for a first cell
of 1 d (printed). If the wallShearStress field is not in the last time, it is computed with
`pimpleFoam -postProcess -func wallShearStress -latestTime`.

Outputs in CASE/postProcessing/channelFlow/:
  profile.csv   y, height (y - y0) [d], U, logLaw, deviation, k, nut  (x-averaged, one row per layer)
  summary.json  the checked numbers and the verdict
  profile.png   the wind profile against the log law (log height axis)
"""

CMU = 0.09  # [-] k-epsilon constant, as in constant/turbulenceProperties and 0.orig/nut
BED_PATCH = "bed"


def bed_geometry(case, keys):
    """The numbers of constant/bedGeometry that a tool needs, by foamDictionary."""
    path = case / "constant" / "bedGeometry"
    entries = dictionary.read(path)
    values = {}
    for k in keys:
        if k not in entries:
            raise DictionaryError("%s: missing entry '%s' (needed: %s)" % (path, k, ", ".join(keys)))
        values[k] = dictionary.number(entries[k], "%s: %s" % (path, k))
    return values


def cell_heights(case):
    """y of every cell centre, from the stock writeCellCentres function (written to 0/, removed)."""
    run = subprocess.run(["postProcess", "-case", str(case), "-func", "writeCellCentres", "-time", "0"],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    (case / "log.writeCellCentres").write_text(run.stdout)
    if run.returncode != 0:
        sys.exit("channelFlowInit: postProcess -func writeCellCentres failed (%s/log.writeCellCentres);"
                 " is there a mesh (blockMesh)?" % case)
    y = read_internal_field(case / "0" / "Cy")
    for name in ["C", "Cx", "Cy", "Cz"]:
        (case / "0" / name).unlink(missing_ok=True)
    return y


def init_main(argv=None):
    setup_environment()
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        print(INIT_USAGE.strip())
        return 2
    case = Path(argv[0]).resolve()
    geometry_file = case / "constant" / "bedGeometry"
    try:
        g = bed_geometry(case, ["zeroPlane", "top", "z0", "kappa", "uStar"])
    except DictionaryError as e:
        sys.exit("channelFlowInit: %s" % e)
    height = g["top"] - g["zeroPlane"]
    if height <= 0 or g["z0"] <= 0 or g["uStar"] <= 0 or g["kappa"] <= 0:
        sys.exit("channelFlowInit: %s: need top > zeroPlane and z0, kappa, uStar > 0 (got %s)"
                 % (geometry_file, g))
    y0, z0, kappa, u_star = g["zeroPlane"], g["z0"], g["kappa"], g["uStar"]
    body_force = u_star ** 2 / height
    # foamDictionary drops a file's comments: bedGeometry is written only when bodyForce changes
    try:
        written = dictionary.get_number(geometry_file, "bodyForce")
    except DictionaryError:
        written = None
    if written is None or abs(written - body_force) > 1e-7 * body_force:
        dictionary.set_entry(geometry_file, "bodyForce", "%.8g" % body_force)

    templates = case / "0.orig"
    if not templates.is_dir():
        sys.exit("channelFlowInit: %s: no 0.orig (the boundary-condition templates)" % case)
    shutil.rmtree(case / "0", ignore_errors=True)
    shutil.copytree(templates, case / "0")

    heights = [y - y0 for y in cell_heights(case)]
    k = u_star ** 2 / math.sqrt(CMU)
    replace_internal_field(case / "0" / "U", [
        (u_star / kappa * math.log(h / z0) if h > z0 else 0.0, 0.0, 0.0) for h in heights])
    replace_internal_field(case / "0" / "k", [k] * len(heights))
    replace_internal_field(case / "0" / "epsilon", [u_star ** 3 / (kappa * (h + z0)) for h in heights])
    replace_internal_field(case / "0" / "nut", [kappa * u_star * (h + z0) for h in heights])
    print("channelFlowInit: %d cells, channel %.4g m = %.4g z0 tall, u* = %g m/s, body force %.6g m/s^2,"
          " log-law wind %.4g m/s at the top cell" % (len(heights), height, height / z0, u_star, body_force,
                                                       u_star / kappa * math.log(max(heights) / z0)))
    return 0


def run_quiet(args, log):
    run = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    log.write_text(run.stdout)
    if run.returncode != 0:
        sys.exit("checkChannelFlow: %s failed (see %s)" % (" ".join(args), log))


def latest_time(case):
    times = []
    for p in case.iterdir():
        try:
            times.append((float(p.name), p))
        except ValueError:
            pass
    if not times or max(times)[0] == 0:
        sys.exit("checkChannelFlow: %s has no time after 0: run the flow first" % case)
    return max(times)[1]


def read_nu(case):
    """nu [m^2/s] of constant/transportProperties, written `nu value;` or `nu [dimensions] value;`."""
    path = case / "constant" / "transportProperties"
    value = dictionary.get(path, "nu")
    return dictionary.number(value.replace("]", "] ").split()[-1], "%s: nu" % path)


def layers(heights, values):
    """x-averages: cells with the same centre height (to 1e-9 of the channel) form a layer."""
    acc = {}
    for h, v in zip(heights, values):
        key = round(h, 12)
        s = acc.setdefault(key, [0.0, 0])
        s[0] += v
        s[1] += 1
    return [(h, s[0] / s[1]) for h, s in sorted(acc.items())]


def check_main(argv=None):
    setup_environment()
    ap = argparse.ArgumentParser(prog="checkChannelFlow", description=CHECK_USAGE.split("\n")[0])
    ap.add_argument("case")
    ap.add_argument("--shear-tolerance", type=float, default=0.02)
    ap.add_argument("--profile-tolerance", type=float, default=0.05)
    ap.add_argument("--profile-fraction", type=float, default=0.2)
    args = ap.parse_args(argv)
    case = Path(args.case).resolve()
    try:
        g = bed_geometry(case, ["diameter", "zeroPlane", "top", "z0", "kappa", "uStar"])
        nu = read_nu(case)
    except DictionaryError as e:
        sys.exit("checkChannelFlow: %s" % e)
    y0, z0, kappa, u_star, d = g["zeroPlane"], g["z0"], g["kappa"], g["uStar"], g["diameter"]
    height = g["top"] - y0
    last = latest_time(case)
    out = case / "postProcessing" / "channelFlow"
    out.mkdir(parents=True, exist_ok=True)

    run_quiet(["postProcess", "-case", str(case), "-func", "writeCellCentres", "-time", last.name],
              out / "log.writeCellCentres")
    cy = read_internal_field(last / "Cy")
    for name in ["C", "Cx", "Cy", "Cz"]:
        (last / name).unlink(missing_ok=True)
    n = len(cy)
    ux = [u[0] for u in read_internal_field(last / "U", n)]
    k = read_internal_field(last / "k", n)
    nut = read_internal_field(last / "nut", n)
    h = [y - y0 for y in cy]

    # (a) bed shear stress
    if not (last / "wallShearStress").is_file():
        run_quiet(["pimpleFoam", "-case", str(case), "-postProcess", "-func", "wallShearStress",
                   "-latestTime"], out / "log.wallShearStress")
    wss = read_patch_value(last / "wallShearStress", BED_PATCH)
    tau = -sum(w[0] for w in wss) / len(wss)  # the bed pulls the air upstream: -x
    nut_bed = read_patch_value(last / "nut", BED_PATCH)
    first = min(h)
    first_cells = [i for i in range(n) if abs(h[i] - first) < 1e-9 * height]
    u_first = sum(ux[i] for i in first_cells) / len(first_cells)
    tau_wall_function = (nu + sum(nut_bed) / len(nut_bed)) * u_first / first
    shear_error = tau / u_star ** 2 - 1

    # (b) log law in the lower part
    profile = []
    u_layers, k_layers, nut_layers = layers(h, ux), layers(h, k), layers(h, nut)
    for (hl, u), (_, kl), (_, nl) in zip(u_layers, k_layers, nut_layers):
        log_law = u_star / kappa * math.log(hl / z0) if hl > z0 else 0.0
        profile.append({"y": hl + y0, "heightD": hl / d, "U": u, "logLaw": log_law,
                        "deviation": u / log_law - 1 if log_law > 0 else float("nan"), "k": kl, "nut": nl})
    lower = [p for p in profile if p["y"] - y0 <= args.profile_fraction * height]
    worst = max(lower, key=lambda p: abs(p["deviation"]))
    wall_function_law = u_star / kappa * math.log((first + z0) / z0)

    # steadiness from the run's bed-stress history, when there is one
    drift = None
    history = case / "postProcessing" / "bedShearHistory" / "0" / "surfaceFieldValue.dat"
    if history.is_file():
        rows = [line.replace("(", " ").replace(")", " ").split() for line in history.read_text().splitlines()
                if line.strip() and not line.startswith("#")]
        series = [(float(r[0]), -float(r[1])) for r in rows]
        if len(series) > 4:
            t_end = series[-1][0]
            earlier = min(series, key=lambda s: abs(s[0] - 0.8 * t_end))
            drift = {"from": earlier[0], "to": t_end, "relativeChange": series[-1][1] / earlier[1] - 1}

    shear_ok = abs(shear_error) <= args.shear_tolerance
    profile_ok = abs(worst["deviation"]) <= args.profile_tolerance
    columns = ["y", "heightD", "U", "logLaw", "deviation", "k", "nut"]
    write_csv(out / "profile.csv", columns, profile, formats={c: "%.8g" for c in columns})
    summary = {
        "time": float(last.name), "uStar": u_star, "channelHeight": height, "cells": n,
        "bedShearStress": tau, "bedShearStressWallFunction": tau_wall_function,
        "shearError": shear_error, "shearTolerance": args.shear_tolerance,
        "profileFraction": args.profile_fraction, "maxLogLawDeviation": worst["deviation"],
        "maxLogLawDeviationHeightD": worst["heightD"], "profileTolerance": args.profile_tolerance,
        "firstCellHeightD": first / d, "firstCellU": u_first, "firstCellLogLaw": u_star / kappa * math.log(first / z0),
        "firstCellWallFunctionLaw": wall_function_law, "shearDrift": drift,
        "passed": shear_ok and profile_ok,
    }
    write_json(out / "summary.json", summary)
    plots.channel_profile(out / "profile.png", profile, args.profile_fraction * height / d, u_star, kappa, z0, d, float(last.name))

    print("checkChannelFlow: %s at t = %s s, %d cells, channel %.4g d tall, u* = %g m/s"
          % (case.name, last.name, n, height / d, u_star))
    print("  (a) bed shear stress tau/rho = %.6g m^2/s^2 (wall function (nu + nut) U_P/y_P: %.6g), "
          "u*^2 = %.6g: error %+.2f %% (tolerance %.0f %%) %s"
          % (tau, tau_wall_function, u_star ** 2, 100 * shear_error, 100 * args.shear_tolerance,
             "ok" if shear_ok else "FAILED"))
    if drift:
        print("      its change from t = %.3g s to the end: %+.3f %%" % (drift["from"], 100 * drift["relativeChange"]))
    print("  (b) wind in the lower %.0f %% (y - y0 <= %.3g d, %d layers) vs u*/kappa ln((y - y0)/z0): "
          "max deviation %+.2f %% at %.3g d (tolerance %.0f %%) %s"
          % (100 * args.profile_fraction, args.profile_fraction * height / d, len(lower), 100 * worst["deviation"],
             worst["heightD"], 100 * args.profile_tolerance, "ok" if profile_ok else "FAILED"))
    print("      first cell centre at %.3g d: U = %.5g m/s, DEM log law %.5g, wall-function law ln((y+z0)/z0) %.5g"
          % (first / d, u_first, summary["firstCellLogLaw"], wall_function_law))
    print("  outputs: %s/{profile.csv,summary.json,profile.png}" % out)
    return 0 if summary["passed"] else 1



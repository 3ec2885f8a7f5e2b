"""The porous bed's wind profile (postProcessing/profile/ of a coupling/bed porous run): the
plan-averaged velocity against height with the log law entrainFoam fitted to it, as a PNG
(`plotProfile CASE`; docs/coupling.md, "The porous bed")."""
import argparse
import csv
import json
import math
from pathlib import Path


def read(case):
    """The profile's rows (height above the surface [d], velocity [m/s], fluid fraction) and the
    fit of profile.json."""
    folder = Path(case) / "postProcessing" / "profile"
    rows = [(float(r["heightAboveSurface"]), float(r["velocity"]), float(r["fluidFraction"]),
             float(r.get("turbulentViscosity", "nan")))
            for r in csv.DictReader(open(folder / "profile.csv"))]
    return rows, json.loads((folder / "profile.json").read_text())


def logLaw(fit, y):
    """The log law entrainFoam fits (SolvedWind.C, writeProfile): U = u*/kappa ln((y - y0)/z0),
    with the run's kappa (0.4 for a profile.json written before it was recorded)."""
    kappa = fit.get("kappa", 0.4)
    return fit["uStar"] / kappa * math.log((y - fit["displacementHeight"]) / fit["roughnessLength"])


def plot(case, output=None):
    """Writes profile.png beside the profile: velocity and fluid fraction against height, the
    fitted log law over its fit range."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows, fit = read(case)
    d = fit["diameter"]
    fig, (ax, ax2, ax3) = plt.subplots(1, 3, figsize=(12, 5), sharey=True)
    ax.plot([r[1] for r in rows], [r[0] for r in rows], "o", ms=3, label="entrainFoam")
    lo, hi = fit["fitRange"]
    heights = [lo + (hi - lo) * k / 50 for k in range(51)]
    law = [logLaw(fit, h * d + fit["surfaceHeight"]) for h in heights]
    ax.plot(law, heights, "-", label="log law: z0 = %.3g d, zero plane %.3g d below, R² = %.4f"
            % (fit["roughnessLength"] / d, fit["zeroPlaneDepth"], fit["rSquared"]))
    ax.set_xlabel("plan-averaged U [m/s]")
    ax.set_ylabel("height above the bed's surface [d]")
    ax.set_yscale("symlog", linthresh=1)
    ax.axhline(0, color="grey", lw=0.5)
    ax.legend(fontsize=8, loc="lower right")
    ax2.plot([r[2] for r in rows], [r[0] for r in rows], "-")
    ax2.set_xlabel("fluid fraction")
    # the eddy viscosity against the log law's kappa u* (z - zero plane), both in kappa u* d
    kappa = fit.get("kappa", 0.4)
    scale = kappa * fit["uStar"] * d
    ax3.plot([r[3] / scale for r in rows], [r[0] for r in rows], "-", label="entrainFoam")
    depth = fit["zeroPlaneDepth"]
    ax3.plot([max(h + depth, 0) for h, *_ in rows], [r[0] for r in rows], "--",
             label="log law: z above the zero plane")
    ax3.set_xlabel("eddy viscosity / (kappa u* d)")
    ax3.set_xscale("symlog", linthresh=0.1)
    ax3.legend(fontsize=8)
    model = "with canopy sources" if fit.get("canopySources") else "plain"
    fig.suptitle("u* = %g m/s, k-epsilon %s" % (fit["uStar"], model))
    out = Path(output) if output else Path(case) / "postProcessing" / "profile" / "profile.png"
    fig.savefig(out, dpi=120)
    return out


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("case")
    parser.add_argument("-o", "--output")
    args = parser.parse_args(argv)
    print("plotProfile: wrote", plot(args.case, args.output))
    return 0

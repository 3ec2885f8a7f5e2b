"""The diameter sweep (cases/diameterSweep, the paper's Fig. 3a): two published laws of u*t
against the grain diameter, the settings of each diameter's sub-case, and the table and plot of
the sub-cases' thresholds beside the laws (plotSweep)."""
import csv
import math
import sys
from pathlib import Path

from . import plots
from .files import read_json
from .tables import write_csv

RHO_P, RHO_F, G = 2650.0, 1.225, 9.81  # [kg/m^3, kg/m^3, m/s^2] Table 1 of the paper


def bagnold(d):
    """Bagnold (1941): u*t = A sqrt((rho_p - rho_f)/rho_f g d), A = 0.1 [m/s]; d [m]."""
    return 0.1 * math.sqrt((RHO_P - RHO_F) / RHO_F * G * d)


def shields(u_star, d):
    """The Shields number rho_f u*^2 / ((rho_p - rho_f) g d) of a friction velocity [m/s]; d [m]."""
    return RHO_F * u_star ** 2 / ((RHO_P - RHO_F) * G * d)


def shao_lu(d):
    """Shao & Lu (2000): u*t = sqrt(A_N (rho_p g d / rho_f + gamma / (rho_f d))), A_N = 0.0123,
    gamma = 3e-4 kg/s^2 [m/s]; d [m]."""
    return math.sqrt(0.0123 * (RHO_P * G * d / RHO_F + 3e-4 / (RHO_F * d)))


# The search's bracket as multiples of Bagnold's u*t, by wind: the paper's log law lifts grains
# below Bagnold's value; the momentum-consistent winds (the drag-partition log law, the porous
# bed) put 200 um sand near 1 m/s, five times Bagnold's (docs/entrainment.md, docs/coupling.md).
BRACKETS = dict(logLaw=(0.25, 1.25), dragPartition=(1.0, 8.0), porous=(1.0, 8.0))
# With gusts (GUSTS=K ./Allrun) the threshold is the u* of 50 % take-off probability over a grid
# of friction velocities, as multiples of Bagnold's u*t and its number of points. Both
# momentum-consistent winds put the mean threshold at 5.3-5.6 times Bagnold's at every diameter
# (README.md), and the gusts lowered the 80 d bed's by 4-7 % (docs/gusts.md): points 5.5 % apart
# from 4.4 times Bagnold's. The first sweep's six, to 5.9, missed the rise at 100 µm (one u* of
# six with take-offs, under the drag partition); eight, to 6.5, hold it at every diameter (and
# keep the six's trials). The paper's log law has no such constant ratio (0.38-1.10 of Bagnold's
# over the sweep), so it has no grid.
GUST_GRIDS = dict(dragPartition=(4.4, 6.5, 8), porous=(4.4, 6.5, 8))


def sub_case_settings(diameter_um, wind="logLaw"):
    """particles/diameter [m], the window endTime [s] (0.2 s at 200 µm, in proportion to d), the
    search's bracket [m/s] (BRACKETS times Bagnold's u*t) of one diameter under a wind, and the
    grid of u* with gusts (GUST_GRIDS; None for a wind without one)."""
    if wind not in BRACKETS:
        raise ValueError("unknown wind %r: one of %s" % (wind, ", ".join(BRACKETS)))
    d = diameter_um * 1e-6
    low, high = BRACKETS[wind]
    grid = None
    if wind in GUST_GRIDS:
        first, last, n = GUST_GRIDS[wind]
        grid = "%.4g:%.4g:%d" % (first * bagnold(d), last * bagnold(d), n)
    return dict(diameter=d, endTime=round(0.2 * diameter_um / 200, 4),
                lower=round(low * bagnold(d), 4), upper=round(high * bagnold(d), 4), grid=grid)


def settings_main(argv=None):
    """Prints `diameter endTime lower upper grid` of one diameter [µm] (and wind), for the
    Allrun; grid is LO:HI:N for entrainmentProbability, or - where the wind has none."""
    argv = sys.argv[1:] if argv is None else argv
    s = sub_case_settings(float(argv[0]), *(argv[1:2]))
    print("%.6g %.6g %.6g %.6g %s" % (s["diameter"], s["endTime"], s["lower"], s["upper"],
                                      s["grid"] or "-"))


def collect(folder):
    """The thresholds of the sub-cases d<µm>/ that have one, by diameter."""
    rows = []
    subs = [p for p in Path(folder).glob("d*") if p.name[1:].isdigit()]
    for sub in sorted(subs, key=lambda p: int(p.name[1:])):
        t = read_json(sub / "postProcessing" / "threshold" / "threshold.json")
        if t is None:
            continue
        d = int(sub.name[1:]) * 1e-6
        rows.append(dict(diameter=d, uStarThreshold=t["uStarThreshold"], lower=t["lower"],
                         upper=t["upper"], bagnold=bagnold(d), shaoLu=shao_lu(d),
                         ratioBagnold=t["uStarThreshold"] / bagnold(d),
                         ratioShaoLu=t["uStarThreshold"] / shao_lu(d),
                         shields=shields(t["uStarThreshold"], d)))
    return rows


def earlier_rows(table):
    """The rows of an earlier diameterSweep.csv, as collect gives them."""
    with open(table) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def main(argv=None):
    """plotSweep [FOLDER] [--with CSV] [--beside CSV]: FOLDER (default: cases/diameterSweep) holds
    the sub-cases; writes FOLDER/postProcessing/diameterSweep.csv and diameterSweep.png. --with
    adds the rows of an earlier table (a sweep run in parts, on other machines) for the diameters
    that FOLDER has no threshold of. --beside draws another sweep's table in the plot (the mean
    wind's beside the same wind's with gusts); FOLDER named gusts is the sweep of its parent's
    wind with gusts."""
    argv = list(sys.argv[1:] if argv is None else argv)
    extra, beside = [], []
    if "--with" in argv:
        k = argv.index("--with")
        extra = earlier_rows(argv[k + 1])
        del argv[k:k + 2]
    if "--beside" in argv:
        k = argv.index("--beside")
        beside = earlier_rows(argv[k + 1])
        del argv[k:k + 2]
    folder = Path(argv[0]) if argv else Path(__file__).resolve().parents[2] / "cases" / \
        "diameterSweep"
    rows = collect(folder)
    have = {round(r["diameter"], 9) for r in rows}
    rows = sorted(rows + [r for r in extra if round(r["diameter"], 9) not in have],
                  key=lambda r: r["diameter"])
    if not rows:
        sys.exit("plotSweep: no sub-case has a threshold yet")
    out = folder / "postProcessing"
    out.mkdir(exist_ok=True)
    columns = ["diameter", "uStarThreshold", "lower", "upper", "bagnold", "shaoLu",
               "ratioBagnold", "ratioShaoLu", "shields"]
    write_csv(out / "diameterSweep.csv", columns, rows,
              formats=dict(uStarThreshold="%.4f", lower="%.4f", upper="%.4f", bagnold="%.4f",
                           shaoLu="%.4f", ratioBagnold="%.3f", ratioShaoLu="%.3f",
                           shields="%.4f"))
    for r in rows:
        print("d = %3.0f um: u*t = %.3f m/s (%.3f-%.3f), Bagnold %.3f (ratio %.2f), Shao & Lu "
              "%.3f (ratio %.2f), Shields %.4f"
              % (r["diameter"] * 1e6, r["uStarThreshold"], r["lower"], r["upper"], r["bagnold"],
                 r["ratioBagnold"], r["shaoLu"], r["ratioShaoLu"], r["shields"]))
    winds = {"dragPartition": "drag-partition log law", "porous": "porous bed, twoWay"}
    where = folder.resolve()
    if where.name == "gusts":
        wind = winds.get(where.parent.name, "prescribed wind") + ", with gusts (u50)"
    else:
        wind = winds.get(where.name, "prescribed wind")
    plots.diameter_sweep(rows, out / "diameterSweep.png", bagnold, shao_lu, wind,
                         beside=beside)
    print("plotSweep: wrote %s/diameterSweep.csv and diameterSweep.png" % out)

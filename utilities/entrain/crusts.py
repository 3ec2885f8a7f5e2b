"""The crust studies' variants side by side (utilities/crustVariants): the tables of
cases/crustStrength and cases/crustThickness run as VARIANT=... [WIND=...] [GUSTS=1] ./Allrun
(in their variants/<name>/ folders), one table and one plot, with how each crust failed.

usage: crustVariants STRENGTH_CASE THICKNESS_CASE OUT_PREFIX
  writes OUT_PREFIX.csv and OUT_PREFIX.png; the paper's free sheet (each case's own
  postProcessing/study.csv, else docs/crustStrength.csv and docs/crustThickness.csv) is drawn beside.

The mechanism of a point is read from the search's trial that took off at the lowest u* (the
table's ...AtThreshold columns, docs/studies.md): which grain left (crust or sand), and whether the
crust moved downwind as a body meanwhile (mean travel of its grains of at least SLID_D grain
diameters: slid), with the bonds it broke and how.
"""

import argparse
import csv
import sys
from pathlib import Path

from . import dictionary, plots
from .tables import markdown_table, write_csv

SLID_D = 1.0  # [d] a crust whose grains travelled a grain diameter on average moved as a body
COLUMNS = ["study", "variant", "strength", "thickness", "uStarThreshold", "lower", "upper",
           "ratioToSand", "bondsBroken", "failureMode", "takeoffGrain", "crustTravel_d",
           "sandTravel_d", "mechanism"]


class CrustError(Exception):
    """A missing or malformed table, reported without a traceback."""


def mechanism(row, diameter):
    """(takeoffGrain, crust travel [d], sand travel [d], mechanism) of a study row."""
    def number(key):
        v = row.get(key, "")
        return float(v) if v not in ("", None) else None

    crust = number("crustEntrainedAtThreshold")
    travel = number("crustTravelAtThreshold")
    sand = number("sandTravelAtThreshold")
    grains = number("crustGrains") or 0
    if grains == 0:
        return "sand", None, None if sand is None else sand / diameter, "sand bed"
    if crust is None or travel is None:
        return "", None, None, ""
    grain = "crust" if crust > 0 else "sand"
    slid = travel / diameter >= SLID_D
    what = {("crust", False): "crust grain torn out",
            ("crust", True): "crust grain freed from a crust moving downwind",
            ("sand", False): "sand grain, the crust holding",
            ("sand", True): "sand grain from under a crust moving downwind"}[(grain, slid)]
    return grain, travel / diameter, None if sand is None else sand / diameter, what


def read_rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def variant_rows(case, study, diameter):
    """The rows of every variant of one case (case/variants/<name>/postProcessing/study.csv)."""
    out = []
    other = "thickness" if study == "strength" else "strength"
    for table in sorted(Path(case).glob("variants/*/postProcessing/study.csv")):
        name = table.parent.parent.name
        props = table.parent.parent / "constant" / "demProperties"
        fixed = dictionary.lookup(dictionary.read(props), "crust/" + other) if props.is_file() \
            else None
        for r in read_rows(table):
            r.setdefault(other, fixed or "")
            grain, travel, sand, what = mechanism(r, diameter)
            out.append(dict(study=study, variant=name, strength=r.get("strength", ""),
                            thickness=r.get("thickness", ""),
                            uStarThreshold=float(r["uStarThreshold"]),
                            lower=float(r["lower"]), upper=float(r["upper"]),
                            ratioToSand=r.get("ratioToSand", ""),
                            bondsBroken=r.get("bondsBrokenAtThreshold", ""),
                            failureMode=r.get("failureMode", ""), takeoffGrain=grain,
                            crustTravel_d=travel, sandTravel_d=sand, mechanism=what))
    return out


def beside_rows(case, docs_csv):
    """The paper's free sheet: the case's own table, else the one kept in docs/."""
    own = Path(case) / "postProcessing" / "study.csv"
    path = own if own.is_file() else Path(docs_csv)
    return read_rows(path) if path.is_file() else []


def markdown(rows):
    """The table's lines for a README: one row per point, the mechanism in words."""
    def cell(v, spec="%.3g"):
        return "–" if v in (None, "") else (spec % v if isinstance(v, float) else str(v))
    return markdown_table(
        ["variant", "CS [G]", "CT [D]", "u\\*t [m/s]", "bracket", "bonds broken", "mode",
         "crust travel [d]", "sand travel [d]", "how it failed"],
        [[r["variant"], cell(r["strength"]), cell(r["thickness"]),
          "%.3f" % r["uStarThreshold"], "%.3f–%.3f" % (r["lower"], r["upper"]),
          cell(r["bondsBroken"]), cell(r["failureMode"]), cell(r["crustTravel_d"]),
          cell(r["sandTravel_d"]), r["mechanism"]] for r in rows])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("strength_case")
    ap.add_argument("thickness_case")
    ap.add_argument("out_prefix")
    ap.add_argument("--diameter", type=float, default=200e-6, help="d [m] (200e-6)")
    ap.add_argument("--markdown", action="store_true", help="also print the table in markdown")
    a = ap.parse_args(argv)
    try:
        rows = (variant_rows(a.strength_case, "strength", a.diameter) +
                variant_rows(a.thickness_case, "thickness", a.diameter))
        if not rows:
            raise CrustError("no variants/*/postProcessing/study.csv under %s or %s: run "
                             "VARIANT=... ./Allrun there first" % (a.strength_case,
                                                                   a.thickness_case))
        docs = Path(__file__).resolve().parents[2] / "docs"
        beside = dict(strength=beside_rows(a.strength_case, docs / "crustStrength.csv"),
                      thickness=beside_rows(a.thickness_case, docs / "crustThickness.csv"))
    except (CrustError, KeyError, ValueError) as e:
        print("crustVariants: %s" % e, file=sys.stderr)
        return 1
    out = Path(a.out_prefix)
    write_csv(out.with_suffix(".csv"), COLUMNS, rows,
              formats=dict(crustTravel_d="%.3g", sandTravel_d="%.3g"))
    plots.crust_variants(rows, beside, out.with_suffix(".png"))
    if a.markdown:
        print("\n".join(markdown(rows)))
    print("crustVariants: wrote %s and %s (%d rows)" % (out.with_suffix(".csv"),
                                                        out.with_suffix(".png"), len(rows)))
    return 0

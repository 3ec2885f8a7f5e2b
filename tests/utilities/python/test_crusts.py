"""utilities/entrain/crusts.py: the mechanism read from a study row, and the variants' table."""
import csv

from entrain import crusts

D = 200e-6


def row(**kw):
    base = dict(crustGrains="200", crustEntrainedAtThreshold="0", crustTravelAtThreshold="0",
                sandTravelAtThreshold="0")
    base.update({k: str(v) for k, v in kw.items()})
    return base


def test_mechanism_names_the_grain_and_whether_the_crust_moved():
    assert crusts.mechanism(row(crustEntrainedAtThreshold=1), D)[3] == "crust grain torn out"
    grain, travel, sand, what = crusts.mechanism(
        row(crustEntrainedAtThreshold=0, crustTravelAtThreshold=3 * D,
            sandTravelAtThreshold=D), D)
    assert (grain, what) == ("sand", "sand grain from under a crust moving downwind")
    assert abs(travel - 3) < 1e-12 and abs(sand - 1) < 1e-12
    # a grain diameter is where a crust counts as having moved
    assert "moving" not in crusts.mechanism(row(crustEntrainedAtThreshold=2,
                                                crustTravelAtThreshold=0.99 * D), D)[3]
    assert "moving" in crusts.mechanism(row(crustEntrainedAtThreshold=2,
                                            crustTravelAtThreshold=1.0 * D), D)[3]
    assert crusts.mechanism(row(crustGrains=0), D)[3] == "sand bed"
    # a table of a solver that did not record the motion: no mechanism claimed
    assert crusts.mechanism(dict(crustGrains="200"), D) == ("", None, None, "")


def test_variants_table_and_plot(tmp_path):
    for case, key in (("strength", "strength"), ("thickness", "thickness")):
        table = tmp_path / case / "variants" / "plates" / "postProcessing" / "study.csv"
        table.parent.mkdir(parents=True)
        with open(table, "w") as f:
            w = csv.writer(f)
            w.writerow([key, "uStarThreshold", "lower", "upper", "crustGrains",
                        "bondsBrokenAtThreshold", "failureMode", "crustEntrainedAtThreshold",
                        "crustTravelAtThreshold", "sandTravelAtThreshold"])
            w.writerow([5, 0.5, 0.49, 0.51, 200, 12, "tension", 1, 2e-5, 1e-5])
    out = tmp_path / "variants"
    assert crusts.main([str(tmp_path / "strength"), str(tmp_path / "thickness"), str(out)]) == 0
    rows = list(csv.DictReader(open(out.with_suffix(".csv"))))
    assert [r["study"] for r in rows] == ["strength", "thickness"]
    assert rows[0]["mechanism"] == "crust grain torn out" and rows[0]["crustTravel_d"] == "0.1"
    assert out.with_suffix(".png").stat().st_size > 1000
    # nothing to read: a clear message, exit 1
    assert crusts.main([str(tmp_path / "none"), str(tmp_path / "none"), str(out)]) == 1

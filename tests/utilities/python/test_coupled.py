"""cases/coupledVsPrescribed's tables (entrain.coupled): the porous knobs' table against the
base's search, and the winds' table over both beds with its Shields numbers and plot."""
import csv
import json

import pytest

from entrain import coupled


def test_shields_number_of_200_um_sand():
    # rho_f u*^2 / ((rho_p - rho_f) g d) at Bagnold's 0.206 m/s: his A^2 = 0.01
    assert coupled.shields(0.206) == pytest.approx(1.225 * 0.206 ** 2 / (2648.775 * 9.81 * 2e-4))
    assert coupled.shields(0.206) == pytest.approx(0.0100, abs=1e-4)


def write_search(folder, u, lower, upper, trials, cost):
    folder.mkdir(parents=True)
    (folder / "threshold.json").write_text(json.dumps(dict(
        uStarThreshold=u, lower=lower, upper=upper, trials=trials, trialWallTime=cost)))


def test_knob_table_compares_each_knob_with_the_base(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    write_search(tmp_path / "knobs/base/postProcessing/threshold", 1.0, 0.99, 1.01, 7, 600.0)
    write_search(tmp_path / "knobs/deltaT_5e-5/postProcessing/threshold", 1.02, 1.01, 1.03, 6,
                 300.0)
    coupled.knob_table(["base", "deltaT_5e-5", "kernel_6"])  # (kernel_6 not run: left out)
    rows = list(csv.DictReader(open(tmp_path / "postProcessing/porousKnobs/porousKnobs.csv")))
    assert [r["knob"] for r in rows] == ["base", "deltaT_5e-5"]
    assert float(rows[1]["change"]) == pytest.approx(0.02)
    assert float(rows[1]["costRatio"]) == pytest.approx(0.5)
    assert float(rows[0]["change"]) == 0.0


def test_knob_table_without_finished_knobs_stops(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(SystemExit):
        coupled.knob_table(["base"])


def test_winds_table_prints_ratios_and_shields_numbers(tmp_path, capsys):
    table = tmp_path / "winds.csv"
    table.write_text("bed,mode,uStarThreshold,lower,upper,trials,measured\n"
                     "sand,prescribed,0.12,0.11,0.13,8,today\n"
                     "sand,twoWayPorous,1.2,1.1,1.3,8,today\n")
    coupled.winds_table([str(table), str(tmp_path / "winds.png")])
    lines = capsys.readouterr().out.splitlines()
    assert lines[1].startswith("| sand | twoWayPorous | 1.200 | 1.100–1.300 | 10.0 | ")
    assert float(lines[1].split("|")[6]) == pytest.approx(coupled.shields(1.2), abs=1e-4)
    assert (tmp_path / "winds.png").stat().st_size > 1000


def test_failure_mode_is_the_mode_most_bonds_broke_by():
    from entrain import cases
    assert cases.failure_mode(dict(tension=3, bending=1, shear=5, twist=0)) == "shear"
    assert cases.failure_mode(dict(tension=2, bending=2, shear=0, twist=0)) == "tension"  # tie
    assert cases.failure_mode(dict(tension=0, bending=0, shear=0, twist=0)) == ""
    assert cases.failure_mode(None) == ""  # a run that did not count them

"""entrain.sweep: the published thresholds of the diameter sweep's laws and its sub-cases'
settings."""
import csv

import pytest

from entrain import sweep


def test_bagnold_at_200_um_is_the_published_value():
    # Bagnold's law with A = 0.1 gives 0.206 m/s for 200 µm quartz sand in air
    assert sweep.bagnold(200e-6) == pytest.approx(0.206, abs=5e-4)
    assert sweep.bagnold(800e-6) == pytest.approx(2 * sweep.bagnold(200e-6))  # ~ sqrt(d)


def test_shao_lu_has_its_minimum_near_107_um():
    # d u*t/dd = 0 where rho_p g d / rho_f = gamma / (rho_f d): d = sqrt(gamma / (rho_p g))
    d_min = (3e-4 / (2650 * 9.81)) ** 0.5
    assert d_min == pytest.approx(107e-6, rel=0.01)
    assert sweep.shao_lu(d_min) < sweep.shao_lu(0.5 * d_min)
    assert sweep.shao_lu(d_min) < sweep.shao_lu(2 * d_min)
    assert sweep.shao_lu(200e-6) == pytest.approx(0.259, abs=1e-3)


def test_sub_case_settings_scale_with_the_diameter():
    s = sweep.sub_case_settings(400)
    assert s["diameter"] == pytest.approx(4e-4)
    assert s["endTime"] == pytest.approx(0.4)
    assert s["lower"] == pytest.approx(0.25 * sweep.bagnold(4e-4), abs=1e-4)
    assert s["upper"] == pytest.approx(1.25 * sweep.bagnold(4e-4), abs=1e-4)


@pytest.mark.parametrize("wind", ["dragPartition", "porous"])
def test_the_momentum_consistent_winds_search_above_bagnold(wind):
    s = sweep.sub_case_settings(200, wind)
    assert s["lower"] == pytest.approx(sweep.bagnold(2e-4), abs=1e-4)
    assert s["upper"] == pytest.approx(8 * sweep.bagnold(2e-4), abs=1e-4)
    with pytest.raises(ValueError, match="unknown wind"):
        sweep.sub_case_settings(200, "gusty")


def test_shields_number_of_bagnolds_threshold_is_about_a_hundredth():
    assert sweep.shields(sweep.bagnold(2e-4), 2e-4) == pytest.approx(0.01, rel=1e-3)


def test_plot_sweep_joins_an_earlier_table_for_the_diameters_it_lacks(tmp_path):
    # one sub-case of 500 um here, an earlier table of 200 and 500 um: the table keeps this
    # folder's 500 um and the earlier 200 um, in order of d
    import json
    sub = tmp_path / "d500" / "postProcessing" / "threshold"
    sub.mkdir(parents=True)
    (sub / "threshold.json").write_text(json.dumps(dict(uStarThreshold=1.7, lower=1.69,
                                                        upper=1.71)))
    earlier = tmp_path / "earlier.csv"
    earlier.write_text("diameter,uStarThreshold,lower,upper,bagnold,shaoLu,ratioBagnold,"
                       "ratioShaoLu,shields\n0.0002,1.08,1.07,1.09,0.206,0.259,5.2,4.2,0.28\n"
                       "0.0005,9.9,9.8,10.0,0.326,0.370,30,27,9\n")
    sweep.main([str(tmp_path), "--with", str(earlier)])
    rows = list(csv.DictReader(open(tmp_path / "postProcessing" / "diameterSweep.csv")))
    assert [float(r["diameter"]) for r in rows] == [0.0002, 0.0005]
    assert [float(r["uStarThreshold"]) for r in rows] == [1.08, 1.7]
    assert (tmp_path / "postProcessing" / "diameterSweep.png").is_file()


@pytest.mark.parametrize("wind", ["dragPartition", "porous"])
def test_the_gusts_grid_spans_the_momentum_consistent_ratio_to_bagnold(wind):
    # eight u* from 4.4 to 6.5 times Bagnold's: the mean winds' 5.3-5.6 and 4-7 % either side
    s = sweep.sub_case_settings(300, wind)
    lo, hi, n = s["grid"].split(":")
    assert float(lo) == pytest.approx(4.4 * sweep.bagnold(3e-4), rel=1e-3)
    assert float(hi) == pytest.approx(6.5 * sweep.bagnold(3e-4), rel=1e-3)
    assert int(n) == 8
    assert sweep.sub_case_settings(300)["grid"] is None  # the paper's log law has none


def test_plot_sweep_of_gusts_draws_the_mean_sweep_beside(tmp_path, capsys):
    import json
    gusts = tmp_path / "porous" / "gusts"
    for um, u in ((200, 1.0), (500, 1.6)):
        sub = gusts / ("d%d" % um) / "postProcessing" / "threshold"
        sub.mkdir(parents=True)
        (sub / "threshold.json").write_text(json.dumps(dict(uStarThreshold=u, lower=u - 0.05,
                                                            upper=u + 0.05, probability=True)))
    mean = tmp_path / "mean.csv"
    mean.write_text("diameter,uStarThreshold,lower,upper,bagnold,shaoLu,ratioBagnold,"
                    "ratioShaoLu,shields\n0.0002,1.08,1.07,1.09,0.206,0.259,5.2,4.2,0.28\n")
    sweep.main([str(gusts), "--beside", str(mean)])
    rows = list(csv.DictReader(open(gusts / "postProcessing" / "diameterSweep.csv")))
    # the table is the gusts' sweep alone; the mean sweep only in the plot
    assert [float(r["uStarThreshold"]) for r in rows] == [1.0, 1.6]
    assert float(rows[0]["shields"]) == pytest.approx(sweep.shields(1.0, 2e-4), rel=1e-3)
    assert (gusts / "postProcessing" / "diameterSweep.png").stat().st_size > 5000

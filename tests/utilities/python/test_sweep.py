"""entrain.sweep: the published thresholds of the diameter sweep's laws and its sub-cases'
settings."""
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

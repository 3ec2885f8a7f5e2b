"""entrain.profile and entrain.coupled.shields: the porous bed's log law as entrainFoam fits it, its
plot from a profile written as entrainFoam writes it, and the Shields number of a threshold."""
import json
import math

import pytest

from entrain import coupled, profile

FIT = dict(uStar=0.3, surfaceHeight=2.4e-3, roughnessLength=6.67e-6, displacementHeight=2.2e-3,
           zeroPlaneDepth=1.0, zeroPlaneOnRangeEdge=False, diameter=2e-4, bodyForce=1.0,
           fitRange=[5, 50], fitPoints=10, rSquared=0.999)


def test_log_law_is_zero_at_the_roughness_height_and_grows_by_u_star_over_kappa_per_e_fold():
    y0, z0 = FIT["displacementHeight"], FIT["roughnessLength"]
    assert profile.logLaw(FIT, y0 + z0) == pytest.approx(0.0, abs=1e-12)
    assert profile.logLaw(FIT, y0 + math.e * z0) == pytest.approx(0.3 / 0.4, rel=1e-12)
    assert profile.logLaw(FIT, y0 + math.e ** 2 * z0) == pytest.approx(2 * 0.3 / 0.4, rel=1e-12)


def test_log_law_uses_the_runs_kappa():
    fit = dict(FIT, kappa=0.41)
    y0, z0 = fit["displacementHeight"], fit["roughnessLength"]
    assert profile.logLaw(fit, y0 + math.e * z0) == pytest.approx(0.3 / 0.41, rel=1e-12)


@pytest.mark.parametrize("withTurbulence", [False, True])
def test_plot_writes_a_png_beside_the_profile_with_or_without_the_turbulence_columns(
        tmp_path, withTurbulence):
    folder = tmp_path / "postProcessing" / "profile"
    folder.mkdir(parents=True)
    d, s = FIT["diameter"], FIT["surfaceHeight"]
    rows = ["height,heightAboveSurface,velocity,fluidFraction"
            + (",turbulentViscosity,turbulentKineticEnergy" if withTurbulence else "")]
    for k in range(-6, 60, 3):
        y = s + k * d
        z = y - FIT["displacementHeight"]
        u = profile.logLaw(FIT, y) if z > FIT["roughnessLength"] else 0.0
        row = "%g,%g,%g,%g" % (y, k, u, 1.0 if k > 0 else 0.5)
        if withTurbulence:
            row += ",%g,%g" % (0.4 * 0.3 * max(z, 0.0), 0.3 if k > 0 else 0.0)
        rows.append(row)
    (folder / "profile.csv").write_text("\n".join(rows) + "\n")
    (folder / "profile.json").write_text(json.dumps(dict(FIT, canopySources=withTurbulence)))
    read, _ = profile.read(tmp_path)
    assert len(read) == 22 and all(len(r) == 4 for r in read)
    assert math.isnan(read[0][3]) != withTurbulence
    out = profile.plot(tmp_path)
    assert out == folder / "profile.png" and out.stat().st_size > 1000


def test_shields_number_of_bagnolds_threshold():
    # 200 um quartz in air at u* = 0.206 m/s (Bagnold): theta = rho u*^2 / ((rho_p - rho) g d)
    theta = 1.225 * 0.206 ** 2 / ((2650 - 1.225) * 9.81 * 200e-6)
    assert coupled.shields(0.206) == pytest.approx(theta, rel=1e-12)
    assert coupled.shields(0.206) == pytest.approx(0.0100, abs=2e-4)

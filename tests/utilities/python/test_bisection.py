"""entrain.bisection with a fake trial function of known threshold: the bracket holds it and
narrows to the tolerance, every trial is recorded, and wrong bounds are reported."""
import pytest

from entrain import bisection

THRESHOLD = 0.1234


def fake_trials(threshold=THRESHOLD, calls=None):
    def trials(points):
        if calls is not None:
            calls.append(list(points))
        return [dict(uStar=u, entrained=int(u >= threshold)) for u in points]
    return trials


@pytest.mark.parametrize("per_round", [1, 2, 3])
def test_search_brackets_the_threshold_within_the_tolerance(per_round):
    calls = []
    threshold, lo, hi, rows = bisection.search(fake_trials(calls=calls), 0.05, 0.4, 0.002,
                                               per_round)
    assert lo < THRESHOLD <= hi
    assert hi - lo <= 0.002 * (1 + 1e-9)
    assert threshold == pytest.approx(0.5 * (lo + hi))
    assert abs(threshold - THRESHOLD) <= 0.001
    # the bounds first, then rounds of per_round points inside the bracket
    assert calls[0] == [0.05, 0.4]
    assert all(len(c) == per_round for c in calls[1:])
    assert [r["uStar"] for r in rows] == [u for c in calls for u in c]
    assert all(r["entrained"] == int(r["uStar"] >= THRESHOLD) for r in rows)


def test_one_trial_per_round_halves_the_bracket():
    _, lo, hi, rows = bisection.search(fake_trials(), 0.0, 1.0, 1 / 64, 1)
    # 1 -> 1/64 in six halvings, after the two bounds
    assert len(rows) == 2 + 6
    assert hi - lo == pytest.approx(1 / 64)


def test_a_bracket_of_exactly_the_tolerance_is_done():
    _, lo, hi, rows = bisection.search(fake_trials(0.15), 0.1, 0.2, 0.1, 1)
    assert (lo, hi, len(rows)) == (0.1, 0.2, 2)


def test_take_off_at_the_lower_bound_is_reported():
    with pytest.raises(bisection.BracketError, match="at the lower bound 0.2 m/s"):
        bisection.search(fake_trials(0.1), 0.2, 0.4, 0.01, 2)


def test_no_take_off_at_the_upper_bound_is_reported():
    with pytest.raises(bisection.BracketError, match="at the upper bound 0.1 m/s within 0.2 s"):
        bisection.search(fake_trials(0.3), 0.05, 0.1, 0.01, 2, window=0.2)


def test_bad_settings_are_refused():
    with pytest.raises(ValueError):
        bisection.search(fake_trials(), 0.4, 0.05, 0.01, 1)


def test_interior_points_leave_the_ends_out():
    assert bisection.interior_points(0.0, 1.0, 3) == pytest.approx([0.25, 0.5, 0.75])


def test_narrowed_notes_a_response_that_is_not_monotonic():
    rows = [dict(uStar=0.1, entrained=0), dict(uStar=0.2, entrained=1),
            dict(uStar=0.3, entrained=0), dict(uStar=0.15, entrained=0)]
    lo, hi, inverted = bisection.narrowed(0.05, 0.4, rows)
    assert (lo, hi, inverted) == (0.15, 0.2, [0.3])
    notes = []

    def erratic(points):  # no take-off at 0.35, above take-offs at 0.15 and 0.25
        return [dict(uStar=u, entrained=int(u >= 0.1 and abs(u - 0.35) > 0.01)) for u in points]

    _, lo, hi, _ = bisection.search(erratic, 0.05, 0.45, 0.01, 3, note=notes.append)
    assert any("not monotonic" in n and "0.35" in n for n in notes), notes
    assert lo < 0.1 <= hi

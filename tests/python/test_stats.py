"""Statistics through the package agree with an independent numpy computation."""
import numpy as np
import pytest

import chute
from chute import stats


def test_summary_against_numpy():
    rng = np.random.default_rng(3)
    x, y = rng.normal(5, 2, 501), rng.normal(-1, 3, 501)
    s = stats.summarize(x, y, target=(1.0, 2.0))
    assert s.n == 501
    assert s.mean == pytest.approx([x.mean(), y.mean()], rel=1e-12)
    assert s.cov == pytest.approx(np.cov(x, y), rel=1e-10)
    assert s.std == pytest.approx([x.std(ddof=1), y.std(ddof=1)], rel=1e-12)
    # n odd: the median radius is one of the radii, exactly
    assert s.cep_mean == pytest.approx(np.median(np.hypot(x - x.mean(), y - y.mean())), rel=1e-12)
    assert s.cep_target == pytest.approx(np.median(np.hypot(x - 1, y - 2)), rel=1e-12)
    m, c = stats.mean_cov(x, y)
    assert np.allclose(c, s.cov) and np.allclose(m, s.mean)


def test_ellipse_closed_form():
    # diagonal covariance: axes along x and y, scaled by sqrt(-2 ln(1 - p))
    e = stats.ellipse([[9.0, 0.0], [0.0, 4.0]], 0.95)
    k = np.sqrt(-2 * np.log(0.05))
    assert e.semi_major == pytest.approx(3 * k, rel=1e-12) and e.semi_minor == pytest.approx(2 * k, rel=1e-12)
    assert abs(e.angle) < 1e-12


def test_fractions_and_convergence():
    x = np.array([0.0, 1.0, 2.0, 3.0])
    y = np.zeros(4)
    f, lo, hi = stats.fraction_in_circle(x, y, (0, 0), 1.5)
    assert f == 0.5 and lo < 0.5 < hi
    f, _, _ = stats.fraction_in_polygon(x, y, [(-0.5, -1), (2.5, -1), (2.5, 1), (-0.5, 1)])
    assert f == 0.75
    c = stats.convergence(x, y, [2, 4])
    assert c["mean_x"] == pytest.approx([0.5, 1.5])


def test_error_names_the_function():
    with pytest.raises(chute.InvalidArgError, match="chute_stats_summarize"):
        stats.summarize([1.0], [2.0])
    with pytest.raises(ValueError, match="differ"):
        stats.summarize([1.0, 2.0], [2.0])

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


def test_proportion_interval_is_wilsons():
    from statistics import NormalDist
    for k, n, conf in ((0, 10, 0.95), (7, 20, 0.9), (20, 20, 0.99), (513, 1000, 0.95)):
        z = NormalDist().inv_cdf(0.5 + conf / 2)
        p = k / n
        centre = (p + z * z / (2 * n)) / (1 + z * z / n)
        half = z / (1 + z * z / n) * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
        lo, hi = stats.proportion_interval(k, n, conf)
        assert (lo, hi) == pytest.approx((centre - half, centre + half), rel=1e-9, abs=1e-12)
    # the interval fraction_in_circle gives with its count is the 95 % one (to 1e-8: the
    # two compute z_0.975 differently, they differ at ~1e-9)
    x = np.arange(10.0)
    f, lo, hi = stats.fraction_in_circle(x, np.zeros(10), (0, 0), 3.5)
    assert (lo, hi) == pytest.approx(stats.proportion_interval(4, 10), rel=1e-8)
    with pytest.raises(chute.InvalidArgError, match="chute_stats_proportion_interval"):
        stats.proportion_interval(11, 10)


def test_polygon_count_area_centroid():
    # an L: the unit square [0,2]^2 without [1,2]x[1,2], counter-clockwise: area 3,
    # centroid (5/6, 5/6) (three unit squares with centres (0.5,0.5), (1.5,0.5), (0.5,1.5))
    L = [(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)]
    assert stats.polygon_area(L) == pytest.approx(3.0, rel=1e-15)
    assert stats.polygon_area(L[::-1]) == pytest.approx(-3.0, rel=1e-15)
    assert stats.polygon_centroid(L) == pytest.approx([5 / 6, 5 / 6], rel=1e-14)
    pts_x = np.array([0.5, 1.5, 0.5, 1.5, 3.0])
    pts_y = np.array([0.5, 0.5, 1.5, 1.5, 0.5])
    assert stats.count_in_polygon(pts_x, pts_y, L) == 3          # (1.5, 1.5) is in the notch
    # shifted up by 1: only (0.5, 0.5) -> (0.5, 1.5) is inside; (1.5, 0.5) -> the notch
    assert stats.count_in_polygon(pts_x, pts_y, L, shift=(0.0, 1.0)) == 1
    assert stats.count_in_polygon([], [], L) == 0
    with pytest.raises(chute.InvalidArgError):
        stats.polygon_centroid([(0, 0), (1, 1), (2, 2)])  # zero area
    assert stats.polygon_area([(0, 0), (1, 1), (2, 2)]) == 0.0

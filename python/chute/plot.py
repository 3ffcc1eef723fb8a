"""Plots with matplotlib (optional: importing this module needs it). Each returns its Axes.

landing_scatter: landing points with the CEP circle about the mean and confidence ellipses
(chute_stats_ellipse, bivariate-normal); convergence: running mean and std of x and y
against the sample count (the paper's Fig. 12); trajectory: ground track and altitude of a
recorded trajectory (Sim.run_to_landing(record_interval=...)); sobol: the indices of a
MonteCarlo.sobol study.
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Any, Optional, Sequence, Tuple

import numpy as np
if TYPE_CHECKING:  # annotations only (postponed): numpy < 1.21 has no numpy.typing
    from numpy.typing import ArrayLike, NDArray

try:
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle, Ellipse as _MplEllipse
except ImportError as e:  # pragma: no cover - exercised only without matplotlib
    raise ImportError("chute.plot needs matplotlib (Debian: apt-get install python3-matplotlib)") from e

from . import stats

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from .sensitivity import SobolStudy


def _xy(results_or_x: Any, y: Optional[ArrayLike] = None) -> Tuple[NDArray[np.float64], NDArray[np.float64]]:
    if y is None:
        return np.asarray(results_or_x.x), np.asarray(results_or_x.y)
    return np.asarray(results_or_x, dtype=float), np.asarray(y, dtype=float)


def landing_scatter(results: Any, y: Optional[ArrayLike] = None, ax: Optional[Axes] = None,
                    probabilities: Sequence[float] = (0.5, 0.9, 0.99), target: Optional[Sequence[float]] = None,
                    **scatter_kw: Any) -> Axes:
    """Landing points (Results, or x and y arrays), CEP circle about the mean, ellipses of p."""
    x, y = _xy(results, y)
    if ax is None:
        _, ax = plt.subplots(figsize=(6, 6))
    s = stats.summarize(x, y, target)
    ax.scatter(x, y, s=scatter_kw.pop("s", 6), alpha=scatter_kw.pop("alpha", 0.6), label=f"landings (n = {s.n})",
               **scatter_kw)
    ax.plot(*s.mean, "k+", ms=12, label="mean")
    ax.add_patch(Circle(tuple(s.mean), s.cep_mean, fill=False, color="k", ls="--",
                        label=f"CEP {s.cep_mean:.1f} m"))
    for p in probabilities:
        e = stats.ellipse(s.cov, p)
        ax.add_patch(_MplEllipse(tuple(s.mean), 2 * e.semi_major, 2 * e.semi_minor, angle=np.degrees(e.angle),
                                 fill=False, color="C3", alpha=0.4 + 0.6 * p, label=f"{100 * p:g} % ellipse"))
    if target is not None:
        ax.plot(*target, "rx", ms=10, label="target")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("east x (m)")
    ax.set_ylabel("north y (m)")
    ax.legend(loc="best", fontsize="small")
    ax.autoscale_view()
    return ax


def convergence(results: Any, y: Optional[ArrayLike] = None, ax: Optional[Axes] = None,
                counts: Optional[ArrayLike] = None) -> Axes:
    """Running mean and std of x and y vs samples."""
    x, y = _xy(results, y)
    c = stats.convergence(x, y, counts)
    if ax is None:
        _, ax = plt.subplots(figsize=(7, 4))
    for key, style in (("mean_x", "C0-"), ("mean_y", "C1-"), ("std_x", "C0--"), ("std_y", "C1--")):
        ax.plot(c["count"], c[key], style, label=key)
    ax.set_xscale("log")
    ax.set_xlabel("samples")
    ax.set_ylabel("m")
    ax.legend(fontsize="small")
    ax.grid(True, alpha=0.3)
    return ax


def trajectory(traj: NDArray[Any], axes: Optional[Tuple[Axes, Axes]] = None) -> Tuple[Axes, Axes]:
    """Ground track (payload and canopy) and altitude vs time; returns (ax_track, ax_alt)."""
    if axes is None:
        fig, axes = plt.subplots(1, 2, figsize=(10, 4.5))
    a1, a2 = axes
    a1.plot(traj["payload_x_m"], traj["payload_y_m"], label="payload")
    a1.plot(traj["canopy_x_m"], traj["canopy_y_m"], alpha=0.6, label="canopy")
    a1.plot(traj["payload_x_m"][-1], traj["payload_y_m"][-1], "kx", label="landing")
    a1.set_aspect("equal", adjustable="datalim")
    a1.set_xlabel("east x (m)")
    a1.set_ylabel("north y (m)")
    a1.legend(fontsize="small")
    a2.plot(traj["time_s"], traj["payload_z_m"], label="payload")
    a2.plot(traj["time_s"], traj["canopy_z_m"], alpha=0.6, label="canopy")
    a2.set_xlabel("time (s)")
    a2.set_ylabel("altitude (m)")
    a2.legend(fontsize="small")
    return a1, a2


def sobol(study: SobolStudy, output: str, ax: Optional[Axes] = None) -> Axes:
    """The Sobol indices of one output of a MonteCarlo.sobol study: per group a filled bar
    (first order S) over an outlined one (total ST), each with a +-1 standard-error whisker,
    as sensitivity.svg of `chute sensitivity` draws them."""
    o = study[output]
    if ax is None:
        fig, ax = plt.subplots(figsize=(6.5, 0.6 * len(study.groups) + 1.5))
    pos = np.arange(len(study.groups))
    if o.indices is None:
        ax.text(0.5, 0.5, f"{output}: constant, no indices", transform=ax.transAxes, ha="center")
    else:
        i = o.indices
        ax.barh(pos - 0.18, i.S, height=0.34, xerr=i.S_se, color="tab:blue", capsize=3, label="first order S")
        ax.barh(pos + 0.18, i.ST, height=0.34, xerr=i.ST_se, fill=False, edgecolor="tab:blue", capsize=3,
                label="total ST")
        ax.legend(fontsize="small")
    ax.set_yticks(pos)
    ax.set_yticklabels([g + (" (no spread)" if z else "") for g, z in zip(study.groups, study.zero_spread)])
    ax.invert_yaxis()
    ax.set_xlim(-0.1, max(1.05, ax.get_xlim()[1]))
    ax.axvline(0, color="k", lw=0.8)
    ax.set_xlabel(f"share of Var({output}), {study.rows_used} rows, {study.descents} descents")
    ax.grid(True, axis="x", alpha=0.3)
    return ax

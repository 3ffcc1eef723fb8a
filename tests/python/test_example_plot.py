"""The example script runs and saves its figure; the plot functions return their Axes."""
import os
import subprocess
import sys

import numpy as np
import pytest

import chute

mpl = pytest.importorskip("matplotlib", reason="python3-matplotlib is not installed")
mpl.use("Agg")


def test_dispersion_example_writes_a_png(root, tmp_path):
    out = tmp_path / "d.png"
    env = dict(os.environ, PYTHONPATH=str(root / "python"), MPLBACKEND="Agg")
    r = subprocess.run([sys.executable, str(root / "examples" / "dispersion.py"), "--samples", "40",
                        "--altitude", "200", "--out", str(out)], env=env, capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, r.stderr
    assert "40 of 40 samples landed" in r.stdout and "CEP" in r.stdout
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 10000


def test_plot_functions_return_axes(parts):
    import matplotlib.pyplot as plt
    from chute import plot
    wind = chute.Wind()
    wind.set_gust("3d", 8, 50, 250)
    sim = chute.Sim(*parts, wind=wind)
    sim.set_level_release((0, 0, 200), (0, 0, -19.2))
    mc = chute.MonteCarlo(sim, wind)
    mc.samples = 30
    res = mc.run(progress=False)
    ax = plot.landing_scatter(res, probabilities=(0.5, 0.95))
    assert isinstance(ax, plt.Axes)
    # the CEP circle and the two ellipses are on the axes, centred on the mean
    patches = ax.patches
    assert len(patches) == 3
    s = res.summary()
    assert np.allclose(patches[0].center, s.mean) and patches[0].radius == s.cep_mean
    e = chute.stats.ellipse(s.cov, 0.95)
    assert patches[2].width == pytest.approx(2 * e.semi_major)
    assert isinstance(plot.convergence(res), plt.Axes)
    s2 = mc.sample_sim(0)
    s2.run_to_landing(0.01, 600, record_interval=0.5)
    a1, a2 = plot.trajectory(s2.trajectory)
    assert isinstance(a1, plt.Axes) and len(a2.lines) == 2
    plt.close("all")


def test_sobol_plot_draws_the_indices(parts):
    import matplotlib.pyplot as plt
    from chute import plot
    wind = chute.Wind()
    wind.set_gust("3d", 4, 50, 250)
    wind.mean_constant = (5.0, 0.0, 0.0)
    sim = chute.Sim(*parts, wind=wind)
    sim.set_level_release((0, 0, 150), (0, 0, -19.2))
    mc = chute.MonteCarlo(sim, wind)
    mc.samples, mc.seed = 8, 3
    mc.set_input("wind_scale", "normal", 1.0, 0.2)
    st = mc.sobol(outputs=("x_m",))
    ax = plot.sobol(st, "x_m")
    assert isinstance(ax, plt.Axes)
    widths = [p.get_width() for p in ax.patches]  # S bars of every group, then ST bars
    assert widths == list(st["x_m"].indices.S) + list(st["x_m"].indices.ST)
    assert [t.get_text() for t in ax.get_yticklabels()] == ["gusts", "wind_scale"]
    plt.close("all")

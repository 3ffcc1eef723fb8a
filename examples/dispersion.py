#!/usr/bin/env python3
"""A landing-dispersion study with the chute Python package (docs/python.md).

Case P's canopy and payload (built from the stable classes), released level at 1000 m in a
mean wind from the west that grows with height, with 3-D gusts, an uncertain payload mass
and an uncertain wind speed. Runs a Monte Carlo, prints the statistics and saves a figure
(landing scatter with CEP circle and confidence ellipses, convergence, the trajectory of
sample 0) to a PNG.

    CHUTE_LIBRARY=build/lib/libchute.so.1 PYTHONPATH=python python3 examples/dispersion.py \
        --samples 300 --out dispersion.png
"""
import argparse

import numpy as np

import chute


def build_system():
    canopy, payload, net = chute.Canopy(), chute.Payload(), chute.Network()
    for i, (x, y) in enumerate(((1, 0.5), (1, -0.5), (-1, 0.5), (-1, -0.5))):
        payload.add_attach_point((x, y, 0))
        net.add_bridle(i, 2.06155, 1e6)
    wind = chute.Wind()
    # mean wind toward the east: 3 m/s at the ground, 8 m/s at 1000 m (linear in between)
    wind.set_mean_table([0.0, 1000.0], [3.0, 8.0], [0.0, 0.0])
    wind.set_gust("3d", psi_m_s=4.0, zone_thickness_m=50.0, z_top_m=1100.0)
    return canopy, payload, net, wind


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=300)
    ap.add_argument("--altitude", type=float, default=1000.0, help="release altitude, m")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default="dispersion.png")
    args = ap.parse_args()

    canopy, payload, net, wind = build_system()
    with chute.Sim(canopy, payload, net, wind=wind) as sim:
        sim.set_level_release((0.0, 0.0, args.altitude), (0.0, 0.0, -19.2))
        with chute.MonteCarlo(sim, wind) as mc:
            mc.samples, mc.seed = args.samples, args.seed
            mc.set_input("payload_mass_kg", "normal", 1000.0, 30.0)
            mc.set_input("wind_speed_factor", "uniform", 0.8, 1.2)
            try:
                res = mc.run()  # a text bar on a terminal; Ctrl-C keeps the finished samples
            except chute.Interrupted as e:
                res = e.result
                print(f"interrupted: {res.finished} samples finished")
            s = res.summary()
            print(f"{int(res.ok.sum())} of {len(res)} samples landed")
            print(f"mean landing  x {s.mean[0]:.1f} m, y {s.mean[1]:.1f} m (se {s.se_mean[0]:.2f}, {s.se_mean[1]:.2f})")
            print(f"std           x {s.std[0]:.1f} m, y {s.std[1]:.1f} m")
            print(f"CEP           {s.cep_mean:.1f} m about the mean (se {s.se_cep_mean:.2f} m)")
            e95 = chute.stats.ellipse(s.cov, 0.95)
            print(f"95% ellipse   {e95.semi_major:.1f} x {e95.semi_minor:.1f} m, "
                  f"{np.degrees(e95.angle):.1f} deg from east")
            with mc.sample_sim(0) as s0:
                s0.run_to_landing(mc.step, mc.time_limit, record_interval=0.5)
                traj = s0.trajectory

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from chute import plot
    fig = plt.figure(figsize=(12, 9))
    plot.landing_scatter(res, ax=fig.add_subplot(2, 2, 1), probabilities=(0.5, 0.95))
    plot.convergence(res, ax=fig.add_subplot(2, 2, 2))
    plot.trajectory(traj, axes=(fig.add_subplot(2, 2, 3), fig.add_subplot(2, 2, 4)))
    fig.suptitle(f"Case P canopy from {args.altitude:g} m, {len(res)} samples")
    fig.tight_layout()
    fig.savefig(args.out, dpi=90)
    print(f"figure: {args.out}")


if __name__ == "__main__":
    main()

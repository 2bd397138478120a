#!/usr/bin/env python3
"""Plots of a pact demo run, in the spirit of the paper's figures.

usage: plot_demo.py RUN.csv OUT_DIR   (python3-matplotlib and python3-numpy from Debian)
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def load(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, i] for i, name in enumerate(header)}


def mark_states(ax, d):
    t, s = d["time_s"], d["state"]
    for k in np.nonzero(np.diff(s))[0]:
        ax.axvline(t[k + 1], color="grey", linestyle=":", linewidth=1)
        ax.text(t[k + 1], ax.get_ylim()[1], " %d" % s[k + 1], va="top", fontsize=8, color="grey")


def figure(d, rows, path, title):
    fig, axes = plt.subplots(len(rows), 1, figsize=(9, 2.4 * len(rows)), sharex=True)
    axes = np.atleast_1d(axes)
    for ax, (ylabel, series) in zip(axes, rows):
        for label, y, style in series:
            ax.plot(d["time_s"], y, style, label=label, linewidth=1.2)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        if len(series) > 1 and len(series) <= 6:
            ax.legend(loc="best", fontsize=8)
        mark_states(ax, d)
    axes[-1].set_xlabel("time (s)")
    axes[0].set_title(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    d = load(sys.argv[1])
    out = sys.argv[2]
    com_x = [("measured", d["com_x_m"], "-"), ("desired", d["com_des_x_m"], "--"),
             ("estimated", d["com_est_x_m"], ":")]
    if "sole_x_m" in d:  # the demo's ground truth; a pactd log has none
        com_x.append(("soles (true)", d["sole_x_m"], "-."))
    figure(d, [("CoM x (m)", com_x),
               ("CoM z (m)", [("measured", d["com_z_m"], "-"), ("desired", d["com_des_z_m"], "--"),
                              ("estimated", d["com_est_z_m"], ":")])],
           out + "/com.png", "CoM tracking (state changes dotted)")
    figure(d, [("linear momentum (kg m/s)",
                [(a, d["lin_mom_%s_kgm_s" % a], "-") for a in "xyz"]),
               ("angular momentum (kg m^2/s)",
                [(a, d["ang_mom_%s_kgm2_s" % a], "-") for a in "xyz"])],
           out + "/momentum.png", "Centroidal momentum of the robot")
    figure(d, [("alpha", [("alpha", d["alpha"], "-")]), ("V", [("V", d["V"], "-")])],
           out + "/alpha_V.png", "alpha (< 0: the partner helps) and the Lyapunov function V")
    robot = [k for k in d if k.startswith("tau_robot_")]
    partner = [k for k in d if k.startswith("tau_partner_")]
    norm = np.sqrt(sum(d[k] ** 2 for k in robot))
    figure(d, [("robot torques (N m)", [(k[10:-3], d[k], "-") for k in robot]),
               ("|tau_R| (N m)", [("norm", norm, "-")]),
               ("partner torques (N m)", [(k[12:-3], d[k], "-") for k in partner])],
           out + "/torques.png", "Joint torques of both robots")
    figure(d, [("hand x-force (N)", [("left", d["l_hand_fx_N"], "-"), ("right", d["r_hand_fx_N"], "-")]),
               ("foot z-force (N)", [("left", d["l_foot_fz_N"], "-"), ("right", d["r_foot_fz_N"], "-"),
                                     ("chair", d["chair_fz_N"], "--")]),
               ("base tilt (deg)", [("tilt", np.degrees(d["base_tilt_rad"]), "-")])],
           out + "/contacts.png", "Measured interaction and contact forces")


if __name__ == "__main__":
    main()

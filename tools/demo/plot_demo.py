#!/usr/bin/env python3
"""Plots of a pact demo run, in the spirit of the paper's figures: com.png, momentum.png,
alpha_V.png, torques.png, contacts.png. Every plot marks and names the states and the safe state.

usage: plot_demo.py RUN.csv OUT_DIR   (python3-matplotlib and python3-numpy from Debian)

RUN.csv is pact_demo's sit_to_stand.csv or pact_log2csv's output (which lacks the simulation's
ground truth: those traces are left out). joint_limits.csv beside RUN.csv, if there, gives the
effort limits drawn on the torques.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

STATE_NAMES = {1: "1 balancing seated", 2: "2 CoM forward", 3: "3 onto the feet", 4: "4 lift"}
GROUPS = [  # torques.png's panels: name, joints by name prefix
    ("legs", ("l_hip", "r_hip", "l_knee", "r_knee", "l_ankle", "r_ankle")),
    ("arms", ("l_shoulder", "r_shoulder", "l_elbow", "r_elbow")),
    ("torso", ("torso",)),
]


def load(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, i] for i, name in enumerate(header)}


def load_limits(csv_path):
    path = os.path.join(os.path.dirname(os.path.abspath(csv_path)), "joint_limits.csv")
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        return {r["joint"]: float(r["effort_Nm"]) for r in csv.DictReader(f)}


def mark_states(axes, d):
    """State changes as dotted lines, named once above the top panel; the safe state shaded."""
    t, s = d["time_s"], d["state"].astype(int)
    changes = [0] + [k + 1 for k in np.nonzero(np.diff(s))[0]]
    for ax in axes:
        for k in changes[1:]:
            ax.axvline(t[k], color="grey", linestyle=":", linewidth=1)
    top = axes[0]
    for i, k in enumerate(changes):
        # Names step through three heights, so that short states do not overlap.
        y = (1.02, 1.10, 1.18)[i % 3]
        top.annotate(STATE_NAMES.get(s[k], str(s[k])), (t[k], y), xycoords=("data", "axes fraction"),
                     fontsize=8, color="dimgrey", annotation_clip=False)
    faulted = np.nonzero(d["faults"] != 0)[0]
    if faulted.size:
        t0 = t[faulted[0]]
        for ax in axes:
            ax.axvspan(t0, t[-1], color="tab:red", alpha=0.12, linewidth=0)
        axes[-1].annotate("safe state (fault 0x%x)" % int(d["faults"][faulted[0]]), (t0, 0.03),
                          xycoords=("data", "axes fraction"), fontsize=8, color="tab:red")


def figure(d, rows, path, title, legend_cols=1):
    fig, axes = plt.subplots(len(rows), 1, figsize=(10, 2.6 * len(rows)), sharex=True)
    axes = np.atleast_1d(axes)
    for ax, (ylabel, series, extra) in zip(axes, rows):
        for label, y, style in series:
            ax.plot(d["time_s"], y, style, label=label, linewidth=1.1)
        if extra:
            extra(ax)
        ax.set_ylabel(ylabel, fontsize=9)
        ax.grid(True, alpha=0.3)
        if len(series) > 1:
            ax.legend(loc="center left", bbox_to_anchor=(1.005, 0.5), fontsize=7, ncol=legend_cols)
    axes[-1].set_xlabel("time (s)")
    mark_states(axes, d)
    fig.suptitle(title, y=0.995)
    fig.tight_layout()
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)


def zero_line(ax):
    ax.axhline(0.0, color="black", linewidth=0.8)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    d = load(sys.argv[1])
    out = sys.argv[2]
    limits = load_limits(sys.argv[1])

    com_x = [("measured", d["com_x_m"], "-"), ("desired", d["com_des_x_m"], "--"),
             ("estimated", d["com_est_x_m"], ":")]
    if "sole_x_m" in d:  # the demo's ground truth; a pactd log has none
        com_x.append(("soles (true)", d["sole_x_m"], "-."))
    figure(d, [("CoM x (m)", com_x, None),
               ("CoM z (m)", [("measured", d["com_z_m"], "-"), ("desired", d["com_des_z_m"], "--"),
                              ("estimated", d["com_est_z_m"], ":")], None)],
           out + "/com.png", "CoM tracking")

    # The momentum error against its reference, as the paper plots it.
    lin_err = np.stack([d["lin_mom_%s_kgm_s" % a] - d["lin_mom_des_%s_kgm_s" % a] for a in "xyz"])
    rows = [("linear momentum error\n(kg m/s)",
             [(a, lin_err[i], "-") for i, a in enumerate("xyz")] +
             [("norm", np.linalg.norm(lin_err, axis=0), "k-")], zero_line)]
    if "ang_mom_des_x_kgm2_s" in d:
        ang_err = np.stack([d["ang_mom_%s_kgm2_s" % a] - d["ang_mom_des_%s_kgm2_s" % a]
                            for a in "xyz"])
        rows.append(("angular momentum error\n(kg m^2/s)",
                     [(a, ang_err[i], "-") for i, a in enumerate("xyz")] +
                     [("norm", np.linalg.norm(ang_err, axis=0), "k-")], zero_line))
    figure(d, rows, out + "/momentum.png",
           "Centroidal momentum error against its reference (chi - chi_d)")

    V = d["V"]
    V_floor = max(float(np.max(V)), 1e-12) * 1e-4  # a log axis: V = 0 at the reference
    figure(d, [("alpha (N, K_d-weighted\nmomentum rate)", [("alpha", d["alpha"], "-")], zero_line),
               ("V (K_d-weighted\n(kg m/s)^2, log)", [("V", np.maximum(V, V_floor), "-")],
                lambda ax: ax.set_yscale("log"))],
           out + "/alpha_V.png",
           "alpha (< 0: the partner helps, V falls faster) and the Lyapunov function V")

    rows = []
    for group, prefixes in GROUPS:
        names = [k[len("tau_robot_"):-3] for k in d if k.startswith("tau_robot_")]
        names = [n for n in names if n.startswith(prefixes)]
        series = [(n, d["tau_robot_%s_Nm" % n], "-") for n in names]
        lims = sorted({limits[n] for n in names if n in limits})

        def draw_limits(ax, lims=lims):
            for lim in lims:
                for sign in (-1, 1):
                    ax.axhline(sign * lim, color="tab:red", linewidth=0.8, linestyle="--")
        rows.append(("robot %s (N m)" % group, series, draw_limits if lims else zero_line))
    figure(d, rows, out + "/torques.png",
           "The robot's joint torques by group (dashed red: effort limits)", legend_cols=2)

    contact_rows = [
        ("hand x-force (N)", [("left", d["l_hand_fx_N"], "-"), ("right", d["r_hand_fx_N"], "-")],
         zero_line),
        ("z-force (N)", [("left foot", d["l_foot_fz_N"], "-"), ("right foot", d["r_foot_fz_N"], "-"),
                         ("chair", d["chair_fz_N"], "--")], zero_line),
        ("base tilt (deg)", [("tilt", np.degrees(d["base_tilt_rad"]), "-")], None)]
    figure(d, contact_rows, out + "/contacts.png", "Measured interaction and contact forces")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Plots model_check.csv (pact_demo --validate): the coupled model's predictions against the
plant's truth, tick by tick, with the states marked: model_check.png."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

PANELS = [
    ("l_hand_fx", "_N", "left hand, world x force (N)"),
    ("l_hand_fz", "_N", "left hand, world z force (N)"),
    ("l_thigh_fz", "_N", "left thigh, world z force (N)"),
    ("l_sole_fz", "_N", "left sole, world z force (N)"),
    ("dl_x_N", "", "momentum rate, linear x (N)"),
    ("dk_y_Nm", "", "momentum rate, angular y (N m)"),
    ("dds_9_rad_s2", "", "right shoulder yaw, acceleration (rad/s^2)"),
]
STATE_NAMES = {1: "1 seated", 2: "2 leaning", 3: "3 rising", 4: "4 standing", 0: "safe state"}


def main(csv_path, out_dir):
    with open(csv_path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{csv_path}: no rows")
    t = np.array([float(r["time_s"]) for r in rows])
    state = np.array([int(r["state"]) for r in rows])
    fig, axes = plt.subplots(len(PANELS), 1, figsize=(11, 2.2 * len(PANELS)), sharex=True)
    for ax, (name, unit, label) in zip(axes, PANELS):
        model = np.array([float(r[name + "_model" + unit]) for r in rows])
        plant = np.array([float(r[name + "_plant" + unit]) for r in rows])
        # In the safe state the model predicts nothing the controller uses: not drawn, so that
        # a fall's impacts do not set the scale.
        model[state == 0] = np.nan
        plant[state == 0] = np.nan
        ax.plot(t, plant, color="black", lw=0.8, label="plant")
        ax.plot(t, model, color="tab:red", lw=0.8, label="coupled model")
        ax.axhline(0.0, color="grey", lw=0.5)
        ax.set_ylabel(label, fontsize=8)
        for k in range(1, len(t)):
            if state[k] != state[k - 1]:
                ax.axvline(t[k], color="tab:blue", lw=0.6, ls="--")
    for k in range(len(t)):
        if k == 0 or state[k] != state[k - 1]:
            axes[0].annotate(STATE_NAMES.get(state[k], str(state[k])), (t[k], 1.02),
                             xycoords=("data", "axes fraction"), fontsize=8, color="tab:blue")
    axes[0].legend(loc="upper right", fontsize=8)
    axes[-1].set_xlabel("time (s)")
    fig.suptitle("The coupled model's predictions for the torque sent, against the plant", y=0.995)
    fig.tight_layout()
    fig.savefig(f"{out_dir}/model_check.png", dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: plot_model_check.py model_check.csv OUT_DIR")
    main(sys.argv[1], sys.argv[2])

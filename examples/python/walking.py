#!/usr/bin/python3
"""The three-link biped walking under its HZD controller: 20 steps simulated
with eom, its periodic gait and stability, and a Matplotlib plot of the
motion (angles, hip torques, virtual-constraint outputs; impacts dashed).

    /usr/bin/python3 examples/python/walking.py [--steps 20] [--output walking.png]
"""
import _eom_path  # noqa: F401  (Debian's python3 and build/python, when needed)
import argparse
import os

import numpy as np

import eom

here = os.path.dirname(os.path.abspath(__file__))
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--steps", type=int, default=20)
parser.add_argument("--output", default="walking.png", help="the plot (.png, .svg or .pdf)")
args = parser.parse_args()

system = eom.load_hybrid(os.path.join(here, "..", "three_link_walking.yaml"))
run = eom.simulate(system, steps=args.steps)
print(run)
times = [e.t for e in run.events]
durations = np.diff([0.0] + times)
lengths = np.array([e.step_length for e in run.events])
print("speed per step, m/s:", np.array2string(lengths / durations, precision=3))

gait = eom.gait(system)
print(gait)
print("eigenvalues:", np.array2string(np.abs(gait.eigenvalues), precision=4))

import matplotlib  # noqa: E402
if "MPLBACKEND" not in os.environ:
    matplotlib.use("Agg")  # a file, not a window
import matplotlib.pyplot as plt  # noqa: E402

fig, axes = plt.subplots(4, 1, figsize=(9, 10), sharex=True)
for k, name in enumerate(run.coordinate_name[2:], start=2):
    axes[0].plot(run.t, run.q[:, k], label=name)
axes[0].set_ylabel("angle (rad)")
for k, name in enumerate(run.velocity_name[2:], start=2):
    axes[1].plot(run.t, run.qd[:, k], label=name)
axes[1].set_ylabel("rate (rad/s)")
for k, name in enumerate(run.input_name):
    axes[2].plot(run.t, run.u[:, k], label=f"u ({name})")
axes[2].set_ylabel("hip torque (N m)")
for k in range(run.y.shape[1]):
    axes[3].plot(run.t, run.y[:, k], label=f"y{k + 1}")
axes[3].set_ylabel("HZD output (rad)")
axes[3].set_xlabel("t (s)")
for ax in axes:
    for t in times:
        ax.axvline(t, color="grey", linestyle="--", linewidth=0.6)
    ax.legend(loc="upper right", fontsize=8)
    ax.grid(alpha=0.3)
fig.suptitle(f"{system.model.name}: {len(times)} steps, gait speed {gait.speed:.3f} m/s "
             f"(spectral radius {gait.spectral_radius:.3f}); impacts dashed")
fig.tight_layout()
fig.savefig(args.output, dpi=110)
print("plot written to", args.output)

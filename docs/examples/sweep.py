#!/usr/bin/python3
"""A parameter sweep with the pronk Python module (docs/python.md).

The walking trot's fore and hind duty factors swept together from 0.40 to 0.75: for each,
a 10 s roll-out, its forward speed once the command ramp is over (against that
command) and its cost of transport, plotted to
docs/images/python_sweep.png. The roll-outs run on two threads at once: pronk.rollout
releases the GIL while the robot runs.

    PYTHONPATH=build/python /usr/bin/python3 docs/examples/sweep.py
"""
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import matplotlib

matplotlib.use("Agg")   # no display needed
import matplotlib.pyplot as plt
import numpy as np

import pronk

HERE = Path(__file__).resolve().parent
OUT = HERE.parent / "images" / "python_sweep.png"
SECONDS = 10.0

base = pronk.load_preset(Path(pronk.PRESETS_DIR) / "walking_trot.json")
duties = np.round(np.arange(0.40, 0.751, 0.05), 2)


def roll_out(duty):
    p = base.copy()
    p["gait.duty_fore"] = duty
    p["gait.duty_hind"] = duty
    metrics, _ = pronk.rollout(p, seconds=SECONDS)
    return metrics


with ThreadPoolExecutor(max_workers=2) as pool:
    results = list(pool.map(roll_out, duties))

speed = np.array([m["steady_speed_mps"] for m in results])
cot = np.array([m["cost_of_transport"] for m in results])
fell = np.array([m["fell"] for m in results])
# A fall has no steady speed, and its cost of transport is of a stumble: not plotted.
speed[fell] = np.nan
cot[fell] = np.nan
# The command after its ramp, the same for every run that lasted past the ramp.
command = next(m["steady_command_mps"] for m in results if not m["fell"])

print(f"{'duty':>5} {'steady m/s':>10} {'mean m/s':>9} {'CoT':>7} {'flight':>7}  fell")
for d, m in zip(duties, results):
    print(f"{d:5.2f} {m['steady_speed_mps']:10.3f} {m['mean_speed_mps']:9.3f} {m['cost_of_transport']:7.3f} "
          f"{m['flight_fraction']:7.3f}  {m['fell']}")

fig, (ax_v, ax_c) = plt.subplots(2, 1, sharex=True, figsize=(6.4, 5.2), constrained_layout=True)
ax_v.plot(duties, speed, "o-", color="tab:blue", label="forward speed after the ramp")
ax_v.axhline(command, color="gray", ls="--", lw=1, label=f"command ({command:.2f} m/s)")
ax_v.set_ylabel("speed [m/s]")
ax_v.legend(loc="best", fontsize=8)
ax_c.plot(duties, cot, "s-", color="tab:red")
ax_c.set_ylabel("cost of transport")
ax_c.set_xlabel("duty factor (fore = hind)")
for ax in (ax_v, ax_c):
    ax.grid(alpha=0.3)
    for d in duties[fell]:
        ax.axvspan(d - 0.02, d + 0.02, color="k", alpha=0.1)
        ax.text(d, 0.8, "fell", transform=ax.get_xaxis_transform(), ha="center", va="center", fontsize=8)
fig.suptitle(f"{base.name}: duty factor sweep, {SECONDS:.0f} s roll-outs" +
             (" (shaded: fell)" if fell.any() else ""), fontsize=10)
OUT.parent.mkdir(parents=True, exist_ok=True)
fig.savefig(OUT, dpi=120)
print(f"wrote {OUT}")

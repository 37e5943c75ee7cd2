#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Fig. 5 of Patel et al. (2017) from Python: r_S1, r_S2, r_S3 over the heave and the largest-volume
cylinder, its radius proven for every heave of its range (as swz run's summary.json). Usage, from the
repository root: PYTHONPATH=build/python /usr/bin/python3 examples/fig5.py [Z_STEP_M] [OUT.png]
(the interpreter the module was built for; after `pip install .` into a venv, that venv's python)."""
import sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import swz

step = float(sys.argv[1]) if len(sys.argv) > 1 else 0.005
table = swz.run_swz(swz.load_robot("robots/3rrs_iztech.urdf"), 0.0, 1.475, step)  # proves the cylinders
z, c = table["z_m"], table["cylinders"]["largest_volume"]
for level, style in (("s1", "b-"), ("s2", "g-"), ("s3", "r-")):
    plt.plot(z, np.degrees(table[f"r_{level}_rad"]), style, label=f"$r_{{S{level[1]}}}$")
plt.fill_between([c["z_min_m"], c["z_max_m"]], 0, np.degrees(c["radius_rad"]), alpha=0.3, color="r",
                 label="largest cylinder, proven: %.2f deg x %.4f m" % (np.degrees(c["radius_rad"]), c["height_m"]))
plt.xlabel("heave z (m)"); plt.ylabel("radius (deg)"); plt.legend(); plt.title("SWZ of the 3-RRS")
plt.savefig(sys.argv[2] if len(sys.argv) > 2 else "fig5.png", dpi=120)
print("largest cylinder, proven for every heave: %.6f deg, z %.6f-%.6f m"
      % (np.degrees(c["radius_rad"]), c["z_min_m"], c["z_max_m"]))

#!/usr/bin/python3
"""Fig. 5 of Patel et al. (2017) from Python: r_S1, r_S2, r_S3 over the heave and the largest-volume
cylinder. Usage: PYTHONPATH=build/python python3 examples/fig5.py [Z_STEP_M] [OUT.png]  (repository root)"""
import sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import swz

step = float(sys.argv[1]) if len(sys.argv) > 1 else 0.005
table = swz.run_swz(swz.load_robot("robots/3rrs_iztech.urdf"), 0.0, 1.475, step)
z, c = table["z_m"], table["largest_volume_cylinder"]
for level, style in (("s1", "b-"), ("s2", "g-"), ("s3", "r-")):
    plt.plot(z, np.degrees(table[f"r_{level}_rad"]), style, label=f"$r_{{S{level[1]}}}$")
plt.fill_between([c["z_min_m"], c["z_max_m"]], 0, np.degrees(c["radius_rad"]), alpha=0.3, color="r",
                 label="largest cylinder: %.2f deg x %.3f m" % (np.degrees(c["radius_rad"]), c["height_m"]))
plt.xlabel("heave z (m)"); plt.ylabel("radius (deg)"); plt.legend(); plt.title("SWZ of the 3-RRS")
plt.savefig(sys.argv[2] if len(sys.argv) > 2 else "fig5.png", dpi=120)

"""The Python bindings against the command line and against themselves (ctest python_bindings).

Run: PYTHONPATH=build/python SWZ_CLI=build/src/swz python3 -m pytest -q python/tests   (repository root)
"""
import csv
import math
import os
import subprocess
import sys
import tempfile

import numpy as np
import pytest

import swz

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ROBOT = os.path.join(ROOT, "robots", "3rrs_iztech.urdf")
CLI = os.environ.get("SWZ_CLI", os.path.join(ROOT, "build", "src", "swz"))


@pytest.fixture(scope="module")
def robot():
    return swz.load_robot(ROBOT)


def test_the_robot_has_the_papers_dimensions(robot):
    assert (robot.platform_radius_m, robot.base_radius_m) == pytest.approx((0.550, 0.550), abs=1e-12)
    assert (robot.active_length_m, robot.passive_length_m) == pytest.approx((0.700, 0.775), abs=1e-12)
    assert robot.srdf_path.endswith("3rrs_iztech.srdf")


@pytest.mark.parametrize("mode,z", [("out", 0.9), ("out,in,out", 0.9718), ("in", 1.1)])
def test_search_slice_is_the_row_of_swz_run(robot, mode, z):
    # One slice through Python and through `swz run`: the same certified radii, limits and witnesses.
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([CLI, "run", ROBOT, "--branch", mode, "--z-min", str(z), "--z-max", str(z),
                        "--out", out], check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(out, "slices.csv")) as f:
            row = next(csv.DictReader(f))
    got = swz.search_slice(robot, z, mode=mode)
    assert got["centre_reachable"]
    deg = lambda x: f"{math.degrees(x):.6f}"  # as the table writes degrees
    for level in ("s1", "s2", "s3"):
        r = got[level]
        assert deg(r["radius_rad"]) == row[f"r_{level}_deg"]
        assert deg(r["upper_rad"]) == row[f"r_{level}_upper_deg"]
        assert deg(r["witness"][0]) == row[f"{level}_alpha_deg"]
        assert deg(r["witness"][1]) == row[f"{level}_beta_deg"]
        assert r["limit"] == row[f"{level}_limit"]
        assert r["upper_rad"] - r["radius_rad"] <= math.radians(0.01) + 1e-12  # the default bracket
    assert got["s3"]["radius_rad"] <= got["s2"]["radius_rad"] <= got["s1"]["radius_rad"]


def test_solve_pose_agrees_with_the_pose_report_and_the_vectorised_singularities(robot):
    rng = np.random.default_rng(3)
    poses = np.column_stack([rng.uniform(-0.4, 0.4, 40), rng.uniform(-0.4, 0.4, 40), rng.uniform(0.3, 1.4, 40)])
    s = swz.singularities(robot, poses)
    assert s.shape == (40, 2)
    reachable = 0
    for k, (a, b, z) in enumerate(poses):
        p = swz.solve_pose(robot, a, b, z)
        if not p["reachable"]:
            assert np.isnan(s[k]).all()
            continue
        reachable += 1
        R = p["R_BP"]
        assert np.allclose(R.T @ R, np.eye(3), atol=1e-12) and np.linalg.det(R) == pytest.approx(1, abs=1e-12)
        assert (p["S1_m6"], p["S2_m6"]) == pytest.approx(tuple(s[k]), rel=1e-12, abs=1e-15)
        report = swz.pose_report(robot, a, b, z)
        assert report["S1_m6"] == pytest.approx(p["S1_m6"], rel=1e-12, abs=1e-15)
        assert report["S2_m6"] == pytest.approx(p["S2_m6"], rel=1e-12, abs=1e-15)
        q = {j["name"]: j["position_rad"] for j in report["urdf_joint_positions"]["revolute"]}
        assert [q[f"leg{i}_active_joint"] for i in (1, 2, 3)] == pytest.approx(list(p["q_active_rad"]), abs=1e-12)
        assert [q[f"leg{i}_passive_joint"] for i in (1, 2, 3)] == pytest.approx(list(p["q_passive_rad"]), abs=1e-12)
    assert reachable > 20


def test_bad_input_is_a_value_error_with_the_message(robot):
    with pytest.raises(ValueError, match=r"nowhere\.urdf: cannot read file"):
        swz.load_robot(os.path.join(ROOT, "nowhere.urdf"))
    with pytest.raises(ValueError, match="mode"):
        swz.solve_pose(robot, 0, 0, 0.9, mode="sideways")
    with pytest.raises(ValueError, match="N x 3"):
        swz.singularities(robot, np.zeros((4, 2)))
    with pytest.raises(ValueError, match="tolerance_rad"):
        swz.search_slice(robot, 0.9, tolerance_rad=0)
    assert issubclass(swz.InputError, ValueError)


def test_run_swz_is_swz_runs_table_and_fig5_draws_it(robot, tmp_path):
    out = tmp_path / "run"
    subprocess.run([CLI, "run", ROBOT, "--z-min", "0.5", "--z-max", "1.0", "--z-step", "0.1", "--out", str(out)],
                   check=True, stdout=subprocess.DEVNULL)
    with open(out / "slices.csv") as f:
        rows = list(csv.DictReader(f))
    table = swz.run_swz(robot, 0.5, 1.0, 0.1)
    assert len(table["z_m"]) == len(rows) == 6
    deg = lambda x: f"{math.degrees(x):.6f}"
    for k, row in enumerate(rows):
        assert f"{table['z_m'][k]:.6f}" == row["z_m"]
        for level in ("s1", "s2", "s3"):
            assert deg(table[f"r_{level}_rad"][k]) == row[f"r_{level}_deg"]
            assert table[f"{level}_limit"][k] == row[f"{level}_limit"]
    c = table["largest_volume_cylinder"]
    inside = [r for z, r in zip(table["z_m"], table["r_s3_rad"]) if c["z_min_m"] - 1e-12 <= z <= c["z_max_m"] + 1e-12]
    assert c["radius_rad"] == min(inside)  # its radius is the smallest slice radius it spans
    full = math.pi * min(table["r_s3_rad"]) ** 2 * (table["z_m"][-1] - table["z_m"][0])
    assert c["volume_rad2_m"] >= full - 1e-15  # at least the cylinder over all slices
    assert swz.largest_volume_cylinder(list(table["z_m"]), list(table["r_s3_rad"])) == c
    # examples/fig5.py, coarse: it runs and writes the figure.
    png = tmp_path / "fig5.png"
    subprocess.run([sys.executable, os.path.join(ROOT, "examples", "fig5.py"), "0.05", str(png)], check=True,
                   cwd=ROOT, env={**os.environ, "MPLBACKEND": "Agg"})
    assert png.stat().st_size > 10000

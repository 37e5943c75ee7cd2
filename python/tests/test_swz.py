# SPDX-License-Identifier: BSD-3-Clause
"""The Python bindings against the command line and against themselves (ctest python_bindings).

Run: PYTHONPATH=build/python SWZ_CLI=build/src/swz python3 -m pytest -q python/tests   (repository root)
"""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile
import warnings
from pathlib import Path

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


@pytest.mark.parametrize("branch,z", [("out", 0.9), ("out,in,out", 0.9718), ("in", 1.1)])


def test_search_slice_is_the_row_of_swz_run(robot, branch, z):
    # One slice through Python and through `swz run`: the same certified radii, limits and witnesses.
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([CLI, "run", ROBOT, "--branch", branch, "--z-min", str(z), "--z-max", str(z),
                        "--out", out], check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(out, "slices.csv")) as f:
            row = next(csv.DictReader(f))
    got = swz.search_slice(robot, z, branch=branch)
    assert got["centre_reachable"]
    deg = lambda x: f"{math.degrees(x):.6f}"  # as the table writes degrees
    for level in ("s1", "s2", "s3"):
        r = got[level]
        assert deg(r["radius_rad"]) == row[f"r_{level}_deg"]
        assert deg(r["upper_rad"]) == row[f"r_{level}_upper_deg"]
        assert deg(r["witness"][0]) == row[f"{level}_alpha_deg"]
        assert deg(r["witness"][1]) == row[f"{level}_beta_deg"]
        assert r["limit"] == row[f"{level}_limit"]
        assert (r["leg"] or "") == row[f"{level}_leg"] and r["element"] == row[f"{level}_element"]  # "leg1"
        assert r["upper_rad"] - r["radius_rad"] <= math.radians(0.01) + 1e-12  # the default bracket
    assert got["s3"]["radius_rad"] <= got["s2"]["radius_rad"] <= got["s1"]["radius_rad"]


def test_margins_are_keyword_arguments_as_swz_runs_flags(robot):
    # --clearance 5mm --joint-margin 2deg through Python and through `swz run`: the same row; the margins
    # bind (joint_margin on this slice) and never enlarge the zone; bad margins are ValueErrors naming them.
    z = 0.9
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([CLI, "run", ROBOT, "--z-min", str(z), "--z-max", str(z), "--clearance", "5mm",
                        "--joint-margin", "2deg", "--out", out], check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(out, "slices.csv")) as f:
            row = next(csv.DictReader(f))
        with open(os.path.join(out, "summary.json")) as f:
            margins = json.load(f)["margins"]
    assert margins == pytest.approx({"clearance_m": 0.005, "joint_margin_deg": 2.0, "singularity_margin": 0.0,
                                    "pose_margin_deg": 0.0, "pose_margin_m": 0.0})
    got = swz.search_slice(robot, z, clearance_m=0.005, joint_margin_rad=math.radians(2))
    bare = swz.search_slice(robot, z)
    assert f"{math.degrees(got['s3']['radius_rad']):.6f}" == row["r_s3_deg"]
    assert got["s3"]["limit"] == row["s3_limit"] == "joint_margin"
    assert got["s3"]["radius_rad"] < bare["s3"]["radius_rad"]
    report = swz.pose_report(robot, 0, 0, z, clearance_m=0.005, joint_margin_rad=math.radians(2))
    m = report["verdict"]["margins"]
    assert m["clearance_threshold_m"] == 0.005 and m["joint_threshold_deg"] == pytest.approx(2.0)
    assert m["smallest_clearance_lower_bound_m"] > 0.005 and m["joint_margins_held"]
    for bad in (dict(clearance_m=-1e-3), dict(clearance_m=math.nan), dict(joint_margin_rad=2.0)):
        with pytest.raises(ValueError, match=next(iter(bad))):
            swz.search_slice(robot, z, **bad)
    with pytest.raises(ValueError, match="joint_margin_rad"):
        swz.search_slice(robot, z, joint_limits=False, joint_margin_rad=0.01)


def test_singularity_margin_is_a_keyword_argument_as_swz_runs_flag(robot):
    # --singularity-margin 0.2 through Python and through `swz run`: the same row, the margin binds
    # (singularity_margin at S2 on this slice) and never enlarges the zone; the pose report gives each
    # measure against the threshold; bad values are ValueErrors naming the argument.
    z = 0.7
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([CLI, "run", ROBOT, "--z-min", str(z), "--z-max", str(z), "--singularity-margin", "0.2",
                        "--out", out], check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(out, "slices.csv")) as f:
            row = next(csv.DictReader(f))
        with open(os.path.join(out, "summary.json")) as f:
            margins = json.load(f)["margins"]
    assert margins["singularity_margin"] == 0.2 and margins["singularity_reference"]["sigma_min_m2"] > 0
    got = swz.search_slice(robot, z, singularity_margin=0.2)
    bare = swz.search_slice(robot, z)
    for level in ("s1", "s2", "s3"):
        assert f"{math.degrees(got[level]['radius_rad']):.6f}" == row[f"r_{level}_deg"]
        assert got[level]["radius_rad"] <= bare[level]["radius_rad"]
    assert got["s2"]["limit"] == row["s2_limit"] == "singularity_margin"
    m = swz.pose_report(robot, 0, 0, z, singularity_margin=0.2)["verdict"]["margins"]
    assert m["singularity_threshold"] == 0.2 and m["s1_singularity_margin_held"] and m["s2_singularity_margin_held"]
    assert m["s1_knee_sine"] > 0.2 and m["s2_sigma_ratio"] >= m["s2_sigma_ratio_lower_bound"] > 0.2
    for bad in (-0.1, 1.0, math.nan):
        with pytest.raises(ValueError, match="singularity_margin"):
            swz.search_slice(robot, z, singularity_margin=bad)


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
        assert (p["s1_det_m6"], p["s2_det_m6"]) == pytest.approx(tuple(s[k]), rel=1e-12, abs=1e-15)
        report = swz.pose_report(robot, a, b, z)
        assert report["s1_det_m6"] == pytest.approx(p["s1_det_m6"], rel=1e-12, abs=1e-15)
        assert report["s2_det_m6"] == pytest.approx(p["s2_det_m6"], rel=1e-12, abs=1e-15)
        q = {j["name"]: j["position_rad"] for j in report["urdf_joint_positions"]["revolute"]}
        assert [q[f"leg{i}_active_joint"] for i in (1, 2, 3)] == pytest.approx(list(p["q_active_rad"]), abs=1e-12)
        assert [q[f"leg{i}_passive_joint"] for i in (1, 2, 3)] == pytest.approx(list(p["q_passive_rad"]), abs=1e-12)
    assert reachable > 20


def test_bad_input_is_a_value_error_with_the_message(robot):
    with pytest.raises(ValueError, match=r"nowhere\.urdf: cannot read file"):
        swz.load_robot(os.path.join(ROOT, "nowhere.urdf"))
    with pytest.raises(ValueError, match="branch"):
        swz.solve_pose(robot, 0, 0, 0.9, branch="sideways")
    with pytest.raises(ValueError, match="N x 3"):
        swz.singularities(robot, np.zeros((4, 2)))
    with pytest.raises(ValueError, match="tolerance_rad"):
        swz.search_slice(robot, 0.9, tolerance_rad=0)
    assert issubclass(swz.InputError, ValueError)


@pytest.mark.parametrize("z", [math.nan, math.inf, -math.inf, 300.0, -1.5])


def test_heaves_that_are_not_finite_or_beyond_reach_are_value_errors(robot, z):
    # l + r = 1.475 m: no pose is reachable beyond it (a range in millimetres, say); NaN is refused too.
    with pytest.raises(ValueError, match=r"^z_m: "):
        swz.search_slice(robot, z)
    with pytest.raises(ValueError, match=r"^z_m: "):
        swz.slice_boundary(robot, z)
    with pytest.raises(ValueError, match=r"^z_min_m: "):
        swz.run_swz(robot, z, 1.2)
    with pytest.raises(ValueError, match=r"^z_max_m: "):
        swz.run_swz(robot, 0.9, z)
    if not math.isfinite(z):
        with pytest.raises(ValueError, match=r"^z_m: must be finite"):
            swz.solve_pose(robot, 0, 0, z)
        with pytest.raises(ValueError, match=r"^alpha_rad: must be finite"):
            swz.pose_report(robot, z, 0, 0.9)
        with pytest.raises(ValueError, match=r"^z_min_m: must be finite"):
            swz.evaluate_design(robot, {}, z_min_m=z)


def test_beyond_reach_names_l_plus_r(robot):
    with pytest.raises(ValueError, match=r"^z_max_m: 1200 m is beyond the robot's reach \(l \+ r = 1\.475 m"):
        swz.run_swz(robot, 0.3, 1200)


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
        assert int(table["s2_centre_sign"][k]) == int(row["s2_centre_sign"])
        for level in ("s1", "s2", "s3"):
            assert deg(table[f"r_{level}_rad"][k]) == row[f"r_{level}_deg"]
            assert deg(table[f"r_{level}_upper_rad"][k]) == row[f"r_{level}_upper_deg"]
            # The witness, what fails there, which leg and which element: slices.csv's columns (issue 36).
            assert f"{math.degrees(table[f'{level}_direction_rad'][k]):.4f}" == row[f"{level}_direction_deg"]
            assert deg(table[f"{level}_alpha_rad"][k]) == row[f"{level}_alpha_deg"]
            assert deg(table[f"{level}_beta_rad"][k]) == row[f"{level}_beta_deg"]
            assert table[f"{level}_limit"][k] == row[f"{level}_limit"]
            assert (table[f"{level}_leg"][k] or "") == row[f"{level}_leg"]
            assert table[f"{level}_element"][k] == row[f"{level}_element"]
    assert any(row["s3_leg"] or row["s3_element"] for row in rows)  # the columns are exercised
    c = table["largest_volume_cylinder"]
    inside = [r for z, r in zip(table["z_m"], table["r_s3_rad"]) if c["z_min_m"] - 1e-12 <= z <= c["z_max_m"] + 1e-12]
    assert c["radius_rad"] == min(inside)  # its radius is the smallest slice radius it spans
    full = math.pi * min(table["r_s3_rad"]) ** 2 * (table["z_m"][-1] - table["z_m"][0])
    assert c["volume_rad2_m"] >= full - 1e-15  # at least the cylinder over all slices
    assert swz.largest_volume_cylinder(list(table["z_m"]), list(table["r_s3_rad"])) == c
    # examples/fig5.py, coarse: it runs and writes the figure.
    png = tmp_path / "fig5.png"
    drawn = subprocess.run([sys.executable, os.path.join(ROOT, "examples", "fig5.py"), "0.05", str(png)],
                           check=True, cwd=ROOT, env={**os.environ, "MPLBACKEND": "Agg"}, capture_output=True,
                           text=True).stdout
    assert png.stat().st_size > 10000
    # It draws the cylinder proven for every heave (as summary.json's), not the slices' one (issue 36).
    proven = swz.run_swz(robot, 0.0, 1.475, 0.05)["cylinders"]["largest_volume"]
    assert drawn.strip() == "largest cylinder, proven for every heave: %.6f deg, z %.6f-%.6f m" % (
        math.degrees(proven["radius_rad"]), proven["z_min_m"], proven["z_max_m"]), drawn


def test_run_swz_proves_the_cylinders_as_swz_run_does(robot, tmp_path):
    # The same range and options through Python and `swz run`: the same proven cylinders (radius proven for
    # every heave of the range, at most the slices' radius).
    out = tmp_path / "run"
    subprocess.run([CLI, "run", ROBOT, "--z-min", "0.8", "--z-max", "1.0", "--z-step", "0.02",
                    "--cylinder-height", "0.1", "--out", str(out)], check=True, stdout=subprocess.DEVNULL)
    with open(out / "summary.json") as f:
        cli = json.load(f)["cylinders"]
    table = swz.run_swz(robot, 0.8, 1.0, 0.02, cylinder_height_m=0.1)
    got = table["cylinders"]
    for key in ("largest_volume", "for_height"):
        c, ref = got[key], cli[key]
        assert c["proven_for_every_z"] and ref["proven_for_every_z"]
        assert math.degrees(c["radius_rad"]) == pytest.approx(ref["radius_deg"], abs=1e-9)
        assert math.degrees(c["slice_radius_rad"]) == pytest.approx(ref["slice_radius_deg"], abs=1e-9)
        assert (c["z_min_m"], c["z_max_m"]) == pytest.approx((ref["z_min_m"], ref["z_max_m"]), abs=1e-12)
        assert c["heave_intervals_proven"] == ref["heave_intervals_proven"] > 0
        assert c["radius_rad"] <= c["slice_radius_rad"]
    assert got["for_height"]["height_m"] >= 0.1 - 1e-12
    assert swz.run_swz(robot, 0.8, 0.84, 0.02, prove_cylinders=False).get("cylinders") is None
    with pytest.raises(ValueError, match="cylinder_height_m"):
        swz.run_swz(robot, 0.8, 0.84, 0.02, cylinder_height_m=-1)


def test_check_path_is_swz_paths_verdict(robot, tmp_path):
    # A chain of three segments: inside the SWZ, out through the ball cones, and back. Python and
    # `swz path` give the same proof, dense check and table verdict per segment.
    out = tmp_path / "run"
    subprocess.run([CLI, "run", ROBOT, "--z-min", "0.85", "--z-max", "0.95", "--z-step", "0.01",
                    "--out", str(out)], check=True, stdout=subprocess.DEVNULL)
    poses_deg = [(0.0, 0.0, 0.88), (6.0, -4.0, 0.92), (40.0, 0.0, 0.90), (0.0, 3.0, 0.87)]
    csv_path = tmp_path / "poses.csv"
    csv_path.write_text("alpha_deg,beta_deg,z_m\n" + "".join(f"{a},{b},{z}\n" for a, b, z in poses_deg))
    run = subprocess.run([CLI, "path", ROBOT, "--poses", str(csv_path), "--results", str(out)],
                         capture_output=True, text=True)
    assert run.returncode == 4, run.stderr  # an unsafe verdict's exit code
    cli = json.loads(run.stdout)["segments"]
    table = swz.run_swz(robot, 0.85, 0.95, 0.01, prove_cylinders=False)
    poses = np.array([(math.radians(a), math.radians(b), z) for a, b, z in poses_deg])
    got = swz.check_path(robot, poses, table=table)
    assert len(got) == len(cli) == 3
    for g, c in zip(got, cli):
        assert g["proof"] == c["proof"]
        assert g["verified_safe"] == c["verified_safe"] and g["poses_checked"] == c["poses_checked"]
        assert g["inside_swz_table"] == c["inside_swz_table"]
        if g["proof"] == "unsafe":
            assert math.degrees(g["proof_failure"][0]) == pytest.approx(c["proof_failure"]["alpha_deg"], abs=1e-9)
        if not g["verified_safe"]:
            assert g["failure"] == c["failure"]
            assert math.degrees(g["first_failure"][0]) == pytest.approx(c["first_failure"]["alpha_deg"], abs=1e-9)
    assert [g["proof"] for g in got] == ["proven_safe", "unsafe", "unsafe"]
    assert [g["inside_swz_table"] for g in got] == [True, False, False]
    assert got[1]["failure"] == "joint_limit" and got[1]["failure_element"].startswith("platform_socket")  # a ball cone
    assert swz.check_path(robot, poses[:2])[0]["inside_swz_table"] is None  # no table given
    with pytest.raises(ValueError, match="N >= 2"):
        swz.check_path(robot, poses[:1])
    with pytest.raises(ValueError, match="not finite"):
        swz.check_path(robot, np.array([[0, 0, 0.9], [np.nan, 0, 0.9]]))


def test_evaluate_design_is_the_sweeps_row(robot, tmp_path):
    # A small sweep through `swz sweep`, and each of its designs through evaluate_design: the same curves
    # and figures (curves.csv and designs.csv write degrees to 6 digits).
    spec = tmp_path / "spec.json"
    spec.write_text(json.dumps({
        "robot": ROBOT, "parameters": {"a_m": {"range": [0.5, 0.6], "count": 2}, "l_m": {"value": 0.65}},
        "resolution": {"z_min_m": 0.3, "z_step_m": 0.05, "angle_step_deg": 2}, "cylinder_height_m": 0.2}))
    subprocess.run([CLI, "sweep", str(spec), "--out", str(tmp_path / "sweep")], check=True,
                   stdout=subprocess.DEVNULL)
    with open(tmp_path / "sweep" / "designs.csv") as f:
        designs = list(csv.DictReader(f))
    with open(tmp_path / "sweep" / "curves.csv") as f:
        curves = list(csv.DictReader(f))
    assert len(designs) == 2
    deg = lambda x: f"{math.degrees(x):.6f}"
    for d in designs:
        got = swz.evaluate_design(robot, {"a_m": float(d["a_m"]), "l_m": float(d["l_m"])}, z_min_m=0.3,
                                  z_step_m=0.05, angle_step_rad=math.radians(2), cylinder_height_m=0.2)
        assert got["valid"] and got["reason"] == ""
        rows = [c for c in curves if c["design_id"] == d["design_id"]]
        assert len(rows) == len(got["z_m"]) > 5
        for k, row in enumerate(rows):
            assert f"{got['z_m'][k]:.6f}" == row["z_m"]
            for level in ("s1", "s2", "s3"):
                assert deg(got[f"r_{level}_rad"][k]) == row[f"r_{level}_deg"]
            assert got["s3_limit"][k] == row["s3_limit"]
        assert got["swz_volume_rad2_m"] * (180 / math.pi) ** 2 == pytest.approx(float(d["swz_volume_deg2_m"]), abs=1e-4)
        assert deg(got["max_r_s3_rad"]) == d["max_r_s3_deg"]
    bad = swz.evaluate_design(robot, {"l_m": -1.0}, z_step_m=0.1)
    assert not bad["valid"] and "l" in bad["reason"]
    with pytest.raises(ValueError, match="unknown design parameter 'height'"):
        swz.evaluate_design(robot, {"height": 1.0})


def test_runs_release_the_gil_so_threads_give_the_serial_answers(robot):
    import threading
    import time
    # While run_swz computes on another thread, this one keeps running Python: the GIL is released.
    # Held, this loop would stall for the whole C++ call; released, it waits at most a few switch
    # intervals (5 ms) at a time.
    call = {}

    def run():
        start = time.perf_counter()
        swz.run_swz(robot, 0.5, 1.0, 0.005, threads=1, prove_cylinders=False)
        call["s"] = time.perf_counter() - start

    worker = threading.Thread(target=run)
    longest_stall, last = 0.0, time.perf_counter()  # from before the start: start() may be the stall
    worker.start()
    while worker.is_alive():
        now = time.perf_counter()
        longest_stall, last = max(longest_stall, now - last), now
    worker.join()
    assert call["s"] > 0.05  # long enough to tell
    assert longest_stall < call["s"] / 2, (longest_stall, call["s"])
    # Four slices searched on four Python threads at once and one after the other: the same rows.
    heights = [0.6, 0.75, 0.9, 1.05]
    serial = [swz.search_slice(robot, z, angle_step_rad=math.radians(0.5)) for z in heights]
    parallel = [None] * len(heights)

    def work(k):
        parallel[k] = swz.search_slice(robot, heights[k], angle_step_rad=math.radians(0.5))

    threads = [threading.Thread(target=work, args=(k,)) for k in range(len(heights))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for a, b in zip(serial, parallel):
        for level in ("s1", "s2", "s3"):
            assert (a[level]["radius_rad"], a[level]["upper_rad"], a[level]["limit"]) == \
                   (b[level]["radius_rad"], b[level]["upper_rad"], b[level]["limit"])


def test_convex_solids_are_swz_boundarys(robot, tmp_path):
    # The proven convex solids through Python and through `swz boundary`: the same kinds, ranges, shapes,
    # proven scales and volumes; the prism holds more than the centred cylinder.
    out = tmp_path / "solids"
    subprocess.run([CLI, "boundary", ROBOT, "--z-min", "0.7", "--z-max", "1.0", "--z-step", "0.1",
                    "--directions", "72", "--out", str(out)], check=True, stdout=subprocess.DEVNULL)
    with open(out / "boundary_summary.json") as f:
        summary = json.load(f)
    got = swz.convex_solids(robot, [0.7, 0.8, 0.9, 1.0], directions=72, threads=2)
    assert [s["kind"] for s in got["solids"]] == [s["kind"] for s in summary["solids"]]
    close = lambda x: pytest.approx(x, rel=1e-12, abs=1e-12)
    for mine, cli in zip(got["solids"], summary["solids"]):
        assert (mine["z_min_m"], mine["z_max_m"]) == (cli["z_min_m"], cli["z_max_m"])
        assert mine["proven_scale"] == cli["proven_scale"]
        assert math.degrees(math.degrees(mine["volume_rad2_m"])) == close(cli["volume_deg2_m"])
        if "radius_rad" in mine:
            assert math.degrees(mine["radius_rad"]) == close(cli["radius_deg"])
        if "vertex_radius_rad" in mine:
            assert np.degrees(mine["vertex_radius_rad"]) == pytest.approx(cli["vertex_radius_deg"], rel=1e-12)
    prism = got["solids"][-1]
    assert prism["kind"] == "convex_prism" and prism["volume_over_centred_cylinder"] > 1.05
    # (the CLI's heaves are 0.7 + k 0.1, a rounding away from these literals)
    assert math.degrees(math.degrees(got["swz_volume_rad2_m"])) == pytest.approx(
        summary["region"]["mesh_volume_deg2_m"], rel=1e-9)
    with pytest.raises(ValueError, match="increase"):
        swz.convex_solids(robot, [0.9, 0.8])


def test_slice_boundary_is_swz_boundarys_rows(robot, tmp_path):
    # One slice through Python and through `swz boundary`: the same vertices, witnesses, limits and shapes.
    out = tmp_path / "boundary"
    subprocess.run([CLI, "boundary", ROBOT, "--z-min", "0.9", "--z-max", "0.9", "--directions", "72",
                    "--out", str(out)], check=True, stdout=subprocess.DEVNULL)
    with open(out / "boundary.csv") as f:
        rows = list(csv.DictReader(f))
    with open(out / "boundary_slices.csv") as f:
        per_slice = next(csv.DictReader(f))
    got = swz.slice_boundary(robot, 0.9, directions=72)
    assert got["centre_reachable"] and len(rows) == len(got["direction_rad"]) == 72
    deg = lambda x: f"{math.degrees(x):.6f}"
    for k, row in enumerate(rows):
        for level in ("s1", "s2", "s3"):
            assert deg(got[f"r_{level}_rad"][k]) == row[f"r_{level}_deg"]
            # The witness in full (%.17g), so that the printed pose is the failing one.
            assert math.degrees(got[f"r_{level}_upper_rad"][k]) == float(row[f"r_{level}_upper_deg"])
            assert got[f"{level}_limit"][k] == row[f"{level}_limit"]
        assert deg(got["s3_convex_rad"][k]) == row["r_s3_convex_deg"]
    # Each printed witness (r_upper along the direction) fails at its level as printed: rounded to 6
    # decimals, the S2 witnesses at 175 and 185 deg held (S2 -1.3e-8 m^6, of the centre's sign; issue 38).
    for row in rows:
        w = math.radians(float(row["direction_deg"]))
        for level in ("s1", "s2", "s3"):
            t = math.radians(float(row[f"r_{level}_upper_deg"]))
            report = swz.pose_report(robot, t * math.cos(w), t * math.sin(w), 0.9)
            verdict = report["verdict"]
            holds = report["reachable"] and (
                level == "s1" or (report["s2_det_m6"] * verdict["s2_centre_m6"] > 0 and
                                  (level == "s2" or verdict["safe"])))
            assert not holds, (level, row["direction_deg"], row[f"r_{level}_upper_deg"])
    assert deg(got["s3_disk_rad"]) == per_slice["s3_disk_deg"]
    assert deg(got["s3_ellipse"]["a_rad"]) == per_slice["s3_ellipse_a_deg"]
    assert deg(got["s3_disk_anywhere"][2]) == per_slice["s3_offcentre_radius_deg"]
    assert got["s3_convex_area_rad2"] <= got["s3_area_rad2"] + 1e-12
    assert np.all(got["r_s3_rad"] <= got["r_s2_rad"]) and np.all(got["r_s2_rad"] <= got["r_s1_rad"])
    with pytest.raises(ValueError, match="directions"):
        swz.slice_boundary(robot, 0.9, directions=2)


def test_the_modules_names_are_the_command_lines(robot, tmp_path):
    # issue 36: branch (as --branch), not mode; mode still works, with a DeprecationWarning.
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        old = swz.search_slice(robot, 0.9, mode="in", angle_step_rad=math.radians(0.5))
    assert any(issubclass(w.category, DeprecationWarning) and "branch" in str(w.message) for w in caught)
    new = swz.search_slice(robot, 0.9, branch="in", angle_step_rad=math.radians(0.5))
    assert old["s2"]["radius_rad"] == new["s2"]["radius_rad"]
    with pytest.warns(DeprecationWarning), pytest.raises(ValueError, match="branch/mode"):
        swz.search_slice(robot, 0.9, branch="in", mode="out")
    # Paths as pathlib.Path.
    by_path = swz.load_robot(Path(ROBOT), srdf=Path(ROBOT).with_suffix(".srdf"))
    assert by_path.srdf_path == robot.srdf_path
    # The sweep spec's degree keys, converted: the same design as the radian keys.
    deg = swz.evaluate_design(robot, {"ball_max_tilt_deg": 35.0, "active_upper_deg": 100.0}, z_min_m=0.8,
                              z_max_m=1.0, z_step_m=0.1)
    rad = swz.evaluate_design(robot, {"ball_max_tilt_rad": math.radians(35), "active_upper_rad": math.radians(100)},
                              z_min_m=0.8, z_max_m=1.0, z_step_m=0.1)
    assert deg["valid"] and list(deg["r_s3_rad"]) == list(rad["r_s3_rad"])
    with pytest.raises(ValueError, match="same parameter"):
        swz.evaluate_design(robot, {"ball_max_tilt_deg": 35.0, "ball_max_tilt_rad": 0.6})


def test_pose_report_puts_the_verdict_first_and_the_pairs_behind_an_option(robot):
    # swz pose's report: the verdict first, a boolean per level, the determinants under names that say so.
    report = swz.pose_report(robot, math.radians(40), 0.0, 0.9)
    assert list(report)[0] == "verdict"
    v = report["verdict"]
    assert not v["safe"] and not v["s3_safe"] and v["s1_safe"] and v["limit"], v
    assert v["s2_safe"] == (v["limit"] in ("joint_limit", "interference")), v
    assert v["leg"] in ("leg1", "leg2", "leg3", None)
    assert "S3" not in report and "S1_m6" not in report and report["s1_det_m6"] != 0
    assert "collision_pairs" not in report
    pairs = swz.pose_report(robot, 0.0, 0.0, 0.9, pairs=True)["collision_pairs"]
    assert len(pairs) > 10 and not any(p["collide"] for p in pairs)


def test_pose_margin_as_swz_run_pose_margin(robot):
    # pose_margin_rad / pose_margin_m through Python and --pose-margin through `swz run`: the same eroded
    # column and cylinder; the margin never enlarges a radius; bad margins are ValueErrors naming them.
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([CLI, "run", ROBOT, "--z-min", "0.8", "--z-max", "0.9", "--z-step", "0.01",
                        "--angle-step", "0.5", "--pose-margin", "0.5deg,10mm", "--out", out], check=True,
                       stdout=subprocess.DEVNULL)
        with open(os.path.join(out, "slices.csv")) as f:
            rows = list(csv.DictReader(f))
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
    got = swz.run_swz(robot, 0.8, 0.9, z_step_m=0.01, angle_step_rad=math.radians(0.5),
                      pose_margin_rad=math.radians(0.5), pose_margin_m=0.01)
    # The CSV's proven radii are rounded down to 1e-6 deg.
    assert [math.degrees(r) for r in got["r_s3_pose_margin_rad"]] == \
        pytest.approx([float(row["r_s3_pose_margin_deg"]) + 5e-7 for row in rows], abs=5e-7)
    assert all(got["r_s3_pose_margin_rad"] <= got["r_s3_rad"] - math.radians(0.5) + 1e-12)
    cyl = got["cylinders"]["largest_volume"]
    assert math.degrees(cyl["radius_rad"]) == pytest.approx(summary["cylinders"]["largest_volume"]["radius_deg"],
                                                            abs=1e-6)
    for kwargs, name in (({"pose_margin_rad": -0.1}, "pose_margin_rad"), ({"pose_margin_m": 1.0}, "pose_margin_m")):
        with pytest.raises(ValueError, match=name):
            swz.run_swz(robot, 0.8, 0.8, **kwargs)


def test_pose_margin_in_pose_report_check_path_and_convex_solids(robot, tmp_path):
    # pose_margin_rad / pose_margin_m in pose_report, check_path and convex_solids against --pose-margin in
    # `swz pose`, `swz path` and `swz boundary`: the same box verdicts, segment proofs and eroded solids.
    margin = dict(pose_margin_rad=math.radians(0.5), pose_margin_m=0.002)
    for alpha_deg, proven in ((10.0, True), (24.5, False)):
        run = subprocess.run([CLI, "pose", ROBOT, "--alpha", str(alpha_deg), "--z", "0.9", "--pose-margin",
                              "0.5deg,2mm"], capture_output=True, text=True)
        assert run.returncode == (0 if proven else 5), run.stderr
        cli = json.loads(run.stdout)["pose_margin"]
        got = swz.pose_report(robot, math.radians(alpha_deg), 0, 0.9, **margin)
        assert got["verdict"]["safe"]
        assert got["pose_margin"]["box_proven_safe"] == cli["box_proven_safe"] == proven
        assert got["pose_margin"]["proven_angle_deg"] == pytest.approx(cli["proven_angle_deg"], rel=1e-12)
        assert got["pose_margin"]["angle_deg"] == pytest.approx(0.5) and got["pose_margin"]["length_m"] == 0.002
        assert "pose_margin" not in swz.pose_report(robot, math.radians(alpha_deg), 0, 0.9)
    # A segment to within 0.4 deg of the bare edge (24.87 deg at z 0.9): proven, its margin not.
    out = tmp_path / "run"
    subprocess.run([CLI, "run", ROBOT, "--z-min", "0.85", "--z-max", "0.95", "--z-step", "0.01", "--angle-step",
                    "0.5", "--out", str(out)], check=True, stdout=subprocess.DEVNULL)
    poses = np.array([(math.radians(24.5), 0.0, 0.9), (0.0, 0.0, 0.9), (math.radians(8), 0.0, 0.91)])
    run = subprocess.run([CLI, "path", ROBOT, "--from", "24.5,0,0.9", "--to", "0,0,0.9", "--results", str(out),
                          "--pose-margin", "0.5deg,2mm"], capture_output=True, text=True)
    assert run.returncode == 5, run.stderr
    cli = json.loads(run.stdout)["segments"][0]
    got = swz.check_path(robot, poses, **margin)
    assert got[0]["proof"] == cli["proof"] == "unproven"
    assert [g["proof"] for g in swz.check_path(robot, poses)] == ["proven_safe", "proven_safe"]
    assert got[1]["proof"] == "proven_safe"  # well inside: its margin too
    # The solids eroded as swz boundary erodes them: shorter by the length at each end, narrower.
    out = tmp_path / "solids"
    subprocess.run([CLI, "boundary", ROBOT, "--z-min", "0.8", "--z-max", "0.9", "--z-step", "0.05", "--directions",
                    "16", "--angle-step", "0.5", "--pose-margin", "0.5deg,10mm", "--out", str(out)], check=True,
                   stdout=subprocess.DEVNULL)
    with open(out / "boundary_summary.json") as f:
        summary = json.load(f)
    assert summary["margins"]["pose_margin_applies_to"] == ["solids"]
    z = [0.8, 0.85, 0.9]
    kw = dict(directions=16, angle_step_rad=math.radians(0.5))
    bare = swz.convex_solids(robot, z, **kw)["solids"]
    got = swz.convex_solids(robot, z, pose_margin_rad=math.radians(0.5), pose_margin_m=0.01, **kw)["solids"]
    assert [s["kind"] for s in got] == [s["kind"] for s in summary["solids"]]
    for mine, cli in zip(got, summary["solids"]):
        assert mine["z_min_m"] == pytest.approx(cli["z_min_m"], abs=1e-12)
        assert mine["z_max_m"] == pytest.approx(cli["z_max_m"], abs=1e-12)
        assert math.degrees(math.degrees(mine["volume_rad2_m"])) == pytest.approx(cli["volume_deg2_m"], rel=1e-9)
    for mine, b in zip(got, bare):
        assert mine["kind"] == b["kind"] and mine["volume_rad2_m"] < b["volume_rad2_m"]
        assert mine["z_min_m"] == pytest.approx(b["z_min_m"] + 0.01) and mine["z_max_m"] == pytest.approx(b["z_max_m"] - 0.01)
        if "radius_rad" in mine:
            assert mine["radius_rad"] <= b["radius_rad"] - math.radians(0.5)
    for f, args in ((swz.pose_report, (robot, 0, 0, 0.9)), (swz.check_path, (robot, poses)),
                    (swz.convex_solids, (robot, z))):
        with pytest.raises(ValueError, match="pose_margin_rad"):
            f(*args, pose_margin_rad=-0.01)
        with pytest.raises(ValueError, match="pose_margin_m"):
            f(*args, pose_margin_m=0.5)


# swz.plan (issue 34): the pair across the region's notch at z = 0.5 m (tests/plan/path_planner_test.cpp).
PLAN_STOPS = [(math.radians(12.21), math.radians(16.74), 0.5), (math.radians(11.18), math.radians(-10.7), 0.5)]


def test_plan_is_a_proven_path_verified_densely_and_deterministic(robot):
    try:
        plan = swz.plan(robot, PLAN_STOPS)
    except ValueError as e:
        if "without OMPL" in str(e):
            pytest.skip("built without OMPL")
        raise
    assert plan["legs"][0]["method"] == "planned"
    w = np.asarray(plan["waypoints"])
    assert w.shape[0] >= 3 and w.shape[1] == 3
    assert np.array_equal(w[0], PLAN_STOPS[0]) and np.array_equal(w[-1], PLAN_STOPS[1])
    # swz path's proof and its dense check (0.01 deg, 0.1 mm apart) on every edge.
    for segment in swz.check_path(robot, w, angle_step_rad=math.radians(0.04), z_step_m=4e-4):
        assert segment["proof"] == "proven_safe" and segment["verified_safe"]
    again = swz.plan(robot, PLAN_STOPS)
    assert np.array_equal(np.asarray(again["waypoints"]), w)
    t = plan["trajectory"]
    assert t["joint_names"] == ["leg1_active_joint", "leg2_active_joint", "leg3_active_joint"]
    v = np.abs(np.asarray(t["velocity_rad_s"]))
    assert (v <= np.asarray(t["max_velocity_rad_s"])).all()
    assert (np.abs(np.asarray(t["acceleration_rad_s2"])) <= 5.0).all()


def test_plan_errors_name_the_stop_or_the_budget(robot):
    if not hasattr(swz, "plan"):
        pytest.skip("no plan")
    try:
        with pytest.raises(ValueError, match=r"stops: row 1: .*s2_sign_change"):
            swz.plan(robot, [(0, 0, 0.8), (math.radians(25), 0, 0.7)])
        with pytest.raises(RuntimeError, match="no proven path found"):
            swz.plan(robot, PLAN_STOPS, time_budget_s=1e-7)
    except ValueError as e:
        if "without OMPL" in str(e):
            pytest.skip("built without OMPL")
        raise


def tiny_optimize_spec(tmp_path, population=8, generations=1):
    """robots/optimize_example.json at 10 cm, 4 deg, with a budget of `generations` after the first."""
    spec = json.load(open(os.path.join(ROOT, "robots", "optimize_example.json")))
    for key in ("robot", "srdf"):
        spec[key] = os.path.join(ROOT, "robots", spec[key])
    spec.update({"resolution": {"z_min_m": 0.2, "z_step_m": 0.1, "angle_step_deg": 4.0}, "population": population,
                 "generations": generations})
    spec.pop("evaluations", None)
    path = tmp_path / "spec.json"
    path.write_text(json.dumps(spec))
    return spec, path


def test_optimize_returns_the_study_tables(tmp_path):
    """swz.optimize runs the study in this process and gives its tables as NumPy arrays, the same as the
    CSV files."""
    spec, path = tiny_optimize_spec(tmp_path)
    out = tmp_path / "study"
    try:
        study = swz.optimize(path, out, threads=2)
    except ValueError as e:
        if "built without pagmo2" in str(e):
            pytest.skip("swz built without pagmo2")
        raise
    ev, front, conv = study["evaluations"], study["pareto"], study["convergence"]
    assert np.array_equal(ev["evaluation_id"], np.arange(16))
    rows = list(csv.DictReader(open(out / "evaluations.csv")))
    assert [float(r["objective_cylinder_volume_deg2_m"]) for r in rows] == list(ev["objective_cylinder_volume_deg2_m"])
    assert list(ev["status"]) == [r["status"] for r in rows]
    best = study["summary"]["best_design"]
    vol = ev["objective_cylinder_volume_deg2_m"]
    assert best["evaluation_id"] == int(ev["evaluation_id"][np.nanargmax(np.where(ev["feasible"] == 1, vol, np.nan))])
    assert front["evaluation_id"][0] == best["evaluation_id"]
    assert list(conv["generation"]) == [0.0, 1.0] and conv["best_cylinder_volume_deg2_m"][-1] == vol.max()
    # Again: resumed from the journal, nothing computed, the same tables.
    again = swz.optimize(path, out)
    assert again["summary"]["timings"]["this_run_evaluations"] == 0
    assert np.array_equal(again["evaluations"]["objective_cylinder_volume_deg2_m"], vol)
    spec["objectives"] = [{"name": "beauty", "goal": "maximize"}]
    path.write_text(json.dumps(spec))
    with pytest.raises(ValueError, match="objectives\\[0\\].name"):
        swz.optimize(path, tmp_path / "bad")
    # The CLI's one-line message, word for word (swz: error: MESSAGE).
    done = subprocess.run([CLI, "optimize", str(path), "--out", str(tmp_path / "bad_cli")], capture_output=True,
                          text=True)
    with pytest.raises(swz.InputError) as raised:
        swz.optimize(path, tmp_path / "bad")
    assert done.returncode == 2 and done.stderr.strip() == "swz: error: " + str(raised.value)


def study_files(folder):
    """A study folder's files, timings left out: the tables byte for byte, summary.json without
    "timings", the journal's records (written in the order designs finish) as a set without their
    wall_time_s and check."""
    def strip(j):
        if isinstance(j, dict):
            return {k: strip(v) for k, v in j.items() if k not in ("check", "wall_time_s")}
        return [strip(v) for v in j] if isinstance(j, list) else j
    files = {}
    for name in sorted(os.listdir(folder)):
        if os.path.isdir(os.path.join(folder, name)):
            continue
        data = open(os.path.join(folder, name), "rb").read()
        if name == "summary.json":
            summary = json.loads(data)
            summary.pop("timings")
            data = summary
        elif name == "journal.jsonl":
            lines = data.decode().splitlines()
            data = (lines[0], sorted(json.dumps(strip(json.loads(l)), sort_keys=True) for l in lines[1:]))
        files[name] = data
    return files


def run_module_alone(tmp_path, code, *args):
    """Runs `import sys, swz; CODE` with the module copied alone into a folder, PATH empty and SWZ_CLI
    unset (no swz executable reachable), args as sys.argv[1:]: (the folder, the finished process)."""
    import shutil
    alone = tmp_path / "module"
    alone.mkdir()
    shutil.copy(swz.__file__, alone)
    env = {k: v for k, v in os.environ.items() if k not in ("SWZ_CLI", "PYTHONPATH")}
    env.update({"PATH": "", "PYTHONPATH": str(alone)})
    ran = subprocess.run([sys.executable, "-c", "import sys, swz; " + code] + [str(a) for a in args], env=env,
                         capture_output=True, text=True, cwd=tmp_path)
    return alone, ran


def test_optimize_runs_in_process_with_the_files_of_swz_optimize(tmp_path):
    """swz.optimize needs no swz executable (issue 31: Python calls the library, not the CLI): the module,
    copied alone into a folder, with PATH empty and SWZ_CLI unset, writes the files `swz optimize` writes
    for the same spec and threads (byte for byte but for the timings)."""
    _, path = tiny_optimize_spec(tmp_path, population=6, generations=1)
    cli_out, py_out = tmp_path / "cli", tmp_path / "python"
    done = subprocess.run([CLI, "optimize", str(path), "--out", str(cli_out), "--threads", "2", "--quiet"],
                          capture_output=True, text=True)
    if done.returncode == 2 and "built without pagmo2" in done.stderr:
        pytest.skip("swz built without pagmo2")
    assert done.returncode == 0, done.stderr
    alone, ran = run_module_alone(tmp_path, "s = swz.optimize(sys.argv[1], sys.argv[2], threads=2); "
                                  "print(len(s['evaluations']['evaluation_id']), swz.__file__)", path, py_out)
    assert ran.returncode == 0, ran.stderr
    assert ran.stdout.split() == ["12", str(alone / os.path.basename(swz.__file__))]
    cli_files, py_files = study_files(cli_out), study_files(py_out)
    assert sorted(cli_files) == sorted(py_files) == ["convergence.csv", "design_commands.sh", "evaluations.csv",
                                                     "journal.jsonl", "pareto.csv", "summary.json"]
    for name in cli_files:
        assert cli_files[name] == py_files[name], name


def test_sweep_runs_in_process_with_the_files_of_swz_sweep(tmp_path):
    """swz.sweep, like swz.optimize, needs no swz executable: the module alone, PATH empty, SWZ_CLI unset,
    writes the files `swz sweep` writes (the tables and the best design's URDF + SRDF byte for byte, the
    summary and journal but for the timings), and returns the tables."""
    spec = {"robot": ROBOT, "samples": 4, "seed": 7,
            "parameters": {"a_m": {"range": [0.45, 0.65]}, "r_m": {"range": [0.65, 0.85]}},
            "resolution": {"z_min_m": 0.2, "z_step_m": 0.1, "angle_step_deg": 4, "block_heave_m": 0.1},
            "cylinder_height_m": 0.2}
    path = tmp_path / "sweep.json"
    path.write_text(json.dumps(spec))
    cli_out, py_out = tmp_path / "cli", tmp_path / "python"
    done = subprocess.run([CLI, "sweep", str(path), "--out", str(cli_out), "--threads", "2", "--quiet"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    _, ran = run_module_alone(tmp_path, "s = swz.sweep(sys.argv[1], sys.argv[2], threads=2); "
                              "print(list(s['designs']['design_id']), s['summary']['designs'])", path, py_out)
    assert ran.returncode == 0, ran.stderr
    assert ran.stdout.strip() == "[0.0, 1.0, 2.0, 3.0] 4"
    cli_files, py_files = study_files(cli_out), study_files(py_out)
    assert sorted(cli_files) == sorted(py_files) and {"designs.csv", "curves.csv"} <= set(cli_files)
    for name in cli_files:
        assert cli_files[name] == py_files[name], name
    for name in os.listdir(cli_out / "best_design"):
        assert (cli_out / "best_design" / name).read_bytes() == (py_out / "best_design" / name).read_bytes(), name
    spec["samples"] = 0
    path.write_text(json.dumps(spec))
    done = subprocess.run([CLI, "sweep", str(path), "--out", str(tmp_path / "bad_cli")], capture_output=True,
                          text=True)
    with pytest.raises(swz.InputError) as raised:
        swz.sweep(path, tmp_path / "bad")
    assert done.returncode == 2 and done.stderr.strip() == "swz: error: " + str(raised.value)


def test_load_robot_reads_meshes_in_process(monkeypatch):
    """The module (the library's default) reads mesh files in the Python process: no child is forked
    (no SIGCHLD arrives) and the mesh reader's child deadline, which only a child has, does not apply;
    the command line's swz forks the reader (tests/cli/mesh_cli_test.sh)."""
    import signal
    children = []
    previous = signal.signal(signal.SIGCHLD, lambda *_: children.append(1))
    try:
        monkeypatch.setenv("SWZ_MESH_READ_TIMEOUT_S", "1e-9")  # would kill any child before it reads
        robot = swz.load_robot(os.path.join(ROOT, "robots", "3rrs_iztech_mesh.urdf"))
        assert robot.name == "3rrs_iztech"  # (a pending signal's handler has run by the next line)
    finally:
        signal.signal(signal.SIGCHLD, previous)
    assert children == []

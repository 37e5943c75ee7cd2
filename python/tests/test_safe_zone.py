# SPDX-License-Identifier: BSD-3-Clause
"""swz.SafeZone (swz/safe_zone.h) from Python: on the test run's folder (tests/data/safe_zone) and on a
fresh coarse run of the CLI; scalar and vectorised queries agree, every contained pose near the edge is
safe by the pose verdict, nearest() is contained and the identity inside, bad folders raise ValueError.

Run: PYTHONPATH=build/python SWZ_CLI=build/src/swz python3 -m pytest -q python/tests   (repository root)
"""
import json
import math
import os
import shutil
import subprocess
import tempfile

import numpy as np
import pytest

import swz

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ROBOT = os.path.join(ROOT, "robots", "3rrs_iztech.urdf")
FIXTURE = os.path.join(ROOT, "tests", "data", "safe_zone")
CLI = os.environ.get("SWZ_CLI", os.path.join(ROOT, "build", "src", "swz"))


@pytest.fixture(scope="module")
def robot():
    return swz.load_robot(ROBOT)


@pytest.fixture(scope="module")
def zone(robot):
    return swz.SafeZone(FIXTURE, robot=robot, branch="out")


def test_the_zone_holds_the_runs_proofs(zone):
    assert [s["kind"] for s in zone.solids] == ["centred_cylinder", "centred_cylinder", "tilted_cylinder",
                                                "elliptic_cylinder", "convex_prism"]
    assert zone.solids[0]["source"] == "summary.json: cylinders.largest_volume"
    assert zone.heave_scale_m == pytest.approx(0.55)
    assert zone.slice_z_m.shape == (9,) and zone.slice_radius_rad.shape == (9,)
    assert zone.contains(0.0, 0.0, 0.8) is True
    assert zone.contains(math.radians(40), 0.0, 0.8) is False


def test_scalar_and_vectorised_queries_agree(zone):
    rng = np.random.default_rng(3)
    n = 2000
    a = rng.uniform(-0.7, 0.7, n)
    b = rng.uniform(-0.7, 0.7, n)
    z = rng.uniform(0.5, 1.1, n)
    inside = zone.contains(a, b, z)
    na, nb, nz = zone.nearest(a, b, z)
    d = zone.distance(a, b, z)
    assert inside.dtype == bool and inside.shape == (n,) and na.shape == (n,) and d.shape == (n,)
    for i in range(0, n, 97):
        assert zone.contains(a[i], b[i], z[i]) == inside[i]
        assert zone.nearest(a[i], b[i], z[i]) == (na[i], nb[i], nz[i])
        assert zone.distance(a[i], b[i], z[i]) == d[i]
    # nearest() is in the zone, the pose itself inside, else at the metric's distance d.
    assert zone.contains(na, nb, nz).all()
    assert (na[inside] == a[inside]).all() and (nz[inside] == z[inside]).all() and (d[inside] == 0).all()
    metric = np.sqrt((na - a) ** 2 + (nb - b) ** 2 + ((nz - z) / zone.heave_scale_m) ** 2)
    assert np.allclose(metric, d, atol=1e-12)
    assert (d[~inside] > 0).all() and (~inside).sum() > n // 4
    # Broadcasting: one heave for a grid of tilts.
    grid = zone.contains(np.linspace(-0.5, 0.5, 11)[:, None], np.linspace(-0.5, 0.5, 7)[None, :], 0.8)
    assert grid.shape == (11, 7)


def test_contained_poses_near_the_edge_are_safe(robot, zone):
    # Poses at 0.995 of each solid's reach in 24 directions at random heaves, and on each slice's disk:
    # every one the zone contains is safe by swz's pose verdict.
    rng = np.random.default_rng(5)
    checked = 0
    for k, z in enumerate(zone.slice_z_m):
        r = 0.999 * zone.slice_radius_rad[k]
        for w in np.linspace(0, 2 * math.pi, 24, endpoint=False):
            a, b = r * math.cos(w), r * math.sin(w)
            assert zone.contains(a, b, z)
            assert swz.pose_report(robot, a, b, z)["verdict"]["safe"], (a, b, z)
            checked += 1
    for _ in range(300):
        z = rng.uniform(0.6, 1.0)
        w = rng.uniform(0, 2 * math.pi)
        # Outward along w until the zone ends, then just inside.
        lo, hi = 0.0, 1.0
        for _ in range(40):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if zone.contains(mid * math.cos(w), mid * math.sin(w), z) else (lo, mid)
        a, b = lo * math.cos(w), lo * math.sin(w)
        assert zone.contains(a, b, z)
        assert swz.pose_report(robot, a, b, z)["verdict"]["safe"], (a, b, z)
        checked += 1
    assert checked == 9 * 24 + 300


def copy_of_fixture(tmp, edit_summary=None):
    shutil.copytree(FIXTURE, tmp, dirs_exist_ok=True)
    if edit_summary:
        path = os.path.join(tmp, "summary.json")
        with open(path) as f:
            s = json.load(f)
        edit_summary(s)
        with open(path, "w") as f:
            json.dump(s, f, indent=2)
    return tmp


def test_bad_folders_raise_one_line_value_errors():
    with pytest.raises(ValueError, match=r"nowhere/summary\.json: cannot read"):
        swz.SafeZone(os.path.join(ROOT, "nowhere"))
    with tempfile.TemporaryDirectory() as tmp:
        copy_of_fixture(tmp, lambda s: s.update(complete=False))
        with pytest.raises(ValueError, match=r"summary\.json: the run is not complete"):
            swz.SafeZone(tmp)
    edited = swz.load_robot(os.path.join(ROOT, "tests", "data", "3rrs_iztech_edited.urdf"), no_srdf=True)
    with pytest.raises(ValueError, match=r"summary\.json: the run is not of .*URDF differs") as e:
        swz.SafeZone(FIXTURE, robot=edited)
    assert "\n" not in str(e.value)
    with pytest.raises(ValueError, match=r"heave_scale_m: must be finite"):
        swz.SafeZone(FIXTURE, heave_scale_m=float("nan"))


def test_a_fresh_run_and_boundary_of_the_cli_load(robot):
    # The CLI's folder as written now (not only the checked-in one): the run alone gives its cylinder,
    # the boundary adds its four solids.
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([CLI, "run", ROBOT, "--z-min", "0.7", "--z-max", "0.9", "--z-step", "0.1",
                        "--angle-step", "1", "--out", out, "--quiet"], check=True)
        assert len(swz.SafeZone(out, robot=robot).solids) == 1
        subprocess.run([CLI, "boundary", ROBOT, "--z-min", "0.7", "--z-max", "0.9", "--z-step", "0.1",
                        "--directions", "16", "--angle-step", "1", "--out", out, "--quiet"], check=True)
        zone = swz.SafeZone(out, robot=robot)
        assert len(zone.solids) == 5
        assert zone.contains(0.0, 0.0, 0.75) and not zone.contains(0.0, 0.0, 0.95)
        assert zone.nearest(0.0, 0.0, 0.95) == pytest.approx((0.0, 0.0, 0.9), abs=1e-9)

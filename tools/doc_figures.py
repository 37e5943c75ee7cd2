#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""The figures that README.md and docs/*.md quote, computed again by the code that produces them.

Every quoted figure that a command can reproduce stands between markers in the Markdown,

    <!-- fig:NAME -->18.87<!-- /fig -->

(HTML comments: invisible when rendered). This script runs the commands behind the figures (each once),
formats each figure as the docs print it, and either checks the docs (--check: exit 1 naming every figure
that differs, and every marker it does not know) or rewrites the spans (--write).

    tools/doc_figures.py [--swz build/src/swz] [--check | --write] [--slow] [--only NAME,...]

Figures from runs over a minute are `slow`: left out unless --slow (ctest `doc_figures` checks the others;
the release check runs `tools/doc_figures.py --check --slow`). Timings are never figures here: they
depend on the machine. Test counts are not quoted in the docs at all.

What the runs write (summary.json fields, slices.csv columns) is read in ONE place, the section "Reading
the outputs" below: when a field is renamed, change it there.
"""
import argparse
import csv
import json
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOCS = ["README.md", "robots/README.md"] + sorted(
    os.path.join("docs", f) for f in os.listdir(os.path.join(ROOT, "docs")) if f.endswith(".md"))
MARKER = re.compile(r"<!-- fig:([a-z0-9_.-]+) -->(.*?)<!-- /fig -->", re.S)

# ---------------------------------------------------------------------------------------------------------
# Reading the outputs: every summary.json field and slices.csv column this script uses.


class Run:
    """One finished `swz run` folder."""

    def __init__(self, folder):
        self.folder = folder
        with open(os.path.join(folder, "summary.json")) as f:
            self.summary = json.load(f)
        with open(os.path.join(folder, "slices.csv"), newline="") as f:
            self.rows = list(csv.DictReader(f))

    def row(self, z_m):
        """The slice at heave z_m (m)."""
        for r in self.rows:
            if abs(float(r["z_m"]) - z_m) < 1e-9:
                return r
        raise KeyError(f"{self.folder}: no slice at z = {z_m} m")

    def radius_deg(self, z_m, level):
        """r_<level>_deg of the slice at z_m; level is s1, s2 or s3."""
        return float(self.row(z_m)[f"r_{level}_deg"])

    def upper_deg(self, z_m, level):
        return float(self.row(z_m)[f"r_{level}_upper_deg"])

    def limit(self, z_m, level):
        return self.row(z_m)[f"{level}_limit"]

    def element(self, z_m, level):
        return self.row(z_m)[f"{level}_element"]

    def widest_bracket_deg(self):
        """The widest r_upper - r over every level and slice whose limit is not a cap."""
        capped = {"search_cap", "centre_unreachable", "proof_cap", "parametrisation_limit"}
        return max(float(r[f"r_{s}_upper_deg"]) - float(r[f"r_{s}_deg"]) for r in self.rows
                   for s in ("s1", "s2", "s3") if f"r_{s}_deg" in r and r[f"{s}_limit"] not in capped)

    def slices(self):
        return self.summary["slices"]

    def pose_evaluations(self):
        return self.summary["timings"]["pose_evaluations"]

    def cross_check(self):
        """{"pair_checks", "agreements", "disagreements", ...} of a --collision both run."""
        return self.summary["collision"]["cross_check"]

    def largest_cylinder(self):
        """(radius_deg, height_m) of the largest-volume cylinder under r_s3."""
        c = self.summary["cylinders"]["largest_volume"]
        return c["radius_deg"], c["height_m"]


class Sweep:
    """One finished `swz sweep` folder (designs.csv)."""

    def __init__(self, folder):
        self.folder = folder
        with open(os.path.join(folder, "designs.csv"), newline="") as f:
            self.designs = [d for d in csv.DictReader(f)]

    def valid(self):
        return [d for d in self.designs if d["status"] == "ok" and d["cylinder_radius_deg"] != ""]

    def best(self):
        """The design with the largest-volume cylinder under r_s3 (lowest id on a tie)."""
        return max(self.valid(), key=lambda d: (float(d["cylinder_volume_deg2_m"]), -int(d["design_id"])))

    def pareto(self):
        """The Pareto front (cylinder radius against height), by increasing radius."""
        return sorted((d for d in self.designs if d["pareto"] == "1"), key=lambda d: float(d["cylinder_radius_deg"]))

    @staticmethod
    def dimensions(d):
        """'a = 0.423, b = 0.452, l = 0.595, r = 0.928 m' of a design row (its parameter columns)."""
        return ", ".join(f"{k} = {float(d[k + '_m']):.3f}" for k in "ablr") + " m"

    @staticmethod
    def cylinder(d):
        """'27.50° × 0.48 m' of a design row."""
        return f"{float(d['cylinder_radius_deg']):.2f}° × {float(d['cylinder_height_m']):.2f} m"


def read_output(folder):
    """A run's or a sweep's folder."""
    return Sweep(folder) if os.path.exists(os.path.join(folder, "designs.csv")) else Run(folder)


# ---------------------------------------------------------------------------------------------------------
# The runs behind the figures: name -> (swz arguments, slow). Each is run once, into its own folder.

PAPER = []  # the paper's run: z 0 .. l + r by 0.5 mm, 0.125 deg (swz run's defaults)
FOUR = ["--z-min", "0.3", "--z-max", "1.2", "--z-step", "0.3"]  # the README's four slices
MESH_Z5 = ["--z-step", "5mm"]
RUNS = {
    "paper_out": (["run"] + PAPER + ["--no-cylinders"], False),
    "paper_out_in_out": (["run", "--branch", "out,in,out", "--no-cylinders"], False),
    "paper_in": (["run", "--branch", "in", "--no-cylinders"], False),
    "four_both": (["run"] + FOUR + ["--collision", "both", "--no-cylinders"], False),
    "paper_both": (["run", "--collision", "both", "--no-cylinders"], False),
    "block_exact": (["run", "--z-min", "0.896", "--z-max", "0.9035", "--no-cylinders"], False),  # a block
    "block_shifted": (["run", "--z-min", "0.8965", "--z-max", "0.904", "--no-cylinders"], False),
    "sub_range": (["run", "--z-min", "0.85", "--z-max", "0.95", "--no-cylinders"], False),  # bench_full_run.sh's
    "box_limits": (["run", "robots/3rrs_iztech.urdf"] + MESH_Z5, True),
    "mesh_limits": (["run", "robots/3rrs_iztech_mesh.urdf"] + MESH_Z5, True),
    "box_interference": (["run", "robots/3rrs_iztech.urdf", "--ignore-joint-limits"] + MESH_Z5, True),
    "mesh_interference": (["run", "robots/3rrs_iztech_mesh.urdf", "--ignore-joint-limits"] + MESH_Z5, True),
    "mesh_interference_both": (["run", "robots/3rrs_iztech_mesh.urdf", "--ignore-joint-limits", "--z-step",
                                "50mm", "--collision", "both"], True),
    "sweep_lhs200": (["sweep", "robots/sweep_lhs200.json"], True),  # about 4 min on 2 cores
    "izmir_10mm": (["run", "--z-min", "0", "--z-step", "10mm", "--angle-step", "1"], False),
}

# ---------------------------------------------------------------------------------------------------------
# The figures: name -> (run, function of the Run giving the text the docs print).


def deg2(x):
    """A radius as the README's tables print it: two decimals, a zero radius as 0."""
    return "0" if x == 0 else f"{x:.2f}"


def thousands(n):
    """1234567 as the docs print it: 1 234 567 (a thin space would not survive every editor)."""
    return f"{n:,}".replace(",", " ")


FIGURES = {}


def figure(name, run, value):
    FIGURES[name] = (run, value)


README_Z = (0.3, 0.6, 0.9, 1.2)
for z in README_Z:
    for level in ("s1", "s2", "s3"):
        figure(f"readme.out.r_{level}.{z}", "paper_out", lambda r, z=z, s=level: deg2(r.radius_deg(z, s)))
    figure(f"readme.out_in_out.r_s2.{z}", "paper_out_in_out", lambda r, z=z: deg2(r.radius_deg(z, "s2")))
    figure(f"readme.in.r_s2.{z}", "paper_in", lambda r, z=z: deg2(r.radius_deg(z, "s2")))
figure("readme.out.r_s3.0.9.bracket", "paper_out",
       lambda r: f"[{r.radius_deg(0.9, 's3'):.4f}°, {r.upper_deg(0.9, 's3'):.4f}°]")
figure("readme.out.widest_bracket", "paper_out", lambda r: f"{r.widest_bracket_deg():.4f}")
figure("readme.four_both.pair_checks", "four_both", lambda r: thousands(r.cross_check()["pair_checks"]))
figure("benchmarks.paper_both.pair_checks", "paper_both", lambda r: thousands(r.cross_check()["pair_checks"]))
figure("benchmarks.paper_both.disagreements", "paper_both", lambda r: str(r.cross_check()["disagreements"]))
figure("readme.four_both.disagreements", "four_both", lambda r: str(r.cross_check()["disagreements"]))
for run in ("box_limits", "mesh_limits", "box_interference", "mesh_interference", "mesh_interference_both"):
    figure(f"meshes.{run}.evaluations", run, lambda r: str(r.pose_evaluations()))
    figure(f"meshes.{run}.cylinder", run, lambda r: "%.2f x %.4f" % r.largest_cylinder())
figure("meshes.mesh_interference_both.pair_checks", "mesh_interference_both",
       lambda r: str(r.cross_check()["pair_checks"]))
figure("meshes.mesh_interference_both.pair_checks_spaced", "mesh_interference_both",
       lambda r: thousands(r.cross_check()["pair_checks"]))
figure("meshes.mesh_interference_both.disagreements", "mesh_interference_both",
       lambda r: str(r.cross_check()["disagreements"]))
figure("meshes.mesh_interference_both.slices", "mesh_interference_both", lambda r: str(r.slices()))
figure("meshes.box_limits.slices", "box_limits", lambda r: str(r.slices()))
for run in ("box_limits", "box_interference", "mesh_interference"):
    figure(f"meshes.{run}.evaluations_spaced", run, lambda r: thousands(r.pose_evaluations()))


def r_s3_table(runs):
    """docs/meshes.md's r_s3 side by side, every 50 mm of the 5 mm runs (tools/compare_box_mesh.sh's)."""
    box_l, mesh_l, box_i, mesh_i = (runs[k].rows for k in ("box_limits", "mesh_limits", "box_interference",
                                                          "mesh_interference"))
    lines = ["", "| z_m | r_s3 box, limits | r_s3 mesh, limits | r_s3 box, interference only | r_s3 mesh, "
             "interference only | limit (box / mesh, interference only) |", "|---|---|---|---|---|---|"]
    for bl, ml, bi, mi in zip(box_l, mesh_l, box_i, mesh_i):
        z = float(bl["z_m"])
        if abs(round(z / 0.05) * 0.05 - z) > 1e-9:
            continue
        limit = lambda r: (r["s3_limit"] + " " + r["s3_element"]).strip()
        lines.append(f"| {z:.2f} | {bl['r_s3_deg']} | {ml['r_s3_deg']} | {bi['r_s3_deg']} | {mi['r_s3_deg']} | "
                     f"{limit(bi)} / {limit(mi)} |")
    return "\n".join(lines + [""])


def mesh_gain(runs):
    """Mesh - box r_s3 with interference alone, per slice: [(gain_deg, z_m, box_deg, mesh_deg)]."""
    return [(float(m["r_s3_deg"]) - float(b["r_s3_deg"]), float(b["z_m"]), float(b["r_s3_deg"]),
             float(m["r_s3_deg"])) for b, m in zip(runs["box_interference"].rows, runs["mesh_interference"].rows)]


def limits_gain_zero(runs):
    """With the joint limits, mesh - box r_s3 at every slice is 0: "0 at every" (else the largest)."""
    worst = max(abs(float(m["r_s3_deg"]) - float(b["r_s3_deg"]))
                for b, m in zip(runs["box_limits"].rows, runs["mesh_limits"].rows))
    return "0 at every" if worst == 0 else f"at most {worst:.6f}° at any"


def sub_range_rows(runs):
    """The sub-range run's rows against the paper run's: (rows, rows that differ, largest |r difference|)."""
    full = {r["z_m"]: r for r in runs["paper_out"].rows}
    differ, worst = 0, 0.0
    for row in runs["sub_range"].rows:
        other = full[row["z_m"]]
        radii = [(float(row[f"r_{s}_deg"]), float(other[f"r_{s}_deg"])) for s in ("s1", "s2", "s3")]
        differ += any(a != b for a, b in radii)
        worst = max([worst] + [abs(a - b) for a, b in radii])
    return len(runs["sub_range"].rows), differ, worst


def best_design(sw):
    d = sw.best()
    return (f"design {d['design_id']}, {Sweep.dimensions(d)}: a cylinder of {Sweep.cylinder(d)} "
            f"(z {float(d['cylinder_z_min_m']):.2f}–{float(d['cylinder_z_max_m']):.2f} m, "
            f"{float(d['cylinder_volume_deg2_m']):.0f} deg²·m)")


def pareto_front(sw):
    front = sw.pareto()
    low, high = front[0], front[-1]
    return (f"{len(front)} designs, from {Sweep.cylinder(low)}\n(design {low['design_id']}: "
            f"{Sweep.dimensions(low)}) to {Sweep.cylinder(high)} (design {high['design_id']})")


def izmir_cylinder(r):
    radius, height = r.largest_cylinder()
    return f"{radius:.2f}° ×\n{height:.2f} m ({3.141592653589793 * radius ** 2 * height:.0f} deg²·m)"


figure("sweeps.best_design", "sweep_lhs200", best_design)
figure("sweeps.pareto", "sweep_lhs200", pareto_front)
figure("sweeps.izmir_cylinder", "izmir_10mm", izmir_cylinder)


# Figures computed from several runs: name -> (runs, function of {run: Run}).
def rows_equal(runs, sub):
    """'E of N' rows of run `sub` equal to the paper run's row for the same heave."""
    full = {r["z_m"]: r for r in runs["paper_out"].rows}
    rows = runs[sub].rows
    return f"{sum(r == full[r['z_m']] for r in rows)} of {len(rows)}"


MULTI = {
    "readme.block_exact": (("paper_out", "block_exact"), lambda rs: rows_equal(rs, "block_exact")),
    "readme.block_shifted": (("paper_out", "block_shifted"), lambda rs: rows_equal(rs, "block_shifted")),
    "benchmarks.paper_both.table": (("paper_out", "paper_both"), lambda rs: "the same table byte for byte" if
                                    rs["paper_out"].rows == rs["paper_both"].rows else "a different table"),
    "readme.sub_range": (("paper_out", "sub_range"),
                         lambda rs: "{1} of its {0} rows, by up to {2}°".format(
                             *sub_range_rows(rs)[:2], f"{sub_range_rows(rs)[2]:.1e}".replace("e-0", "e-"))),
    "meshes.r_s3_table": (("box_limits", "mesh_limits", "box_interference", "mesh_interference"), r_s3_table),
    "meshes.limits_gain": (("box_limits", "mesh_limits"), limits_gain_zero),
    "meshes.gain.max": (("box_interference", "mesh_interference"), lambda rs: f"{max(mesh_gain(rs))[0]:.2f}"),
    "meshes.gain.at": (("box_interference", "mesh_interference"),
                       lambda rs: "z = {1:g} m: {2:.2f}° with boxes,\n{3:.2f}° with meshes".format(*max(mesh_gain(rs)))),
    "meshes.gain.mean": (("box_interference", "mesh_interference"),
                         lambda rs: f"{sum(g[0] for g in mesh_gain(rs)) / len(mesh_gain(rs)):.2f}"),
    "meshes.gain.over_step": (("box_interference", "mesh_interference"),
                              lambda rs: str(sum(g[0] > 0.125 for g in mesh_gain(rs)))),
    "meshes.cylinders_interference": (("box_interference", "mesh_interference"), lambda rs: "{:.2f}° × {:.2f} m → {:.2f}° × {:.2f} m".format(
        *rs["box_interference"].largest_cylinder(), *rs["mesh_interference"].largest_cylinder())),
}

# ---------------------------------------------------------------------------------------------------------


def needs(name):
    """The runs figure `name` reads."""
    return MULTI[name][0] if name in MULTI else (FIGURES[name][0],)


def compute(name, runs):
    return MULTI[name][1](runs) if name in MULTI else FIGURES[name][1](runs[FIGURES[name][0]])


def slow(name):
    return any(RUNS[r][1] for r in needs(name))


def known(name):
    return name in FIGURES or name in MULTI


def markers():
    """(doc, name, text) of every marker in the docs."""
    found = []
    for doc in DOCS:
        with open(os.path.join(ROOT, doc), encoding="utf-8") as f:
            for m in MARKER.finditer(f.read()):
                found.append((doc, m.group(1), m.group(2)))
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--swz", default=os.path.join(ROOT, "build", "src", "swz"))
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument("--check", action="store_true", help="compare the docs' figures (the default)")
    mode.add_argument("--write", action="store_true", help="rewrite the docs' figures")
    parser.add_argument("--slow", action="store_true", help="also the figures of runs over a minute")
    parser.add_argument("--only", default="", help="comma-separated figure names (default: every one)")
    parser.add_argument("--keep", default="", help="a folder for the runs' outputs (default: a temporary one)")
    args = parser.parse_args()
    swz = os.path.abspath(args.swz)
    if not os.access(swz, os.X_OK):
        print(f"doc_figures: {swz}: not an executable (build swz_cli first)", file=sys.stderr)
        return 2

    found = markers()
    unknown = sorted({(d, n) for d, n, _ in found if not known(n)})
    for doc, name in unknown:
        print(f"doc_figures: {doc}: unknown figure '{name}' (not in tools/doc_figures.py's FIGURES)")
    only = set(filter(None, args.only.split(",")))
    wanted = sorted({n for _, n, _ in found if known(n) and (not only or n in only) and (args.slow or not slow(n))})
    skipped = sorted({n for _, n, _ in found if known(n) and n not in wanted})

    with tempfile.TemporaryDirectory(prefix="swz-doc-figures.") as scratch:
        return report(args, swz, found, unknown, wanted, skipped, args.keep or scratch)


def report(args, swz, found, unknown, wanted, skipped, work):
    """Runs what `wanted` needs into `work`, then checks or rewrites the docs."""
    runs = {}
    for name in sorted({r for n in wanted for r in needs(n)}):
        out = os.path.join(work, name)
        cmd = [swz] + RUNS[name][0] + ["--out", out]
        print("doc_figures: " + " ".join(cmd), file=sys.stderr)
        done = subprocess.run(cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if done.returncode != 0:
            print(f"doc_figures: run {name} failed (exit {done.returncode}): {done.stderr.strip()}",
                  file=sys.stderr)
            return 2
        runs[name] = read_output(out)
    values = {n: compute(n, runs) for n in wanted}

    if args.write:
        for doc in DOCS:
            path = os.path.join(ROOT, doc)
            with open(path, encoding="utf-8") as f:
                text = f.read()
            new = MARKER.sub(lambda m: m.group(0) if m.group(1) not in values else
                             f"<!-- fig:{m.group(1)} -->{values[m.group(1)]}<!-- /fig -->", text)
            if new != text:
                with open(path, "w", encoding="utf-8") as f:
                    f.write(new)
                print(f"doc_figures: rewrote {doc}")
        return 1 if unknown else 0

    stale = [(d, n, t) for d, n, t in found if n in values and t != values[n]]
    for doc, name, text in stale:
        print(f"doc_figures: {doc}: figure '{name}' says {text!r}, the code now gives {values[name]!r}")
    checked = sum(1 for _, n, _ in found if n in values)
    print(f"doc_figures: {len(found)} quoted figures: {checked} checked, {checked - len(stale)} of them as "
          f"the code gives them, {len(stale)} stale; {len(unknown)} unknown; "
          f"{sum(1 for _, n, _ in found if n in skipped)} not run ({len(skipped)} figures: slow without --slow, "
          f"or not in --only)")
    if stale:
        print("doc_figures: tools/doc_figures.py --write [--slow] rewrites them")
    return 1 if stale or unknown else 0


if __name__ == "__main__":
    sys.exit(main())

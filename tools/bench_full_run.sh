#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Times full safe-working-zone runs on this machine, in one go, and compares them with the paper's scan.
#
#   tools/bench_full_run.sh [SWZ_BINARY]      (default: build/src/swz; run from anywhere)
#
#  (a) the paper-resolution default run: swz run (z 0..l+r by 0.5 mm: 2951 slices, 0.125 deg, S1+S2+S3,
#      all cores);
#  (b) the same with --threads 1;
#  (c) the paper's method (--method scan, --threads 1) on a sub-range around z = 0.9 m (201 slices,
#      fewer when a probe says that would take more than SCAN_BUDGET_S seconds), scaled to the full run
#      per slice, and by the disk areas the scan would cover (from the full run's radii); and the
#      default method on the same sub-range, --threads 1.
# Prints a table of wall times, per-slice costs and ratios, the machine and the exact commands, and checks
# that scan and the default method agree on the sub-range within one angular step (r_s1, r_s2, r_s3), and
# that the default method's sub-range rows are the full run's within the tolerance (their brackets
# overlap; README, "Rows and the run's range").
# Exit status: 0 when both hold, 1 when one does not, 2 on a usage or run error.
#
# Environment: SCAN_Z_CENTRE (m, default 0.9), SCAN_SLICES (odd, default 201), SCAN_BUDGET_S (default
# 300), SWZ_BENCH_KEEP (a folder to copy every output into; default: nothing kept).
set -euo pipefail

readonly PAPER_SECONDS=2518     # Patel et al. 2017: 41 min 58 s on one core
readonly Z_STEP_M=0.0005        # the default --z-step, 0.5 mm
readonly ANGLE_STEP_DEG=0.125   # the default --angle-step
readonly PYTHON=/usr/bin/python3

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [[ $# -gt 1 ]]; then
  echo "usage: $0 [SWZ_BINARY]" >&2
  exit 2
fi
swz="${1:-$root/build/src/swz}"
if [[ "$swz" != /* ]]; then swz="$PWD/$swz"; fi
if [[ ! -x "$swz" ]]; then
  echo "$0: $swz: not an executable (build first: cmake -S . -B build && cmake --build build -j2)" >&2
  exit 2
fi
if [[ ! -x "$PYTHON" ]]; then
  echo "$0: $PYTHON is needed to read the results" >&2
  exit 2
fi
scan_centre="${SCAN_Z_CENTRE:-0.9}"
scan_slices="${SCAN_SLICES:-201}"
scan_budget="${SCAN_BUDGET_S:-300}"

tmp="$(mktemp -d "${TMPDIR:-/tmp}/swz-bench.XXXXXX")"
cleanup() {
  if [[ -n "${SWZ_BENCH_KEEP:-}" && -d "$tmp" ]]; then
    mkdir -p "$SWZ_BENCH_KEEP" && cp -r "$tmp"/. "$SWZ_BENCH_KEEP"/ || true
  fi
  rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

cd "$root"  # the default robot is robots/3rrs_iztech.urdf, relative to the repository root

commands=()
# run_timed NAME ARGS...: runs "$swz" ARGS..., its output to $tmp/NAME.log, the wall time to $tmp/NAME.wall.
run_timed() {
  local name="$1"
  shift
  commands+=("$name: $swz $*")
  echo "[$(date +%H:%M:%S)] $name: $swz $*" >&2
  local start end
  start="$(date +%s.%N)"
  if ! "$swz" "$@" >"$tmp/$name.log" 2>&1; then
    echo "$0: $name failed; its output:" >&2
    cat "$tmp/$name.log" >&2
    exit 2
  fi
  end="$(date +%s.%N)"
  "$PYTHON" -c "import sys; print(float(sys.argv[2]) - float(sys.argv[1]))" "$start" "$end" >"$tmp/$name.wall"
}

# z range of n slices (n odd) centred on the grid point nearest to $scan_centre.
centred_range() {
  "$PYTHON" - "$scan_centre" "$1" "$Z_STEP_M" <<'EOF'
import sys
centre, n, step = float(sys.argv[1]), int(sys.argv[2]), float(sys.argv[3])
k = round(centre / step)
half = (n - 1) // 2
print(f"{(k - half) * step:.4f} {(k + half) * step:.4f}")
EOF
}

# (c0) a short probe of the scan, to size the sub-range within the budget.
read -r probe_min probe_max < <(centred_range 5)
run_timed scan_probe run --method scan --threads 1 --z-min "$probe_min" --z-max "$probe_max" --out "$tmp/scan_probe"
scan_slices="$("$PYTHON" - "$tmp/scan_probe/summary.json" "$scan_slices" "$scan_budget" <<'EOF'
import json, sys
summary = json.load(open(sys.argv[1]))
wanted, budget = int(sys.argv[2]), float(sys.argv[3])
per_slice = summary["timings"]["wall_s"] / summary["slices"]
n = min(wanted, int(budget / per_slice) if per_slice > 0 else wanted)
n = max(3, n - (1 - n % 2))  # odd, at least 3
print(n)
EOF
)"
read -r scan_min scan_max < <(centred_range "$scan_slices")

# (a), (b): the full default run; (c) the scan and the default method on the sub-range, one thread.
run_timed full_all_cores run --out "$tmp/full"
run_timed full_one_thread run --threads 1 --out "$tmp/full_1"
run_timed scan_sub run --method scan --threads 1 --z-min "$scan_min" --z-max "$scan_max" --out "$tmp/scan"
run_timed fast_sub run --threads 1 --z-min "$scan_min" --z-max "$scan_max" --out "$tmp/fast_sub"

printf '%s\n' "${commands[@]}" >"$tmp/commands.txt"
"$PYTHON" - "$tmp" "$PAPER_SECONDS" "$ANGLE_STEP_DEG" <<'EOF'
import csv, json, os, subprocess, sys

tmp, paper_s, step_deg = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])

def summary(name, folder):
    s = json.load(open(os.path.join(tmp, folder, "summary.json")))
    wall = float(open(os.path.join(tmp, name + ".wall")).read())
    return {"slices": s["slices"], "threads": s["timings"]["threads"], "wall_s": s["timings"]["wall_s"],
            "process_s": wall, "method": s["method"], "levels": s["levels"],
            "z": (s["resolution"]["z_min_m"], s["resolution"]["z_max_m"]),
            "evals": s["timings"]["pose_evaluations"], "tolerance_deg": s["resolution"]["tolerance_deg"]}

def rows(folder):
    with open(os.path.join(tmp, folder, "slices.csv"), newline="") as f:
        return {r["z_m"]: r for r in csv.DictReader(f)}

def fmt_time(s):
    return f"{s:.2f} s" if s < 120 else f"{s:.1f} s ({int(s // 60)} min {s % 60:.0f} s)"

full, full1 = summary("full_all_cores", "full"), summary("full_one_thread", "full_1")
scan, fast = summary("scan_sub", "scan"), summary("fast_sub", "fast_sub")
n_full = full["slices"]
scan_per = scan["wall_s"] / scan["slices"]
scan_scaled = scan_per * n_full

def sh(*cmd):
    try:
        return subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return ""

model = next((l.split(":", 1)[1].strip() for l in sh("lscpu").splitlines() if l.startswith("Model name")), "?")
print("machine: nproc =", sh("nproc").strip(), "| cpu:", model)
rev = sh("git", "rev-parse", "--short", "HEAD").strip()
if rev:
    dirty = " (with uncommitted changes)" if sh("git", "status", "--porcelain", "--untracked-files=no").strip() else ""
    print(f"tree: {rev}{dirty}")
print()
print("commands:")
for line in open(os.path.join(tmp, "commands.txt")):
    print("  " + line.rstrip())
print()
hdr = f"{'run':<34} {'slices':>6} {'thr':>3} {'wall (swz)':>22} {'process':>9} {'per slice':>11} {'evals/slice':>12}"
print(hdr)
print("-" * len(hdr))
def line(label, r, wall=None, per=None):
    wall = r["wall_s"] if wall is None else wall
    per = r["wall_s"] / r["slices"] if per is None else per
    evals = r["evals"] / r["slices"]
    print(f"{label:<34} {r['slices']:>6} {r['threads']:>3} {fmt_time(wall):>22} {r['process_s']:>7.2f} s "
          f"{per * 1e3:>8.2f} ms {evals:>12.0f}")
line("(a) default (cover), all cores", full)
line("(b) default (cover), --threads 1", full1)
line(f"(c) scan, z {scan['z'][0]:.4f}..{scan['z'][1]:.4f} m", scan)
line(f"    cover, same sub-range", fast)
print(f"{'(c) scan scaled to ' + str(n_full) + ' slices':<34} {n_full:>6} {1:>3} {fmt_time(scan_scaled):>22} "
      f"{'':>9} {scan_per * 1e3:>8.2f} ms")
# The scan tests every grid point of each level's disk: ~ pi (r_s1^2 + r_s2^2 + r_s3^2) / step^2 poses per
# slice. Scaling the sub-range's time by that count over the full range is a second estimate.
def scan_points(table):
    return sum(3.141592653589793 * sum(float(r[k]) ** 2 for k in ("r_s1_deg", "r_s2_deg", "r_s3_deg"))
               / step_deg ** 2 for r in table.values() if r["centre_reachable"] == "1")
scan_rows, fast_rows, full_rows = rows("scan"), rows("fast_sub"), rows("full")
points_sub, points_full = scan_points(scan_rows), scan_points(full_rows)
scan_by_area = scan["wall_s"] * points_full / points_sub
print(f"{'(c) scan scaled by disk areas':<34} {n_full:>6} {1:>3} {fmt_time(scan_by_area):>22} "
      f"{'':>9} {scan_by_area / n_full * 1e3:>8.2f} ms {points_full / n_full:>12.0f}")
print(f"    (model pi sum r^2 / step^2: {points_sub / scan['slices']:.0f} poses per slice on the sub-range, "
      f"measured {scan['evals'] / scan['slices']:.0f})")
print()
per_full1 = full1["wall_s"] / full1["slices"]
per_fast = fast["wall_s"] / fast["slices"]
print("ratios (one thread unless stated):")
print(f"  cover / scan per slice, same sub-range:          {per_fast / scan_per:10.4f}   (scan is {scan_per / per_fast:.1f} x slower)")
print(f"  scan (sub-range) / cover (full range) per slice: {scan_per / per_full1:10.1f} x")
print(f"  paper 2518 s / (b) cover full run, one thread:   {paper_s / full1['wall_s']:10.1f} x")
print(f"  paper 2518 s / (a) cover full run, all cores:    {paper_s / full['wall_s']:10.1f} x")
print(f"  paper 2518 s / (c) scan scaled per slice:       {paper_s / scan_scaled:10.2f} x")
print(f"  paper 2518 s / (c) scan scaled by disk areas:    {paper_s / scan_by_area:10.2f} x")
print(f"  (c) scan scaled by disk areas / (b) cover:       {scan_by_area / full1['wall_s']:10.1f} x")
print(f"  (b) / (a), threads speed-up:                     {full1['wall_s'] / full['wall_s']:10.2f} x on {full['threads']} threads")
print()

# Agreement: scan vs the default method on the sub-range, within one angular step.
worst = {}
for level in ("r_s1_deg", "r_s2_deg", "r_s3_deg"):
    d, at = -1.0, None
    for z, r in scan_rows.items():
        diff = abs(float(r[level]) - float(fast_rows[z][level]))
        if diff > d:
            d, at = diff, z
    worst[level] = (d, at)
# The sub-range's rows against the full run's for the same slices. A row depends on its block of slices,
# and the blocks start at the run's --z-min (README, "Rows and the run's range"), so the rows may differ,
# but only within the guarantee both carry: each true radius lies in both brackets [r, r_upper], each at
# most the tolerance wide, so the two brackets overlap and the radii differ by at most the tolerance.
tol_deg = full["tolerance_deg"]
missing = [z for z in fast_rows if z not in full_rows]
differ, worst_sub, overlap = 0, 0.0, True
for z in fast_rows:
    if z not in full_rows:
        continue
    row_differs = False
    for s in ("s1", "s2", "s3"):
        a, b = fast_rows[z], full_rows[z]
        ra, ua, rb, ub = (float(a[f"r_{s}_deg"]), float(a[f"r_{s}_upper_deg"]), float(b[f"r_{s}_deg"]),
                          float(b[f"r_{s}_upper_deg"]))
        row_differs |= a[f"r_{s}_deg"] != b[f"r_{s}_deg"]
        worst_sub = max(worst_sub, abs(ra - rb))
        overlap &= ra <= ub and rb <= ua
    differ += row_differs
print(f"agreement on {len(scan_rows)} slices, |scan - cover| (tolerance: one angular step, {step_deg} deg):")
ok = True
for level, (d, at) in worst.items():
    good = d <= step_deg + 1e-9
    ok &= good
    print(f"  {level}: max {d:.6f} deg at z = {at} m  {'ok' if good else 'EXCEEDS ONE STEP'}")
sub_ok = not missing and overlap and worst_sub <= tol_deg + 1e-12
ok &= sub_ok
print(f"  cover on the sub-range against the full run's rows (determined within the tolerance, {tol_deg} deg,"
      f" not to the digit): {differ} of {len(fast_rows)} rows differ, by at most {worst_sub:.2e} deg; every"
      f" pair of brackets overlaps: {'yes' if overlap else 'NO'}{'' if not missing else f'; {len(missing)} slices not in the full run'}"
      f"  {'ok' if sub_ok else 'OUTSIDE THE GUARANTEE'}")
sys.exit(0 if ok else 1)
EOF

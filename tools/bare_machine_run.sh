#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Times README's first command (and, with --both, its second) as a new user meets it: on a bare Debian 12
# (bookworm, debootstrap's minbase: no compiler, no cmake, no Python) made fresh in a chroot, with a clone of
# this repository's HEAD inside. Prints the time of each step of the command (the pieces between its
# `&&`), the total, and the run's result lines. Needs root, debootstrap and network access to
# deb.debian.org (the apt downloads are part of what is timed, as they are for a new user).
#
#   sudo tools/bare_machine_run.sh [--both] [--keep] [DIR]     (DIR default /tmp/swz-bare; it is replaced)
#
# The chroot shares this machine's kernel, cores and network; it is not a VM, so the times are those of a
# bare machine with this machine's hardware. Issue 35's goal: the first command within 4 minutes on 2 cores.
set -euo pipefail
both=0
keep=0
dir=/tmp/swz-bare
while [ $# -gt 0 ]; do
  case "$1" in
    --both) both=1 ;;
    --keep) keep=1 ;;
    -*)
      echo "bare_machine_run: unknown option $1 (usage: tools/bare_machine_run.sh [--both] [--keep] [DIR])" >&2
      exit 2
      ;;
    *) dir="$1" ;;
  esac
  shift
done
[ "$(id -u)" -eq 0 ] || { echo "bare_machine_run: needs root (chroot, debootstrap)" >&2; exit 2; }
command -v debootstrap > /dev/null || { echo "bare_machine_run: needs debootstrap (apt-get install debootstrap)" >&2; exit 2; }
repo="$(cd "$(dirname "$0")/.." && pwd)"
readme="$repo/README.md"
cmd1="$(grep -m1 '^tools/install-deps.sh --run &&' "$readme")" || { echo "bare_machine_run: $readme: no first command" >&2; exit 2; }
cmd2="$(grep -m1 '^tools/install-deps.sh &&' "$readme")" || { echo "bare_machine_run: $readme: no second command" >&2; exit 2; }

cleanup() {
  for m in proc dev/pts dev; do umount "$dir/$m" 2> /dev/null || true; done
  [ $keep -eq 1 ] || rm -rf "$dir"
}
trap cleanup EXIT
cleanup
echo "bare_machine_run: debootstrap bookworm (minbase) into $dir"
t0=$(date +%s)
debootstrap --variant=minbase bookworm "$dir" http://deb.debian.org/debian > "$dir.debootstrap.log" 2>&1 ||
  { echo "bare_machine_run: debootstrap failed (see $dir.debootstrap.log)" >&2; exit 1; }
echo "bare_machine_run: bare system ready in $(($(date +%s) - t0)) s (not part of the timing)"
mount -t proc proc "$dir/proc"
mount --bind /dev "$dir/dev"
cp /etc/resolv.conf "$dir/etc/resolv.conf"
git clone -q "$repo" "$dir/root/swz"
echo "bare_machine_run: repository $(git -C "$repo" rev-parse --short HEAD); $(nproc) cores"

# Runs one README command step by step inside the chroot, timing each step.
run_command() {
  local name="$1" command="$2" total=0 step start elapsed rc
  echo "bare_machine_run: $name: $command"
  IFS=$'\n' read -r -d '' -a steps < <(printf '%s\0' "${command// && /$'\n'}") || true
  for step in "${steps[@]}"; do
    start=$(date +%s.%N)
    set +e
    chroot "$dir" /usr/bin/env -i HOME=/root PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
      LANG=C.UTF-8 /bin/bash -c "cd /root/swz && $step" >> "$dir/root/$name.log" 2>&1
    rc=$?
    set -e
    elapsed=$(echo "$(date +%s.%N) - $start" | bc)
    total=$(echo "$total + $elapsed" | bc)
    printf '  %7.1f s  %s\n' "$elapsed" "$step"
    if [ $rc -ne 0 ]; then
      echo "bare_machine_run: $name failed (exit $rc) at: $step; last lines of its log:" >&2
      tail -20 "$dir/root/$name.log" >&2
      exit 1
    fi
  done
  printf '  %7.1f s  total (%s)\n' "$total" "$name"
}
# bc is not in minbase: the timing runs outside the chroot, where it is.
command -v bc > /dev/null || { echo "bare_machine_run: needs bc on this machine" >&2; exit 2; }
run_command first_command "$cmd1"
grep -E "largest|z 0.885|table:|summary:" "$dir/root/first_command.log" | head -6 | sed 's/^/  /'
[ $both -eq 1 ] && run_command second_command "$cmd2" && grep -E "tests passed|tests failed" "$dir/root/second_command.log" | sed 's/^/  /'
exit 0

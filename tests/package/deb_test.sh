#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The Debian package (cmake/packaging.cmake), end to end: cpack builds it from BUILD_DIR, dpkg-deb unpacks
# it into an empty root, and from a folder without the sources the unpacked swz runs the default robot
# and the mesh robot, the Python module imports and solves a slice, the pkg-config file names the
# unpacked prefix, and a C++ consumer of the CMake package builds against it.
# Usage: deb_test.sh BUILD_DIR WORK_DIR [PYTHON PYTHON_DIR]  (PYTHON_DIR: the module's folder under the
# prefix, when the build made the module)
set -euo pipefail
build="$(cd "$1" && pwd)"; work="$2"; python="${3:-}"; python_dir="${4:-}"
here="$(cd "$(dirname "$0")" && pwd)"
rm -rf "$work"; mkdir -p "$work/root" "$work/elsewhere"
(cd "$work" && cpack -G DEB --config "$build/CPackConfig.cmake" > cpack.log 2>&1) || { cat "$work/cpack.log"; exit 1; }
debs=("$work"/swz_*.deb)
deb="${debs[0]}"
[ -f "$deb" ] || { echo "deb_test: no package made"; exit 1; }
# (Output captured first: grep -q closing the pipe early would fail the writer under pipefail.)
info=$(dpkg-deb -I "$deb")
grep -q "^ Package: swz$" <<< "$info"
grep -Eq "^ Depends: .*liburdfdom-model" <<< "$info"
dpkg-deb -x "$deb" "$work/root"
usr="$work/root/usr"
# The library: static by default, libswz.so.MAJOR.MINOR (and its links) with -DSWZ_SHARED=ON.
library=lib/libswz.a
if grep -q '^SWZ_SHARED:BOOL=ON' "$build/CMakeCache.txt"; then
  library="lib/libswz.so $(cd "$usr" && ls lib/libswz.so.*.* 2> /dev/null | tr '\n' ' ')"
  [ -L "$usr/lib/libswz.so" ] && readelf -d "$usr/bin/swz" | grep -q 'NEEDED.*libswz\.so' \
    || { echo "deb_test: a shared build's package without libswz.so or a swz that does not need it"; exit 1; }
fi
for f in bin/swz $library lib/cmake/swz/swzConfig.cmake lib/pkgconfig/swz.pc include/swz/robot_model.h \
         include/swz/version.h include/swz/git_revision.h share/swz/robots/3rrs_iztech.urdf \
         share/swz/meshes/gearbox.stl share/swz/package.xml share/doc/swz/README.md; do
  [ -e "$usr/$f" ] || { echo "deb_test: $f missing from the package"; exit 1; }
done
# The CLI finds its default robot and the mesh robot's package://swz/meshes in the unpacked share/swz.
(cd "$work/elsewhere" && "$usr/bin/swz" run --z-min 0.9 --z-max 0.9 --no-cylinders --out out > /dev/null)
grep -q "\"file\": \"$usr/share/swz/robots/3rrs_iztech.urdf\"" "$work/elsewhere/out/summary.json"
(cd "$work/elsewhere" && "$usr/bin/swz" pose robots/3rrs_iztech_mesh.urdf --z 0.9 > pose.json)
grep -q "$usr/share/swz/meshes/gearbox.stl" "$work/elsewhere/pose.json"
version=$("$usr/bin/swz" --version)
grep -q "^swz " <<< "$version"
# pkg-config: the unpacked prefix, from the .pc file's own folder, and a program built and linked by it.
[ "$(PKG_CONFIG_PATH="$usr/lib/pkgconfig" pkg-config --variable=includedir swz)" -ef "$usr/include" ]
read -r -a flags <<< "$(PKG_CONFIG_PATH="$usr/lib/pkgconfig" pkg-config --cflags --libs --static swz)"
# (The run path: a shared libswz is unpacked, not installed where the loader looks; a static one ignores it.)
c++ -std=c++17 "$here/pkg_config_consumer.cpp" -o "$work/pkg_config_consumer" "${flags[@]}" -Wl,-rpath,"$usr/lib"
[ "$("$work/pkg_config_consumer" "$usr/share/swz/robots/3rrs_iztech.urdf")" = "3rrs_iztech l = 0.7" ]
# The Python module, when the build made one.
if [ -n "$python" ]; then
  module=$(find "$usr/$python_dir" -maxdepth 1 -name 'swz*.so' 2> /dev/null | head -n 1 || true)
  [ -n "$module" ] || { echo "deb_test: no Python module in /usr/$python_dir of the package"; exit 1; }
  (cd "$work/elsewhere" && PYTHONPATH="$usr/$python_dir" "$python" -c "
import sys, swz
assert swz.__file__.startswith(sys.argv[1]), swz.__file__
robot = swz.load_robot(sys.argv[1] + '/share/swz/robots/3rrs_iztech.urdf')
row = swz.search_slice(robot, 0.9, angle_step_rad=0.02)
assert row['centre_reachable'] and row['s3']['radius_rad'] > 0.3, row
" "$usr")
  echo "deb_test: the unpacked Python module solves a slice"
fi
# A consumer of the CMake package, against the unpacked prefix.
cmake -S "$here/../cmake_export/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$usr" > "$work/consumer.log"
cmake --build "$work/consumer" > "$work/consumer-build.log"
"$work/consumer/swz_consumer" "$usr/share/swz/robots/3rrs_iztech.urdf" > /dev/null
echo "deb_test: the unpacked package runs, imports and builds its consumer"

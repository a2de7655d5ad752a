#!/usr/bin/env bash
# The installed stiffness plugin from a program outside xstiff's build (issue 17,
# docs/stiffness.md "Use the plugin in your own program"): installs the already-built build/
# into a temporary prefix, builds examples/consumer against that prefix alone, once with CMake
# (find_package(xstiff CONFIG)) and once with pkg-config, runs both, and checks that neither
# the consumer nor the installed libraries link YAML, GL/OSMesa/EGL, Ipopt or JSON (nor, beyond
# what libmujoco.so itself needs, PNG or tinyxml2).
# Usage: scripts/consumer_check.sh [BUILD_DIR]   (default build/; < 1 min)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
model=examples/consumer/double_pendulum_stiff.xml

echo "consumer_check: cmake --install $build --prefix $prefix"
cmake --install "$build" --prefix "$prefix" > "$tmp/install.log"
(cd "$prefix" && find . -type f | sort | sed 's/^/  /')

echo "consumer_check: CMake consumer (find_package(xstiff CONFIG), CMAKE_PREFIX_PATH=$prefix only)"
cmake -S examples/consumer -B "$tmp/cmake" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" > "$tmp/configure.log"
cmake --build "$tmp/cmake" -j2 > "$tmp/build.log" || { cat "$tmp/build.log"; exit 1; }
"$tmp/cmake/consumer" "$model"

echo "consumer_check: pkg-config consumer (xstiff-stiffness.pc)"
export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
echo "  xstiff-stiffness $(pkg-config --modversion xstiff-stiffness), built against MuJoCo $(pkg-config --variable=mujoco_version xstiff-stiffness)"
cc -c examples/consumer/c_api.c $(pkg-config --cflags xstiff-stiffness) -o "$tmp/c_api.o"
c++ -std=c++17 -O2 examples/consumer/main.cc "$tmp/c_api.o" -o "$tmp/consumer_pc" \
  $(pkg-config --cflags --libs xstiff-stiffness)
"$tmp/consumer_pc" "$model"

# ldd lists everything loaded: none of these may appear. The consumer's own NEEDED entries may
# name only MuJoCo and the C/C++ runtime; tinyxml2, lodepng, libccd and qhull appear in ldd
# because libmujoco.so itself needs them.
forbidden='yaml|libGL|OSMesa|EGL|ipopt|json'
allowed_needed='^(libmujoco\.so\.[0-9.]+|libstdc\+\+\.so\.6|libm\.so\.6|libgcc_s\.so\.1|libc\.so\.6)$'
status=0
for exe in "$tmp/cmake/consumer" "$tmp/consumer_pc"; do
  name=${exe#"$tmp/"}
  echo "consumer_check: ldd $name"
  ldd "$exe" | sed 's/^/ /'
  if ldd "$exe" | grep -Eiq "$forbidden"; then
    echo "consumer_check: FAIL: $name loads one of: $forbidden"
    status=1
  fi
  needed=$(readelf -d "$exe" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')
  echo "  NEEDED: $(echo $needed)"
  if echo "$needed" | grep -Evq "$allowed_needed"; then
    echo "consumer_check: FAIL: $name needs more than MuJoCo and the C/C++ runtime"
    status=1
  fi
done
# the installed libraries are static: what they would pull in shows as undefined symbols
echo "consumer_check: undefined symbols of the installed libraries from other packages"
if nm -C --undefined-only "$prefix"/lib/libxstiff_*.a | grep -E 'YAML::|nlohmann|Ipopt|OSMesa|glX|png_|tinyxml2'; then
  echo "consumer_check: FAIL: the installed libraries need YAML, JSON, Ipopt, GL, PNG or tinyxml2"
  status=1
else
  echo "  none (only MuJoCo, the C++ runtime and libc)"
fi
[ "$status" -eq 0 ] && echo "consumer_check: ok"
exit "$status"

#!/usr/bin/env bash
# Installs the Debian 12 packages xstiff needs. Idempotent: skips apt when all are present.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  # libqhull-dev: mujoco::mujoco names /usr/include/libqhull_r in its include dirs
  libmujoco-dev libqhull-dev libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  coinor-libipopt-dev libosmesa6-dev libpng-dev libtinyxml2-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  # the paper-layout figures: PLplot and its cairo drivers (svgcairo, pdfcairo, pngcairo)
  libplplot-dev plplot-driver-cairo
  # the text of video frames, painted on the CPU (render/frame_font.cc): FreeType, DejaVu Sans
  libfreetype-dev fonts-dejavu-core
  # the cluster path's CI stage (scripts/slurm_check.sh): a one-node Slurm and GNU parallel
  slurm-wlm munge parallel
  # xstiff view: GLFW; its test under a virtual X server (Xvfb) with Mesa's software GL
  libglfw3-dev xvfb xauth libgl1-mesa-dri
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install_deps: installing ${missing[*]}"
sudo_cmd=""
[ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo_cmd apt-get update -qq
$sudo_cmd apt-get install -y --no-install-recommends "${missing[@]}"

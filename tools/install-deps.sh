#!/usr/bin/env bash
# Installs every Debian 12 package glance needs to build, test and benchmark.
# Run as root, or as a user with sudo.
set -euo pipefail
packages=(
  pkg-config make                   # cmake only recommends make
  libembree-dev libtbb-dev          # ray casting, parallelism
  libstb-dev libopenexr-dev         # PNG/.hdr writing, EXR
  libpng-dev libturbojpeg0-dev      # PNG and JPEG decoding (hardened decoders)
  libdeflate-dev                    # PNG output's compression
  libtinygltf-dev nlohmann-json3-dev  # glTF (and JSON in tests)
  libglm-dev libcli11-dev libfmt-dev
  libtomlplusplus-dev               # glance batch's job files (TOML)
  libgtest-dev libbenchmark-dev libtinyxml2-dev   # tests (tinyxml2 checks the SVG plots)
  libepoxy-dev libegl-dev libegl-mesa0 libgl1-mesa-dri glslang-tools  # tests/gl: headless EGL + GL (llvmpipe), glslangValidator
  libglfw3-dev libimgui-dev xvfb xauth  # glance view: window, panel; tests/view and bench/view.sh run it under Xvfb
  help2man man-db bash-completion       # the man page glance(1) and its test; the bash completion's test
  python3-dev python3-pybind11 python3-numpy python3-pytest python3-hypothesis  # the Python module (python/) and its tests
  jupyter-nbconvert python3-ipykernel python3-matplotlib     # examples/fresnel.ipynb, run by ctest
  openimageio-tools                 # tests/cli/test_aov.cpp: OIIO reads the --aov layers
)
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
# Wait for another apt or unattended-upgrades to release the dpkg lock rather than fail at once.
lock=(-o DPkg::Lock::Timeout=600)
$sudo apt-get "${lock[@]}" update -qq
$sudo apt-get "${lock[@]}" install -y -qq --no-install-recommends "${packages[@]}" >/dev/null
echo "glance: build dependencies installed"

#!/usr/bin/env bash
# Installs the Debian 12 packages hallux builds, tests and runs with.
# Idempotent and non-interactive; run as root (or through sudo).
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake pkg-config clang-format
  # the design card's stack
  libeigen3-dev libsimbody-dev liblcm-dev liblcm-bin liburdfdom-dev libnlopt-cxx-dev
  libosmesa6-dev libceres-dev libpng-dev
  libglib2.0-dev   # lcm.pc requires glib-2.0
  # small, maintained helpers
  libtinyxml2-dev  # URDF editing (hallux-add-toes)
  libcli11-dev     # command-line flags
  libgtest-dev     # the ctest suite
  libalglib-dev    # reference QP solver in the QP benchmark
  libassimp-dev    # Atlas meshes in the renderer
  nlohmann-json3-dev  # hallux-view's page data
  # running: private network namespaces, lcm-spy's jar, plots, video, meshes
  iproute2 util-linux liblcm-java default-jdk-headless gnuplot-nox ffmpeg dart-doc
  nftables         # the tests' packet loss at one receiver (two namespaces)
  parallel         # GNU parallel: runs hallux-sweep --emit-commands (and its test)
  # hallux-view: three.js inlined in its page; the page's browser test
  libjs-three chromium chromium-driver python3-selenium python3-pil
)

if [[ $(id -u) -ne 0 ]]; then
  echo "install-deps: run as root (e.g. sudo $0)" >&2
  exit 1
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi
echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"

#!/usr/bin/env bash
# Install what SediSPH builds, runs and tests with, from Debian 12's packages only.
# Idempotent: installs only what is missing. Needs root (or sudo).
set -euo pipefail
SUDO=""
[[ $(id -u) == 0 ]] || SUDO=sudo
pkgs=(build-essential cmake ninja-build git
      libvtk9-dev python3-vtk9 libtbb-dev libeigen3-dev libcli11-dev catch2 libtomlplusplus-dev
      python3-numpy python3-matplotlib clang-format paraview xvfb xauth)
missing=()
for p in "${pkgs[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
    $SUDO apt-get update -qq
    # --no-install-recommends matters: paraview recommends python3-paraview, which
    # conflicts with python3-vtk9 (needed by libvtk9-dev) in Debian 12.
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# ParaView's Python client (pvpython) for the real-client tests: Debian's python3-paraview
# cannot be installed beside libvtk9-dev, so its package is unpacked (not installed)
# under /opt/sedisph; tests put its site-packages first on sys.path.
PV=/opt/sedisph/python3-paraview
if [[ ! -x $PV/usr/bin/pvpython ]]; then
    tmp=$(mktemp -d)
    (cd "$tmp" && $SUDO apt-get download python3-paraview >/dev/null 2>&1 ||
        { $SUDO apt-get update -qq && $SUDO apt-get download python3-paraview; })
    $SUDO mkdir -p "$PV"
    $SUDO dpkg-deb -x "$tmp"/python3-paraview_*.deb "$PV"
    rm -rf "$tmp"
fi
echo "install-deps: all SediSPH dependencies present"

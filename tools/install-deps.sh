#!/usr/bin/env bash
# Installs the Debian 12 packages deroa needs to build, test and run. Idempotent; run as root.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libgdal-dev gdal-bin            # raster/vector I/O and reprojection; gdalinfo/ogrinfo for tests
  libopencv-dev                   # only core, imgproc, imgcodecs are linked
  libcgal-dev libgmp-dev libmpfr-dev
  libboost-dev                    # Boost.Math (headers): the lost-person distance rings
  libeigen3-dev
  liboctomap-dev
  libyaml-cpp-dev
  libcli11-dev
  nlohmann-json3-dev
  libssl-dev                      # SHA-256 of inputs and bundle files (libcrypto)
  libgtest-dev libgmock-dev libbenchmark-dev
  libtbb-dev
  clang libclang-rt-14-dev        # sanitizer build and libFuzzer targets
  clang-format                    # tools/format.sh --check, run by tools/test.sh
  python3
  parallel                        # GNU parallel: tools/cluster/scaling-parallel.sh and its CI test
  chromium                        # headless rendering of deroa report in its CLI test (HTML → PNG/PDF)
  poppler-utils                   # pdftoppm/pdfinfo: the report test reads the printed PDF
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: need root to install: ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: installed ${#missing[@]} packages"

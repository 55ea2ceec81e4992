#!/usr/bin/env bash
# Installs what is missing (Debian bookworm packages, as root or with sudo), then
# configures and builds illum in Release into build/. Safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake g++ make binutils pkg-config
          libembree-dev libglm-dev libtbb-dev nlohmann-json3-dev libtinyobjloader-dev
          libcli11-dev zlib1g-dev libtinygltf-dev  # command line; .obj.gz; glTF (its header)
          libpng-dev libopenexr-dev libtiff-dev libjpeg-dev  # engine/image, one per format
          libfreetype-dev libfontconfig-dev fonts-dejavu-core  # contact sheets' labels
          libopenimageio-dev openimageio-tools  # the tests' independent image reader
          povray python3  # the peer renderer and bench/povray_compare.py, for its tests
          chromium  # headless, the tests open illum check's HTML report in it
          libopenmpi-dev openmpi-bin  # distributed renders under mpirun (engine/cluster)
          libgtest-dev libbenchmark-dev
          clang-14 libclang-rt-14-dev)  # clang/libFuzzer for the fuzzers in tests/fuzz
missing=()
for package in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
        missing+=("$package")
done
if [ ${#missing[@]} -gt 0 ]; then
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    echo "setup: installing ${missing[*]}"
    $sudo apt-get update -q
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)"

#!/usr/bin/env bash
# Installs what a fresh machine lacks: Debian's -dev packages, a Python venv (.venv) with the
# pinned PyPI packages of requirements.txt, DAQP's sources (the QP engine) from PyPI, the
# Debian source packages of NLopt, urdfdom, console_bridge and TinyXML (built into the binaries),
# and a Debian 12 root of essential packages only (mmdebstrap) for the portability test.
# Idempotent, and quiet when everything is there.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

debian_packages=(cmake ninja-build g++ patch zip unzip libeigen3-dev libsundials-dev
  liburdfdom-headers-dev libgtest-dev clang-format mmdebstrap)
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
missing=()
for p in "${debian_packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing Debian packages: ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
fi

venv="$root/.venv"
stamp="$venv/.requirements.sha256"
want=$(sha256sum "$root/requirements.txt" | cut -d' ' -f1)
if [ ! -x "$venv/bin/python" ]; then
  echo "setup: creating the Python venv in .venv"
  python3 -m venv "$venv"
fi
if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
  echo "setup: installing the pinned Python packages (requirements.txt)"
  "$venv/bin/python" -m pip install -q --disable-pip-version-check -r "$root/requirements.txt"
  echo "$want" >"$stamp"
fi

# DAQP, the controller's QP engine: the C sources of its PyPI sdist (pinned version, sha256
# checked) in the git-ignored cache .cache/deps/; CMake (cmake/daqp.cmake) checks the sha256
# again, extracts it into the build tree and builds it.
daqp_version=0.11.0
daqp_sha256=2f27baf18d2acca14186498e651b34e0bed455627e777d3fd8ba655e7e40f920
deps="$root/.cache/deps"
daqp_archive="$deps/daqp-$daqp_version.tar.gz"
if [ "$(sha256sum "$daqp_archive" 2>/dev/null | cut -d' ' -f1)" != "$daqp_sha256" ]; then
  echo "setup: downloading the DAQP $daqp_version sdist from PyPI into .cache/deps"
  mkdir -p "$deps"
  rm -f "$daqp_archive"
  "$venv/bin/python" -m pip download -q --disable-pip-version-check --no-deps \
    --no-binary :all: "daqp==$daqp_version" -d "$deps"
  got=$(sha256sum "$daqp_archive" | cut -d' ' -f1)
  if [ "$got" != "$daqp_sha256" ]; then
    rm -f "$daqp_archive"
    echo "setup: $daqp_archive has sha256 $got, expected $daqp_sha256" >&2
    exit 1
  fi
fi

# NLopt, urdfdom, console_bridge and TinyXML: the upstream and Debian tarballs of bookworm's source
# packages, of exactly the versions of its binary packages (sha256 as in their .dsc files);
# CMake (cmake/debian_source.cmake, nlopt.cmake, urdfdom.cmake) checks them again, applies
# Debian's patches and builds static libraries.
debian_pool=http://deb.debian.org/debian/pool/main
debian_sources=(  # pool path, sha256
  n/nlopt/nlopt_2.7.1.orig.tar.gz
    db88232fa5cef0ff6e39943fc63ab6074208831dc0031cf1545f6ecd31ae2a1a
  n/nlopt/nlopt_2.7.1-5.debian.tar.xz
    e2130402d3f8c9440c17f793166dcfb3bbc0785141f659b4303f8fe60b2a0153
  u/urdfdom/urdfdom_3.0.1.orig.tar.xz
    1483b56c22c40ffd2e083fb74fbf02716ec7790f6ea692ad26d476fe776f2aac
  u/urdfdom/urdfdom_3.0.1-1.debian.tar.xz
    3652a2ad85a39fc9c97f368a377c1690333f38e599d3c3eaedf46c50ba55790d
  c/console-bridge/console-bridge_1.0.1+dfsg2.orig.tar.xz
    d5ae857cd3bb3d6f6715a4d7a18ced55540ca9ad864e80a8c8258dba12ccf659
  c/console-bridge/console-bridge_1.0.1+dfsg2-3.debian.tar.xz
    9c527d787b3219fff919fbb0827d602a2a3865145104ab878ebf8be1ffe75b1b
  t/tinyxml/tinyxml_2.6.2.orig.tar.gz
    15bdfdcec58a7da30adc87ac2b078e4417dbe5392f3afb719f9ba6d062645593
  t/tinyxml/tinyxml_2.6.2-6+deb12u1.debian.tar.xz
    577ca162ec4db57e0be5f64a8e4813a72dcdab928ef690585f3300387262df78
)
for ((i = 0; i < ${#debian_sources[@]}; i += 2)); do
  pool_path=${debian_sources[i]}
  sha256=${debian_sources[i + 1]}
  name=${pool_path##*/}
  archive="$deps/$name"
  [ "$(sha256sum "$archive" 2>/dev/null | cut -d' ' -f1)" = "$sha256" ] && continue
  echo "setup: downloading $name from deb.debian.org into .cache/deps"
  mkdir -p "$deps"
  "$venv/bin/python" -c '
import shutil, sys, urllib.request
with urllib.request.urlopen(sys.argv[1], timeout=120) as response, open(sys.argv[2], "wb") as out:
    shutil.copyfileobj(response, out)
' "$debian_pool/$pool_path" "$archive.part"
  got=$(sha256sum "$archive.part" | cut -d' ' -f1)
  if [ "$got" != "$sha256" ]; then
    rm -f "$archive.part"
    echo "setup: $name has sha256 $got, expected $sha256" >&2
    exit 1
  fi
  mv "$archive.part" "$archive"
done
# The root in which tests/python/test_portability.py runs the FMU (tests/portability/): Debian 12
# with its essential packages only, so without libstdc++. libc6 depends on libgcc-s1, so every
# Debian root has libgcc_s.so.1: dpkg is told not to install that file, so that the test shows
# the FMU needs nothing but glibc. Built once (~30-50 s, ~145 MB) into the git-ignored .cache/,
# under a temporary name renamed when complete; rebuilt only when the command changes (the stamp
# holds it).
essential_root="$root/.cache/debian12-essential"
essential_cmd=(mmdebstrap --quiet --variant=essential --mode=root
  "--dpkgopt=path-exclude=*/libgcc_s.so.1" bookworm)
if [ ! -d "$essential_root" ] ||
  [ "$(cat "$essential_root.stamp" 2>/dev/null)" != "${essential_cmd[*]}" ]; then
  echo "setup: building a Debian 12 root of essential packages in .cache/debian12-essential"
  mkdir -p "$root/.cache"
  # --one-file-system: an interrupted mmdebstrap may leave /proc or /dev mounted in it
  "${sudo_cmd[@]}" rm -rf --one-file-system "$essential_root" "$essential_root.tmp"
  "${sudo_cmd[@]}" "${essential_cmd[@]}" "$essential_root.tmp"
  "${sudo_cmd[@]}" mv "$essential_root.tmp" "$essential_root"
  echo "${essential_cmd[*]}" >"$essential_root.stamp"
fi

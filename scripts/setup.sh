#!/usr/bin/env bash
# Installs what a fresh machine lacks: Debian's -dev packages, a Python venv (.venv) with the
# pinned PyPI packages of requirements.txt, DAQP's sources (the QP engine) from PyPI, the
# Debian source packages of NLopt, urdfdom, console_bridge and TinyXML (built into the binaries),
# a Debian 12 root of essential packages only (mmdebstrap) for the portability test, Debian's
# chromium (the replay page's browser tests, headless), and the replay page's viewer: three.js and
# esbuild from npm (examples/replay/package-lock.json) in .cache/replay-web/, the viewer's
# sources bundled there into one script. Idempotent, and quiet when everything is there.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

# libtbb12: the binary of Ecos (ecospy, one of the engines that run examples/ssp/lift.ssp) links it
debian_packages=(cmake ninja-build g++ ccache patch zip unzip libeigen3-dev libsundials-dev
  liburdfdom-headers-dev libgtest-dev clang-format mmdebstrap chromium libtbb12)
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

# The replay page's viewer (examples/replay/): `npm ci` of its lock file into the git-ignored
# .cache/replay-web/ (again when the lock changes: the stamp holds its sha256), then esbuild
# bundles examples/replay/src/viewer.js and three.js into one IIFE script there,
# viewer.bundle.js, which examples/vhfmu/replay_page.py inlines into every page. The bundle is
# rebuilt when the lock or a source changes; its stamp holds the sha256 of the lock and the
# sources (in name order), which the page writer checks.
replay_src="$root/examples/replay"
replay_web="$root/.cache/replay-web"
if ! command -v npm >/dev/null; then
  echo "setup: npm is missing (node 18 or later with npm): the replay viewer needs it" >&2
  exit 1
fi
lock_sha=$(sha256sum "$replay_src/package-lock.json" | cut -d' ' -f1)
if [ "$(cat "$replay_web/npm.stamp" 2>/dev/null)" != "$lock_sha" ] || [ ! -d "$replay_web/node_modules" ]; then
  echo "setup: installing three.js and esbuild (examples/replay/package-lock.json) into .cache/replay-web"
  mkdir -p "$replay_web"
  cp "$replay_src/package.json" "$replay_src/package-lock.json" "$replay_web/"
  (cd "$replay_web" && npm ci --ignore-scripts --no-audit --no-fund --loglevel=error >/dev/null)
  echo "$lock_sha" >"$replay_web/npm.stamp"
fi
viewer_sha=$(cd "$replay_src" && LC_ALL=C cat package-lock.json $(LC_ALL=C ls src/*.js) | sha256sum | cut -d' ' -f1)
if [ "$(cat "$replay_web/viewer.bundle.sha256" 2>/dev/null)" != "$viewer_sha" ] || [ ! -f "$replay_web/viewer.bundle.js" ]; then
  echo "setup: bundling the replay viewer into .cache/replay-web/viewer.bundle.js"
  NODE_PATH="$replay_web/node_modules" "$replay_web/node_modules/.bin/esbuild" \
    "$replay_src/src/viewer.js" --bundle --format=iife --minify --target=es2020 \
    --legal-comments=inline --log-level=warning --outfile="$replay_web/viewer.bundle.js"
  echo "$viewer_sha" >"$replay_web/viewer.bundle.sha256"
fi

#!/usr/bin/env bash
# The main job's set-up (scripts/main.sh), and nothing more: Debian's packages of the native build
# (g++, CMake, Ninja, ccache, Eigen, SUNDIALS, urdfdom's headers), a Python venv (.venv) with the
# pinned packages of requirements-main.txt (fmpy, numpy, matplotlib), DAQP's sources (the QP
# engine) from PyPI, the Debian source packages of NLopt, urdfdom, console_bridge and TinyXML
# (built into the binaries), and the replay page's viewer: three.js and esbuild from npm
# (examples/replay/package-lock.json) in .cache/replay-web/, the viewer's sources bundled there
# into one script. The tests' tools come with scripts/setup.sh. Idempotent, and quiet when
# everything is there.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup_lib.sh"

install_debian_packages cmake ninja-build g++ ccache patch zip unzip libeigen3-dev \
  libsundials-dev liburdfdom-headers-dev
install_python_requirements requirements-main.txt

# DAQP, the controller's QP engine: the C sources of its PyPI sdist (pinned version; the address
# PyPI's simple index gives for it, sha256 checked) in the git-ignored cache .cache/deps/; CMake
# (cmake/daqp.cmake) checks the sha256 again, extracts it into the build tree and builds it.
download_checked https://files.pythonhosted.org/packages/c2/5d/6ae925a74c02e68a1356a49261dc42af98fa1cda75c16428e49cb7b1f0f9/daqp-0.11.0.tar.gz \
  2f27baf18d2acca14186498e651b34e0bed455627e777d3fd8ba655e7e40f920

# NLopt, urdfdom, console_bridge and TinyXML: the upstream and Debian tarballs of bookworm's source
# packages, of exactly the versions of its binary packages (sha256 as in their .dsc files);
# CMake (cmake/debian_source.cmake, nlopt.cmake, urdfdom.cmake) checks them again, applies
# Debian's patches and builds static libraries.
download_debian_sources \
  n/nlopt/nlopt_2.7.1.orig.tar.gz \
    db88232fa5cef0ff6e39943fc63ab6074208831dc0031cf1545f6ecd31ae2a1a \
  n/nlopt/nlopt_2.7.1-5.debian.tar.xz \
    e2130402d3f8c9440c17f793166dcfb3bbc0785141f659b4303f8fe60b2a0153 \
  u/urdfdom/urdfdom_3.0.1.orig.tar.xz \
    1483b56c22c40ffd2e083fb74fbf02716ec7790f6ea692ad26d476fe776f2aac \
  u/urdfdom/urdfdom_3.0.1-1.debian.tar.xz \
    3652a2ad85a39fc9c97f368a377c1690333f38e599d3c3eaedf46c50ba55790d \
  c/console-bridge/console-bridge_1.0.1+dfsg2.orig.tar.xz \
    d5ae857cd3bb3d6f6715a4d7a18ced55540ca9ad864e80a8c8258dba12ccf659 \
  c/console-bridge/console-bridge_1.0.1+dfsg2-3.debian.tar.xz \
    9c527d787b3219fff919fbb0827d602a2a3865145104ab878ebf8be1ffe75b1b \
  t/tinyxml/tinyxml_2.6.2.orig.tar.gz \
    15bdfdcec58a7da30adc87ac2b078e4417dbe5392f3afb719f9ba6d062645593 \
  t/tinyxml/tinyxml_2.6.2-6+deb12u1.debian.tar.xz \
    577ca162ec4db57e0be5f64a8e4813a72dcdab928ef690585f3300387262df78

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

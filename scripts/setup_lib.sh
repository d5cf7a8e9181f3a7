# Shared by the set-up scripts (sourced): Debian packages installed when missing, pinned Python
# packages installed into .venv when their requirements file changed, Debian source tarballs
# downloaded into .cache/deps/ and checked against their sha256.
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
venv="$root/.venv"
deps="$root/.cache/deps"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)

# install_debian_packages PACKAGE...: apt-get install of those not installed yet.
install_debian_packages() {
  local missing=() p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "setup: installing Debian packages: ${missing[*]}"
    "${sudo_cmd[@]}" apt-get update -qq
    DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends \
      "${missing[@]}" >/dev/null
  fi
}

# install_python_requirements FILE: pip install -r FILE (relative to the repository) into .venv,
# again only when FILE or a file it includes (-r) changed; the stamp is named after FILE.
install_python_requirements() {
  local stamp="$venv/.${1%.txt}.sha256" want
  want=$(cd "$root" && cat "$1" $(sed -n 's/^-r //p' "$1") | sha256sum | cut -d' ' -f1)
  if [ ! -x "$venv/bin/python" ]; then
    echo "setup: creating the Python venv in .venv"
    python3 -m venv "$venv"
  fi
  if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
    echo "setup: installing the pinned Python packages of $1"
    (cd "$root" && "$venv/bin/python" -m pip install -q --disable-pip-version-check -r "$1")
    echo "$want" >"$stamp"
  fi
}

# download_checked URL SHA256: the file at URL into .cache/deps under its own name, once (kept
# while its sha256 is right), written under a temporary name and checked before it is kept.
download_checked() {
  local name=${1##*/} archive got
  archive="$deps/$name"
  [ "$(sha256sum "$archive" 2>/dev/null | cut -d' ' -f1)" = "$2" ] && return 0
  local host=${1#*://}
  echo "setup: downloading $name from ${host%%/*} into .cache/deps"
  mkdir -p "$deps"
  python3 -c '
import shutil, sys, urllib.request
with urllib.request.urlopen(sys.argv[1], timeout=120) as response, open(sys.argv[2], "wb") as out:
    shutil.copyfileobj(response, out)
' "$1" "$archive.part"
  got=$(sha256sum "$archive.part" | cut -d' ' -f1)
  if [ "$got" != "$2" ]; then
    rm -f "$archive.part"
    echo "setup: $name has sha256 $got, expected $2" >&2
    exit 1
  fi
  mv "$archive.part" "$archive"
}

# download_debian_sources POOL_PATH SHA256 [POOL_PATH SHA256 ...]: tarballs of Debian source
# packages from deb.debian.org's pool.
download_debian_sources() {
  while (($#)); do
    download_checked "http://deb.debian.org/debian/pool/main/$1" "$2"
    shift 2
  done
}

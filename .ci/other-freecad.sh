#!/usr/bin/env bash
# Runs the test suite on the *other* supported FreeCAD, in a Debian root made
# with debootstrap: FreeCAD 1.0 (Debian 13) on a Debian 12 machine, FreeCAD
# 0.20 (Debian 12) on a Debian 13 machine. The root is kept between runs.
#   bash .ci/other-freecad.sh [pytest args]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
. /etc/os-release
case "${VERSION_CODENAME:-}" in
  bookworm) other=trixie ;;
  trixie) other=bookworm ;;
  *) echo "other-freecad: unknown Debian release '${VERSION_CODENAME:-}'" >&2; exit 2 ;;
esac
root=${GEARWB_OTHER_ROOT:-/var/cache/gearwb/$other}
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"

# the machine's own Debian mirror, as its apt sources name it
mirror=$(sed -n 's/^URIs: *\([^ ]*\/debian\)\/\{0,1\}$/\1/p' /etc/apt/sources.list.d/*.sources 2>/dev/null | head -n1)
[ -n "$mirror" ] || mirror=$(awk '$1 == "deb" && $2 ~ /\/debian\/?$/ {print $2; exit}' /etc/apt/sources.list 2>/dev/null)

packages="freecad-python3 python3-pytest python3-hypothesis python3-numpy python3-matplotlib freecad xvfb xauth"
if [ ! -x "$root/usr/bin/apt-get" ]; then
  command -v debootstrap >/dev/null || {
    $sudo apt-get update -q >&2
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends debootstrap >&2
  }
  echo "other-freecad: making a Debian $other root in $root" >&2
  $sudo mkdir -p "$root"
  $sudo debootstrap --variant=minbase "$other" "$root" ${mirror:+"$mirror"} >&2
fi
if ! $sudo chroot "$root" dpkg-query -W $packages >/dev/null 2>&1; then
  $sudo chroot "$root" apt-get update -q >&2
  $sudo chroot "$root" env DEBIAN_FRONTEND=noninteractive \
    apt-get install -y -q --no-install-recommends $packages >&2
fi

# the project, copied in afresh (no mounts needed), and /proc for FreeCAD
$sudo rm -rf "$root/gearwb"
$sudo mkdir -p "$root/gearwb"
(cd "$here" && git ls-files -z --cached --others --exclude-standard | $sudo xargs -0 cp --parents -t "$root/gearwb")
[ -r "$root/proc/self/status" ] || $sudo mount -t proc proc "$root/proc" 2>/dev/null || true
[ -d "$root/dev/pts" ] && { mountpoint -q "$root/dev" || $sudo mount --bind /dev "$root/dev" 2>/dev/null || true; }
set +e
$sudo chroot "$root" env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 CI="${CI:-}" \
  bash /gearwb/run.sh test-here "$@"
code=$?
set -e
mountpoint -q "$root/dev" && $sudo umount "$root/dev" 2>/dev/null
mountpoint -q "$root/proc" && $sudo umount "$root/proc" 2>/dev/null
exit $code

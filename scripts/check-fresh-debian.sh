#!/usr/bin/env bash
# Repeats the fresh-machine check of doc/fresh-machine.md: a minimal Debian 12 root made with
# debootstrap, a clean clone of the repository (committed files only) in /root/crowdwalk, and the
# README's two commands run there as root: `./quickstart.sh test`, then `./quickstart.sh demo`.
# Not run by CI (it needs root, debootstrap and the Debian mirror, and takes a while).
#
#   scripts/check-fresh-debian.sh [ROOT]      ROOT defaults to /work/fresh-root (outside the repo)
#
# The first run makes ROOT.pristine.tar (the untouched debootstrap result); every run starts from
# it again, so packages installed by an earlier check do not hide a missing one. Delete the tar
# to debootstrap anew. Logs and timings go to ROOT.logs/.
# Environment: CROWDWALK_REPO (default: this repository), CROWDWALK_MIRROR (default: the first
# Debian URI in /etc/apt/sources.list*), CROWDWALK_STEPS (default: "test demo").
set -euo pipefail
root=${1:-/work/fresh-root}
repo=${CROWDWALK_REPO:-$(cd "$(dirname "$0")/.." && pwd)}
steps=${CROWDWALK_STEPS:-test demo}
pristine="$root.pristine.tar"
logs="$root.logs"

[ "$(id -u)" -eq 0 ] || { echo "check-fresh-debian: run as root" >&2; exit 1; }
case "$(cd "$(dirname "$root")" && pwd)/" in
  "$repo"/*) echo "check-fresh-debian: ROOT must be outside the repository" >&2; exit 1;;
esac

mirror=${CROWDWALK_MIRROR:-$(grep -rhoE '(URIs:|^deb) +https?://[^ ]*/debian/?( |$)' /etc/apt/sources.list /etc/apt/sources.list.d/ 2>/dev/null \
                             | grep -oE 'https?://[^ ]*' | head -n1 || true)}
mirror=${mirror:-http://deb.debian.org/debian}
mirror=${mirror%/}

if [ ! -f "$pristine" ]; then
  command -v debootstrap >/dev/null || { apt-get update -qq && apt-get install -y -qq debootstrap >/dev/null; }
  rm -rf "$root"
  echo "== debootstrap --variant=minbase bookworm $root $mirror"
  debootstrap --variant=minbase bookworm "$root" "$mirror"
  # What a fresh Debian 12 installation lists: the release, its updates and security.
  cat > "$root/etc/apt/sources.list" <<EOF
deb $mirror bookworm main
deb $mirror bookworm-updates main
deb ${mirror}-security bookworm-security main
EOF
  tar -C "$root" -cf "$pristine" .
fi

mounted=()
cleanup() {
  local i
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do umount -l "${mounted[i]}" 2>/dev/null || true; done
}
trap cleanup EXIT
for m in proc sys dev/pts dev; do
  if mountpoint -q "$root/$m" 2>/dev/null; then umount -l "$root/$m"; fi
done
rm -rf "$root"
mkdir -p "$root" "$logs"
tar -C "$root" -xf "$pristine"
cp /etc/resolv.conf "$root/etc/resolv.conf"

echo "== git clone $repo $root/root/crowdwalk (committed files only: $(git -C "$repo" rev-parse --short HEAD))"
git clone -q "$repo" "$root/root/crowdwalk"

mount -t proc proc "$root/proc"; mounted+=("$root/proc")
mount --bind /dev "$root/dev"; mounted+=("$root/dev")
mount -t devpts devpts "$root/dev/pts" -o newinstance,ptmxmode=0666 2>/dev/null && mounted+=("$root/dev/pts") || true

for d in "$root/work/shared" "$root/root/shared"; do
  [ ! -e "$d" ] || { echo "check-fresh-debian: $d exists; the check must run without shared data" >&2; exit 1; }
done

status=0
summary="$logs/summary.txt"
: > "$summary"
for step in $steps; do
  log="$logs/$step.log"
  echo "== chroot: ./quickstart.sh $step (log: $log)"
  start=$(date +%s)
  rc=0
  chroot "$root" /usr/bin/env -i HOME=/root TERM=dumb LANG=C.UTF-8 \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    /bin/bash -c "cd /root/crowdwalk && ./quickstart.sh $step" > "$log" 2>&1 || rc=$?
  secs=$(( $(date +%s) - start ))
  echo "quickstart.sh $step: exit $rc, ${secs} s" | tee -a "$summary"
  tail -n 15 "$log"
  [ "$rc" -eq 0 ] || status=1
done
grep -hE 'tests passed|Total Test time|installing missing|\*\*\*Skipped|== skipped' "$logs"/*.log | tee -a "$summary" || true
exit $status

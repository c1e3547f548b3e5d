#!/usr/bin/env bash
# Make the Debian bookworm base image from Debian's own packages, for machines where
# `docker pull debian:bookworm-slim` cannot reach an image registry (docker/build.sh calls it
# then). Needs root, debootstrap and a reachable Debian mirror (the one apt uses here).
#
#   docker/base-image.sh [IMAGE]        # default IMAGE: sumo-rl-drive-base:bookworm
#
# Environment: DEBIAN_MIRROR (default: the first Debian URI of this machine's apt sources, else
# http://deb.debian.org/debian).
set -euo pipefail

IMAGE=${1:-sumo-rl-drive-base:bookworm}
if [ -z "${DEBIAN_MIRROR:-}" ]; then
    DEBIAN_MIRROR=$(grep -hoE '^(URIs:|deb) +http[^ ]*/debian/?( |$)' \
        /etc/apt/sources.list.d/*.sources /etc/apt/sources.list 2>/dev/null \
        | head -n1 | awk '{print $2}' || true)
    DEBIAN_MIRROR=${DEBIAN_MIRROR:-http://deb.debian.org/debian}
fi
command -v debootstrap >/dev/null || { echo "error: debootstrap is missing (apt-get install debootstrap)" >&2; exit 1; }
[ "$(id -u)" -eq 0 ] || { echo "error: debootstrap needs root" >&2; exit 1; }

root=$(mktemp -d /var/tmp/bookworm-rootfs.XXXXXX)
trap 'rm -rf "$root"' EXIT
chmod 755 "$root"  # it becomes the image's /: mktemp's 700 would lock out every other user
echo "debootstrap bookworm from $DEBIAN_MIRROR into $root"
debootstrap --variant=minbase bookworm "$root" "$DEBIAN_MIRROR"
cat > "$root/etc/apt/sources.list" <<SOURCES
deb $DEBIAN_MIRROR bookworm main
deb $DEBIAN_MIRROR bookworm-updates main
deb ${DEBIAN_MIRROR%/debian*}/debian-security bookworm-security main
SOURCES
# what debian:bookworm-slim leaves out as well: package lists, caches, docs, man pages
chroot "$root" apt-get clean
find "$root"/var/lib/apt/lists -maxdepth 1 -type f -delete
rm -rf "$root"/var/cache/apt/*.bin "$root"/usr/share/doc/* \
    "$root"/usr/share/man/* "$root"/usr/share/info/* "$root"/tmp/* "$root"/var/log/*.log
tar --numeric-owner -C "$root" -c . | docker import \
    --change 'CMD ["bash"]' --change 'ENV LANG=C.UTF-8' - "$IMAGE"
echo "base image: $IMAGE"

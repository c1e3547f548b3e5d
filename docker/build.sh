#!/usr/bin/env bash
# Build the Docker image (`make docker`). What it takes care of, so that the same command works
# on a workstation and on machines that reach no image registry:
#   - the base image: BASE_IMAGE if present or pullable, otherwise one made from Debian's
#     packages by docker/base-image.sh (debootstrap + docker import);
#   - pip's CA bundle: the `cert` of `pip config list` (if any) goes in as the build secret
#     pip_cert (it never lands in a layer);
#   - torch's CPU build: copied into docker/wheels/ from this machine's wheel folder (pip's
#     `find-links`), or taken from TORCH_INDEX; PIP_OFFLINE=1 downloads every dependency into
#     docker/wheels/ first and builds with no index at all;
#   - a docker CLI that runs BuildKit builds (buildx, or a client older than 23 with
#     DOCKER_BUILDKIT=1).
#
# Environment: IMAGE (sumo-rl-drive:latest), BASE_IMAGE (debian:bookworm-slim), TORCH_VARIANT
# (cpu | cuda), TORCH_INDEX, PIP_OFFLINE (0 | 1), EXTRAS (plots), PYTHON (python3, for
# `pip config` and downloads), DOCKER (the docker CLI).
set -euo pipefail
cd "$(dirname "$0")/.."

IMAGE=${IMAGE:-sumo-rl-drive:latest}
BASE_IMAGE=${BASE_IMAGE:-debian:bookworm-slim}
LOCAL_BASE=sumo-rl-drive-base:bookworm
TORCH_VARIANT=${TORCH_VARIANT:-cpu}
TORCH_INDEX=${TORCH_INDEX:-}
PIP_OFFLINE=${PIP_OFFLINE:-0}
EXTRAS=${EXTRAS-plots}
PYTHON=${PYTHON:-python3}

# --- a docker CLI that can run a BuildKit build -------------------------------------------
build_cmd=()
for cli in ${DOCKER:-$(type -ap docker | awk '!seen[$0]++')}; do
    if "$cli" buildx version >/dev/null 2>&1; then
        build_cmd=("$cli" buildx build --load)
        break
    fi
    major=$("$cli" version --format '{{.Client.Version}}' 2>/dev/null | cut -d. -f1 || true)
    if [[ "$major" =~ ^[0-9]+$ ]] && [ "$major" -lt 23 ]; then
        build_cmd=(env DOCKER_BUILDKIT=1 "$cli" build)
        break
    fi
done
if [ ${#build_cmd[@]} -eq 0 ]; then
    echo "error: no docker CLI with BuildKit found (install docker buildx, or set DOCKER)" >&2
    exit 1
fi
docker=${build_cmd[0]}
[ "$docker" = env ] && docker=${build_cmd[2]}
"$docker" info >/dev/null 2>&1 || {
    echo "error: no Docker daemon answers ($docker info); start one (dockerd) first" >&2
    exit 1
}

# --- the base image ---------------------------------------------------------------------------
if ! "$docker" image inspect "$BASE_IMAGE" >/dev/null 2>&1; then
    if ! timeout 120 "$docker" pull "$BASE_IMAGE"; then
        echo "docker pull $BASE_IMAGE failed: using a base image made from Debian's packages"
        "$docker" image inspect "$LOCAL_BASE" >/dev/null 2>&1 || docker/base-image.sh "$LOCAL_BASE"
        BASE_IMAGE=$LOCAL_BASE
    fi
fi

# --- pip's CA bundle --------------------------------------------------------------------------
secret=()
cert=$("$PYTHON" -m pip config list 2>/dev/null | sed -n "s/^[^=]*\.cert='\(.*\)'$/\1/p" | tail -n1)
cert=${PIP_CERT:-$cert}
if [ -n "$cert" ] && [ -s "$cert" ]; then
    secret=(--secret "id=pip_cert,src=$cert")
fi

# --- the wheel folder -------------------------------------------------------------------------
mkdir -p docker/wheels
torch_version=$(sed -n 's/^torch==\([^+ ]*\).*/\1/p' requirements.lock)
if [ "$PIP_OFFLINE" = 1 ]; then
    echo "downloading every dependency into docker/wheels/ (offline build)"
    "$PYTHON" -m pip download --quiet -c requirements.lock -d docker/wheels \
        ".${EXTRAS:+[$EXTRAS]}" pip setuptools torch
    rm -f docker/wheels/sumo_rl_drive-*
elif [ "$TORCH_VARIANT" = cpu ] && [ -z "$TORCH_INDEX" ]; then
    links=$("$PYTHON" -m pip config list 2>/dev/null | sed -n "s/^[^=]*\.find-links='\(.*\)'$/\1/p")
    found=""
    for dir in ${PIP_FIND_LINKS:-} $links; do
        for whl in "$dir"/torch-"$torch_version"+cpu-cp311-*.whl; do
            [ -f "$whl" ] || continue
            [ -f "docker/wheels/$(basename "$whl")" ] \
                || ln "$whl" docker/wheels/ 2>/dev/null || cp "$whl" docker/wheels/
            found=$whl
        done
    done
    if [ -z "$found" ] && ! ls docker/wheels/torch-"$torch_version"+cpu-*.whl >/dev/null 2>&1; then
        echo "error: no torch-$torch_version+cpu wheel in pip's find-links ($links) or" \
            "docker/wheels/; set TORCH_INDEX to an index with torch's CPU build" >&2
        exit 1
    fi
fi

echo "building $IMAGE from $BASE_IMAGE (torch $TORCH_VARIANT, extras '${EXTRAS}')"
start=$(date +%s)
"${build_cmd[@]}" --progress=plain -t "$IMAGE" \
    --build-arg "BASE_IMAGE=$BASE_IMAGE" \
    --build-arg "TORCH_VARIANT=$TORCH_VARIANT" \
    --build-arg "TORCH_INDEX=$TORCH_INDEX" \
    --build-arg "PIP_OFFLINE=$PIP_OFFLINE" \
    --build-arg "EXTRAS=$EXTRAS" \
    "${secret[@]}" .
size=$("$docker" image inspect "$IMAGE" --format '{{.Size}}')
echo "built $IMAGE in $(( $(date +%s) - start )) s: $(( size / 1000000 )) MB"

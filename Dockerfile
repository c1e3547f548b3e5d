# The image that runs experiments: Debian bookworm, Python 3.11, the package (non-editable) with
# its dependencies at requirements.lock's versions, torch's CPU build, numba's kernels compiled in.
# (libsumo and eclipse-sumo each vendor the same 230 MB of libraries: hard links keep one copy.)
#
#   make docker                                   # docker/build.sh: base image, CA, wheels
#   docker run --rm --user "$(id -u):$(id -g)" -v "$PWD/runs:/runs" sumo-rl-drive train --steps 2000
#
# Build arguments:
#   BASE_IMAGE     a Debian bookworm image (docker/base-image.sh makes one where none can be pulled)
#   TORCH_VARIANT  cpu (default) | cuda (untested: see the README's Docker section)
#   TORCH_INDEX    an extra package index for torch (for instance PyTorch's CPU wheel index);
#                  empty: the default index and the wheel folder below
#   PIP_OFFLINE    1: install from the wheel folder only (no index at all)
#   EXTRAS         the package's extras (default plots: reports; add video for record's mp4s,
#                  scale for a Ray worker image)
# Build context: docker/wheels/ (filled by docker/build.sh; may hold none) is a folder of wheels
# pip looks in first: torch's CPU build from this machine's wheel folder, or, for an offline
# build, every dependency. A CA bundle for pip (the `cert` of `pip config list`) comes in as the
# build secret `pip_cert` and never lands in a layer.
# Needs BuildKit (DOCKER_BUILDKIT=1; the default with buildx) for RUN --mount.

ARG BASE_IMAGE=debian:bookworm-slim

FROM ${BASE_IMAGE} AS python
ENV LANG=C.UTF-8 \
    DEBIAN_FRONTEND=noninteractive \
    PIP_DISABLE_PIP_VERSION_CHECK=1 \
    PIP_NO_CACHE_DIR=1 \
    PYTHONUNBUFFERED=1
# libsumo's wheel links the X11 and GL client libraries (for SUMO's GUI, which never opens here).
# libgl1 would pull Mesa's drivers (≈ 200 MB, LLVM included) through libglx0's dependency on
# libglx-mesa0; an empty package that provides libglx-mesa0 keeps them out (libGL.so.1 loads
# without a GLX vendor; it would only need one to open a display).
RUN apt-get update \
    && mkdir -p /tmp/glx/DEBIAN \
    && printf '%s\n' 'Package: sumo-rl-drive-no-glx-vendor' 'Version: 1.0' 'Architecture: all' \
        'Maintainer: sumo-rl-drive' 'Provides: libglx-mesa0' \
        'Description: no GLX vendor (nothing here opens a display)' > /tmp/glx/DEBIAN/control \
    && dpkg-deb --build /tmp/glx /tmp/no-glx-vendor.deb >/dev/null \
    && dpkg -i /tmp/no-glx-vendor.deb \
    && apt-get install -y --no-install-recommends python3 python3-venv ca-certificates \
        libx11-6 libxext6 libxrender1 libgl1 libatomic1 \
    && rm -rf /var/lib/apt/lists/* /tmp/glx /tmp/no-glx-vendor.deb \
    && python3 -c 'import sys; assert sys.version_info[:2] == (3, 11), sys.version' \
    && python3 -m venv /opt/venv
ENV PATH=/opt/venv/bin:$PATH

# The wheel, built from the sources (the data folders are copied into it through the symlinks).
FROM python AS wheel
ARG PIP_OFFLINE=0
WORKDIR /src
COPY pyproject.toml README.md requirements.lock ./
COPY sumo_rl_drive sumo_rl_drive
COPY scenarios scenarios
COPY networks networks
COPY train train
COPY models models
RUN --mount=type=secret,id=pip_cert \
    --mount=type=bind,source=docker/wheels,target=/wheels \
    if [ -s /run/secrets/pip_cert ]; then export PIP_CERT=/run/secrets/pip_cert; fi \
    && if [ "$PIP_OFFLINE" = 1 ]; then export PIP_NO_INDEX=1 PIP_FIND_LINKS=/wheels; fi \
    && pip install -c requirements.lock pip setuptools \
    && pip wheel --no-deps --no-build-isolation -w /dist .

FROM python AS runtime
ARG TORCH_VARIANT=cpu
ARG TORCH_INDEX=
ARG PIP_OFFLINE=0
ARG EXTRAS=plots
COPY requirements.lock /opt/sumo-rl-drive/requirements.lock
# pip and setuptools at the lock's versions, then torch alone: the CPU build from the wheel folder
# or TORCH_INDEX; the cuda variant takes the default index's build of the same version (with its
# CUDA libraries: the lock without its torch line). Then the package and everything else, each at
# the lock's version.
RUN --mount=type=secret,id=pip_cert \
    --mount=type=bind,source=docker/wheels,target=/wheels \
    --mount=type=bind,from=wheel,source=/dist,target=/dist \
    set -e; \
    if [ -s /run/secrets/pip_cert ]; then export PIP_CERT=/run/secrets/pip_cert; fi; \
    lock=/opt/sumo-rl-drive/requirements.lock; \
    torch_version=$(sed -n 's/^torch==\([^+ ]*\).*/\1/p' "$lock"); \
    set -- --find-links /wheels; \
    if [ "$PIP_OFFLINE" = 1 ]; then set -- "$@" --no-index; fi; \
    if [ -n "$TORCH_INDEX" ]; then set -- "$@" --extra-index-url "$TORCH_INDEX"; fi; \
    pip install "$@" -c "$lock" pip setuptools; \
    case "$TORCH_VARIANT" in \
      cpu) pip install "$@" -c "$lock" torch \
           && python -c 'import torch, sys; sys.exit(torch.version.cuda is not None)' \
           || { echo "error: no CPU build of torch (docker/wheels/ or TORCH_INDEX)" >&2; exit 1; } ;; \
      cuda) grep -v '^torch==' "$lock" > /tmp/lock.txt && lock=/tmp/lock.txt \
           && pip install ${TORCH_INDEX:+--index-url "$TORCH_INDEX"} "torch==$torch_version" ;; \
      *) echo "error: TORCH_VARIANT must be cpu or cuda, got $TORCH_VARIANT" >&2; exit 1 ;; \
    esac; \
    set -- "$@" -c "$lock"; \
    wheel=$(ls /dist/sumo_rl_drive-*.whl); \
    pip install "$@" "$wheel${EXTRAS:+[$EXTRAS]}"; \
    pip check; \
    site=/opt/venv/lib/python3.11/site-packages; \
    hardlink --ignore-time "$site/libsumo.libs" "$site/eclipse_sumo.libs"

# A non-root user; any other uid (docker run --user "$(id -u):$(id -g)") works as well: the
# numba cache and HOME are writable by all, the results go to the /runs volume.
RUN useradd --create-home --uid 1000 --shell /bin/bash app \
    && mkdir -p /runs /opt/numba-cache \
    && chown app:app /runs /opt/numba-cache \
    && chmod 1777 /home/app
ENV HOME=/home/app \
    NUMBA_CACHE_DIR=/opt/numba-cache \
    MPLCONFIGDIR=/tmp/matplotlib \
    PYTHONDONTWRITEBYTECODE=1
USER app
# numba's kernels, compiled once here for the argument types every task passes; the cache is
# then opened to every uid (a container started with another --user loads it, compiles nothing)
RUN python -m sumo_rl_drive.tools.warmup --steps 20 \
    && chmod -R a+rwX /opt/numba-cache \
    && sumo-rl-drive --help > /dev/null

# `runs/` in the working folder / is the volume: train, study and report default to it.
WORKDIR /
VOLUME ["/runs"]
ENTRYPOINT ["sumo-rl-drive"]
CMD ["train", "--steps", "2000", "--eval-every", "1000", "--eval-episodes", "2", "--resume"]

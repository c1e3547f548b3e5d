#!/usr/bin/env bash
# `make docker-smoke`: the image runs the main job, a study and a report, as the calling user, and
# the results land on the host. Runs (each a fresh container, --network none):
#   train --steps 2000 --threads 1           -> runs/LaneKeeping-v0/sac/seed0/ finished
#   study train/studies/smoke.yaml --workers 2   -> its 8 runs finished (runs/<task>/<algo>/)
#   report /runs                              -> runs/report/report.md and figures/
# and checks that numba compiled nothing in the containers (the kernels come from the image)
# and that every file under runs/ belongs to the calling user.
#
# Environment: IMAGE (sumo-rl-drive:latest), SMOKE_DIR (default: a new folder under /tmp).
set -euo pipefail
IMAGE=${IMAGE:-sumo-rl-drive:latest}
out=${SMOKE_DIR:-$(mktemp -d "${TMPDIR:-/tmp}/sumo-rl-drive-smoke.XXXXXX")}
runs=$out/runs
mkdir -p "$runs"
uid=$(id -u)
gid=$(id -g)
fail() { echo "docker-smoke FAILED: $*" >&2; exit 1; }
run() {  # run CMD... in the image as the calling user, logging to $out/<first word>.log
    local log=$out/$1.log
    echo "+ docker run $IMAGE $*" | tee "$log"
    docker run --rm --init --network none --user "$uid:$gid" -e NUMBA_DEBUG_CACHE=1 \
        -v "$runs:/runs" "$IMAGE" "$@" 2>&1 | tee -a "$log"
    return "${PIPESTATUS[0]}"
}
finished() {  # the run folder holds a finished run of $2 steps
    python3 - "$1" "$2" <<'EOF' || fail "$1 is not a finished run of $2 steps"
import json, sys
from pathlib import Path
folder, steps = Path(sys.argv[1]), int(sys.argv[2])
result = json.loads((folder / "result.json").read_text())
assert (folder / "model.zip").is_file() and (folder / "evaluations.csv").is_file()
assert result["steps"] == steps, (result["steps"], steps)
EOF
}
# (with Docker's vfs storage driver every container start copies the whole image: minutes)
echo "image $IMAGE: $(docker image inspect "$IMAGE" --format '{{.Size}}' | awk '{printf "%.0f MB", $1 / 1e6}'); results in $runs"

start=$(date +%s)
# one torch thread, as the study's runs have (resources.cpus: 1): on the busy 2-core machine two
# OpenMP threads made each small SAC update 30-60x slower (the image is not the cause: the
# same happens outside it)
run train --steps 2000 --threads 1 || fail "train exited $?"
finished "$runs/LaneKeeping-v0/sac/seed0" 2000
echo "train: $(( $(date +%s) - start )) s"

start=$(date +%s)
run study train/studies/smoke.yaml --workers 2 || fail "study exited $?"
for task_steps in CruiseControl-v0:2000 LaneKeepingPixels-v0:1000; do
    for algo in sac dqn; do
        for seed in 0 1; do
            finished "$runs/${task_steps%%:*}/$algo/seed$seed" "${task_steps##*:}"
        done
    done
done
echo "study: $(( $(date +%s) - start )) s"

start=$(date +%s)
run report /runs || fail "report exited $?"
[ -s "$runs/report/report.md" ] || fail "no report at runs/report/report.md"
for task in LaneKeeping-v0 CruiseControl-v0 LaneKeepingPixels-v0; do
    grep -q "$task" "$runs/report/report.md" || fail "the report leaves out $task"
    [ -s "$runs/report/figures/${task}_learning_steps.png" ] || fail "no learning curve of $task"
done
echo "report: $(( $(date +%s) - start )) s"

# the containers' output and the study runs' own logs (each run is a process of its own)
if grep -h "\[cache\] data saved" "$out"/*.log "$runs"/*/*/seed*.log; then
    fail "numba compiled kernels in a container (above); the image should carry them"
fi
grep -q "\[cache\] data loaded" "$out/train.log" || fail "numba loaded no cached kernel"
grep -q "\[cache\] data loaded" "$runs/CruiseControl-v0/sac/seed0.log" \
    || fail "a study run loaded no cached kernel"
others=$(find "$runs" \( ! -uid "$uid" -o ! -gid "$gid" \) | head -n 5)
[ -z "$others" ] || fail "files not owned by $uid:$gid: $others"
echo "docker-smoke passed: $(find "$runs" -type f | wc -l) files under $runs, all owned by $uid:$gid"

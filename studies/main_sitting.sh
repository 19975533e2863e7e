#!/usr/bin/env bash
# One sitting of the main study on a fresh or a surviving machine (docs/results/main/README.md, "Sittings").
#
#   bash studies/main_sitting.sh 'iddqn-1.0__s2 iddqn-0.5__s2' 'ddqn__s2 dqfd__s2'    # two training runners
#   bash studies/main_sitting.sh --decay iddqn-decay__s2                              # one iddqn-decay cell, both cores
#
# With no argument it only makes the machine ready. Run from the repository's main checkout. It makes what is missing (the virtual environment ../venv, the
# pre-registration's worktree ../wt-study at 3a5b849, the EPM-memory worktree ../wt-study-epm), then starts each
# runner in its own session (a terminal's Ctrl-C or hang-up reaches none of them), logging to ../main-run-CELL.log
# (CELL its first cell), exporting every complete cell into docs/results/main/cells/ of this checkout (commit them as
# they come). Stop the runners with `kill -INT -- -PGID` (the PGIDs are printed): training writes its checkpoint, and
# the same command resumes it on the same machine. A runner that is stopped writes ../main-out/.stop, so every runner
# on that --out stops with it (docs/study.md): stop them all at once, at the end of a sitting. Cells already exported
# are skipped.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
top=$(dirname "$here")
prereg=3a5b849
venv=$top/venv
if [ ! -x "$venv/bin/python" ]; then
    python3.11 -m venv "$venv"
    "$venv/bin/pip" install -q torch==2.13.0
    "$venv/bin/pip" install -q -e "$here[test]"
    "$venv/bin/pip" uninstall -q -y iddqn-sumo  # each worktree runs its own code (PYTHONPATH), never this one
fi
[ -d "$top/wt-study" ] || git -C "$here" worktree add --detach "$top/wt-study" "$prereg"
if [ ! -d "$top/wt-study-epm" ]; then
    git -C "$here" worktree add -b study-epm-mem "$top/wt-study-epm" "$prereg"
    git -C "$top/wt-study-epm" cherry-pick 8db3710 2f69a76 66496de 35687d4
fi
start() {  # start TREE LOG EXTRA CELLS...
    local tree=$1 log=$2 extra=$3
    shift 3
    (cd "$tree" && PYTHONPATH="$tree" OMP_NUM_THREADS=1 setsid nohup "$venv/bin/python" -m iddqn_sumo.study run \
        studies/main.toml --out "$top/main-out" --jobs 1 $extra --export "$here/docs/results/main" --cells "$@" \
        >> "$log" 2>&1 < /dev/null &) > /dev/null 2>&1  # the background subshell holds no caller output
    sleep 2
    echo "runner on $* -> $log, PGID $(pgrep -f -o -- "--cells $*" || echo '?')"
}
if [ "${1:-}" = "--decay" ]; then
    shift
    [ $# -ge 1 ] || { echo "usage: $0 --decay iddqn-decay__sN" >&2; exit 2; }
    start "$top/wt-study-epm" "$top/main-run-$1.log" "--stage-jobs 2" "$@"
    exit 0
fi
for cells in "$@"; do
    # one log per runner, named by its first cell (a later sitting's runner on the same machine gets its own)
    # shellcheck disable=SC2086  # one runner's cells, split into arguments
    start "$top/wt-study" "$top/main-run-${cells%% *}.log" "" $cells
done

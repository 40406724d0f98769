# Sourced by the scripts that run throw-away daemons for tests (sshd_local.sh,
# slurm_single_node.sh): their `start|stop DIR` arguments, their skip and fail exits, and
# stopping daemons by pid file. The sourcing script sets DAEMONS_NAME (its messages' prefix).
# After sourcing: $action, $dir (absolute, created).

action=${1:-}
dir=${2:-}
if [ -z "$action" ] || [ -z "$dir" ]; then
  echo "usage: $0 start|stop DIR" >&2
  exit 2
fi
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)

# Exit 77: the caller skips its test (CTest's skip code); exit 1: the set-up failed.
skip() { echo "$DAEMONS_NAME: $*" >&2; exit 77; }
fail() { echo "$DAEMONS_NAME: $*" >&2; exit 1; }

# Stops the daemons of the given pid files: SIGTERM to all, then waits (up to 10 s) for each.
stop_daemons() {
  local pids=() pidfile pid
  for pidfile in "$@"; do
    [ -f "$pidfile" ] || continue
    pid=$(cat "$pidfile")
    if [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null; then
      kill "$pid" 2>/dev/null && pids+=("$pid")
    fi
    rm -f "$pidfile"
  done
  for pid in "${pids[@]}"; do
    for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  done
}

#!/usr/bin/env bash
# Mutation check of the unit suite: realistic one-line bugs, each applied alone to a scratch
# copy of the tree, rebuilt (only what it touches, and only the unit suite's programs), and run
# against `ctest -L unit`. A mutant
# is killed when a unit test fails, survived when they all pass. Exit 1 if any survives (or
# does not apply or build), 0 when every mutant is killed.
#
#   scripts/mutants.sh [WORK_DIR]        default build-mutants/ (a copy in src/, its build in src/build/)
#   MUTANTS="abs-accel-margin keep-worse-polish" scripts/mutants.sh    only these (a name no
#                                        mutant has is an error)
#   MUTANTS_FILE=my-mutants.txt scripts/mutants.sh    the mutants of that file instead of the list
#                                        below (format in scripts/mutants_file.py: blocks of
#                                        `name:`, `file:`, `from:`, `to:` lines, the values
#                                        verbatim code text; a malformed entry stops the run
#                                        before any build, naming FILE:LINE)
#   MUTANTS_DRY_RUN=1 scripts/mutants.sh    only check that each mutant applies (no copy, no build)
#   JOBS=2 scripts/mutants.sh            build and test parallelism (default: nproc)
#   CMAKE_FLAGS="-DOVERTAKE_WERROR=ON" scripts/mutants.sh    extra flags for the copy's configure
#                                        (`make mutants` passes its CMAKE_FLAGS): the same flags
#                                        as the checkout's build give ccache hits on its objects
#
# The source tree is never written: the copy (tracked files of the working tree, mtimes kept)
# is refreshed at the start of every run, and a mutated file is restored in the copy on any
# exit (success, failure, Ctrl-C). Each mutant names its file, the exact text to replace
# (which must occur exactly once: a mutant that does not apply is an error, never a kill),
# and the replacement.
set -euo pipefail

ROOT=$(git -C "$(dirname "$0")/.." rev-parse --show-toplevel)
WORK=$(realpath -m "${1:-$ROOT/build-mutants}")
SRC="$WORK/src"
BUILD="$SRC/build"  # the layout of a checkout's build/, so that ccache hits across worktrees
JOBS=${JOBS:-$(nproc)}
# For a copy configured before cmake/ccache.cmake, whose launcher is a plain `ccache`.
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(dirname "$ROOT")}

# --- The mutants: name, file, exact text, replacement -------------------------------------
NAMES=() FILES=() FROMS=() TOS=()
mutant() { NAMES+=("$1") FILES+=("$2") FROMS+=("$3") TOS+=("$4"); }

# (a) the acceleration margin Ma |Δv̂| / (A_max Ts) loses its absolute value
mutant abs-accel-margin formulation/instance.cc \
  'std::abs(v - veh.v[j - 1])' '(v - veh.v[j - 1])'
# (b) vehicles behind the CAV when it leaves its lane count as ahead, so as passed
mutant passed-from-behind sim/events.cc \
  '!p.opposite && f.S(p.x) > f.S(v.x)) a.ahead_at_start' '!p.opposite) a.ahead_at_start'
# (c) the rounding pipeline keeps the worse of two polished plans
mutant keep-worse-polish solvers/rounding/polish.cc \
  '!(polished.objective < objective_)' '!(polished.objective > objective_)'
# (d) bnb: a 1000x looser pruning gap (the default relative gap, shared with enum)
mutant loose-relative-gap solvers/search_limits.h \
  'double relative_gap = 1e-6;' 'double relative_gap = 1e-3;'
# (d) bnb: the Lagrangian lane bound with λ_i = 2 γ2 / (U_i - a_i), outside [0, γ2 / (U_i - a_i)]
mutant invalid-lagrangian-bound solvers/bnb/disjunctive_search.cc \
  'lane_weight_[i] = lane_cost / (top - a);' 'lane_weight_[i] = 2 * lane_cost / (top - a);'
# (e) the QP's sibling-cache path keeps the previous solve's right-hand sides
mutant stale-sibling-rhs solvers/qp/dual_active_set.cc \
  'for (int k = 0; k < factorization_.size(); ++k) rhs_(k) = constraints.Rhs(active_[k].ref);' ''
# The feasibility checker: (C4) without the ego-speed term (Ml/v̄) u(j)
mutant checker-no-ego-speed-term formulation/feasibility.cc \
  'if (veh.lane == kOncomingLane) required += instance.EgoSpeedFactor() * u;' ''
# The feasibility checker: (C2) always against u(0) = v0
mutant checker-rate-from-v0 formulation/feasibility.cc \
  '    previous = u;' ''
# The big-M encoding: the "behind" M from the slowest instead of the fastest profile (too small)
mutant big-m-behind-too-small formulation/big_m.cc \
  'veh.s[j] - reachable.s_max[j] - c0' 'veh.s[j] - reachable.s_min[j] - c0'
# Safe distance: the leader's stopping distance v_l²/(2 b_max) doubled
mutant leader-stop-doubled control/safe_distance.cc \
  'v_leader * v_leader / (2 * m.leader_brake)' 'v_leader * v_leader / m.leader_brake'
# Safe distance: the Krauss follower's gap without the (τ b_f)² term
mutant follower-gap-no-tau-term control/safe_distance.cc \
  '(reach * reach - tb * tb - v_leader' '(reach * reach - v_leader'
mutant shield-one-lane-in-change control/safety_shield.cc \
  'if (target_lane != lane) keep_stopping_distance(GapsIn(s, lane));' ''
# Time grids (issue 24): a shared plan's age truncated instead of rounded (one period short at
# Ts = 0.3 on thousands of period pairs), and the V2V delay in periods truncated (0.6 s at 0.2 s)
mutant truncated-plan-age control/shared_plans.cc \
  'static_cast<int>(formulation::WholePeriods(now - plan.time, plan.dt))' 'static_cast<int>((now - plan.time) / plan.dt)'
mutant truncated-v2v-delay control/perception.cc \
  'static_cast<int>(formulation::WholePeriods(s.v2v_delay, period))' 'static_cast<int>(s.v2v_delay / period)'

# A mutants file replaces the list above.
if [[ -n "${MUTANTS_FILE:-}" ]]; then
  parsed=$(mktemp)
  python3 "$ROOT/scripts/mutants_file.py" "$MUTANTS_FILE" "$ROOT" >"$parsed" || { rm -f "$parsed"; exit 2; }
  NAMES=() FILES=() FROMS=() TOS=()
  while IFS= read -r -d '' n && IFS= read -r -d '' f && IFS= read -r -d '' a && IFS= read -r -d '' b; do
    mutant "$n" "$f" "$a" "$b"
  done <"$parsed"
  rm -f "$parsed"
  echo "mutants: ${#NAMES[@]} from $MUTANTS_FILE"
fi
# A name in MUTANTS that no mutant has would otherwise run nothing and pass.
for want in ${MUTANTS:-}; do
  [[ " ${NAMES[*]} " == *" $want "* ]] || { echo "mutants: no mutant named $want (MUTANTS)" >&2; exit 2; }
done

# --- Machinery ----------------------------------------------------------------------------
CURRENT=""  # the copy's file currently mutated (relative path), restored on any exit
MARK="$WORK/mutated"  # names that file while it is mutated, in case this script is SIGKILLed
restore() {
  if [[ -n "$CURRENT" && -f "$SRC/$CURRENT.unmutated" ]]; then
    mv -f "$SRC/$CURRENT.unmutated" "$SRC/$CURRENT"
    # Newer than the objects the mutant built, so that the next build recompiles it (ccache hit).
    touch "$SRC/$CURRENT"
  fi
  CURRENT=""
  rm -f "$MARK"
}
trap restore EXIT
trap 'restore; exit 130' INT TERM

# Replaces the one occurrence of FROM in FILE by TO; fails unless FROM occurs exactly once.
apply() {
  python3 - "$1" "$2" "$3" <<'EOF'
import sys
path, old, new = sys.argv[1:]
text = open(path, encoding="utf-8").read()
count = text.count(old)
if count != 1:
    sys.exit(f"expected 1 match, found {count}")
open(path, "w", encoding="utf-8").write(text.replace(old, new))
EOF
}

# Only the programs of the unit suite (the target unit_test_programs, tests/CMakeLists.txt): a
# mutant relinks just those, and the copy never builds the SUMO scene tests, benchmarks or the
# Python module, which `ctest -L unit` does not run.
build() { nice -n 5 cmake --build "$BUILD" -j "$JOBS" --target unit_test_programs >"$WORK/build.log" 2>&1; }
# Runs the unit suite; prints the failed tests' names (empty when all pass); status 1 on a failure.
unit_tests() {
  local out=$WORK/ctest.log
  if (cd "$BUILD" && nice -n 5 ctest -L unit -j "$JOBS" --stop-on-failure >"$out" 2>&1); then return 0; fi
  sed -n '/The following tests FAILED/,$p' "$out" | grep -oE '[0-9]+ - [A-Za-z0-9_]+' | sed 's/^[0-9]* - //' |
    paste -sd' ' -
  return 1
}

selected() { [[ -z "${MUTANTS:-}" ]] || [[ " $MUTANTS " == *" $1 "* ]]; }

# MUTANTS_DRY_RUN=1: only checks that each selected mutant applies to the source tree (its text
# occurs exactly once in its file), without a copy or a build. The unit suite runs it
# (mutants_file_test), so that a change that moves a mutant's text is seen at once, not at the
# next `make mutants`.
if [[ -n "${MUTANTS_DRY_RUN:-}" ]]; then
  for i in "${!NAMES[@]}"; do
    if selected "${NAMES[$i]}"; then printf '%s\0' "${NAMES[$i]}" "${FILES[$i]}" "${FROMS[$i]}"; fi
  done | python3 -c '
import sys
fields = sys.stdin.buffer.read().decode().split("\0")[:-1]
bad = 0
for name, path, old in zip(fields[0::3], fields[1::3], fields[2::3]):
    try:
        count = open(sys.argv[1] + "/" + path, encoding="utf-8").read().count(old)
    except OSError as e:
        count = e.strerror
    print(f"{name:<28} {path:<36} " + ("applies" if count == 1 else f"NOT APPLIED (expected 1 match, found {count})"))
    bad |= count != 1
sys.exit(bad)' "$ROOT"
  exit
fi

start=$(date +%s)
mkdir -p "$SRC"
# The copy: every tracked file of the working tree (uncommitted edits included), mtimes kept,
# so that an unchanged file does not rebuild.
(cd "$ROOT" && git ls-files -z --cached --others --exclude-standard | tar --null -T - -cf -) | tar -xf - -C "$SRC"
# A run killed while a file was mutated: the copy now holds the original text with its old mtime,
# older than the mutant's objects; touch it so that it rebuilds.
if [[ -f "$MARK" ]]; then
  left=$(cat "$MARK")
  touch "$SRC/$left"
  rm -f "$MARK" "$SRC/$left.unmutated"
fi
# The copy compiles through ccache when the machine has it (cmake/ccache.cmake, base_dir the
# tree), so that its first build hits the checkout's objects. Configured on every run, so that
# CMAKE_FLAGS apply to a copy configured before.
# shellcheck disable=SC2086  # CMAKE_FLAGS is a list of flags, split at spaces as in the Makefile
cmake -S "$SRC" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DBUILD_BENCHMARKS=OFF ${CMAKE_FLAGS:-} \
  >"$WORK/configure.log" 2>&1 || { echo "mutants: the copy does not configure ($WORK/configure.log)"; exit 2; }
echo "mutants: baseline build and unit suite in $WORK"
build || { echo "mutants: the unmutated tree does not build ($WORK/build.log)"; exit 2; }
if ! failed=$(unit_tests); then
  echo "mutants: the unmutated tree fails its unit tests: $failed"
  exit 2
fi

rows=() bad=0
for i in "${!NAMES[@]}"; do
  name=${NAMES[$i]} file=${FILES[$i]}
  selected "$name" || continue
  t0=$(date +%s)
  cp -p "$SRC/$file" "$SRC/$file.unmutated"
  CURRENT=$file
  echo "$file" >"$MARK"
  if ! why=$(apply "$SRC/$file" "${FROMS[$i]}" "${TOS[$i]}" 2>&1); then
    result="not applied ($why)" killers="" bad=1
  elif ! build; then
    result="does not build" killers="" bad=1
  elif failed=$(unit_tests); then
    result="SURVIVED" killers="" bad=1
  else
    result="killed" killers=$failed
  fi
  restore
  rows+=("$(printf '%-28s %-36s %-10s %5ss  %s' "$name" "$file" "$result" $(($(date +%s) - t0)) "$killers")")
  echo "${rows[-1]}"
done
# The copy's build is left as the last mutant built it: its file is restored and touched, so
# the next run's baseline build recompiles it (a ccache hit) before anything is tested. A
# rebuild here would relink every dependent program once more for nothing.

echo
printf '%-28s %-36s %-10s %6s  %s\n' mutant file result time "killed by"
printf '%s\n' "${rows[@]}"
echo "mutants: ${#rows[@]} run in $(($(date +%s) - start)) s"
exit $bad

#!/usr/bin/env bash
# Installs every Debian package that overtake builds, tests, benchmarks and runs with.
# Idempotent: quiet and fast when everything is already installed.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  git                    # make mutants (the copy of the tree: git ls-files); commit ids in bench and reproduce logs
  clang libclang-rt-14-dev  # clang 14 + its sanitizer and libFuzzer runtimes: make test-sanitize, make fuzz
  llvm                   # llvm-symbolizer: file:line in sanitizer and fuzzer reports
  libeigen3-dev          # dense linear algebra: QP solver, problem data
  libboost-dev           # Boost.Math: exact Student-t quantiles for the report's intervals
  libsuitesparse-dev     # CHOLMOD: the sparse node-QP path (solver.<backend>.qp = "sparse")
  coinor-libipopt-dev    # Ipopt: relaxation of the big-M MIQP (ipopt-round)
  libnlopt-cxx-dev       # NLopt SLSQP: relaxation of the big-M MIQP (nlopt-round)
  sumo                   # SUMO + libsumocpp + netconvert: the traffic simulation; libtracicpp + sumo-gui: --gui
  libbenchmark-dev       # Google Benchmark: latency suite
  libgtest-dev libgmock-dev  # GoogleTest: tests
  libtomlplusplus-dev    # TOML configs
  nlohmann-json3-dev     # JSON instances, solutions, metrics
  libcli11-dev           # the overtake command line
  gnuplot-nox            # figures from CSV
  sumo-tools             # sumolib, plot_trajectories.py: read a run's SUMO outputs (sim.sumo_outputs; tests)
  python3-matplotlib     # plot_trajectories.py's plots (tests)
  xvfb                   # a virtual X display for the --gui test (xvfb-run)
  imagemagick            # reads the --gui test's screenshots (identify, convert)
  python3                # make run / make bench summaries (tables from JSON and CSV)
  python3-dev pybind11-dev   # the Python module `import overtake` (python/): headers and pybind11
  python3-numpy python3-pandas  # its arrays and DataFrames (Solution.u, load_run, load_sweep)
  python3-pytest         # its tests (tests/python, run by make test)
  ccache                 # make mutants: a compiler cache across the mutant builds (without it they are only slower)
  parallel               # GNU parallel: `overtake sweep --executor parallel`, here or over ssh
  openssh-server         # sshd: the ssh test runs a sweep through GNU parallel over ssh to 127.0.0.1
  slurm-wlm munge        # Slurm (sbatch) and its authentication: `--executor slurm --submit`, the slurm test
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}" >&2
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null

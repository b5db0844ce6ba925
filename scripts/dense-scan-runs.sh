# Sourced by bench-process.sh and profile-process.sh after `cd` to the tree:
# their arguments ([runs] [build dir]), the dense scan and a scratch folder.
# DEFAULT_RUNS: runs when none are given.
runs=${1:-$DEFAULT_RUNS}
build=${2:-build/release}
scan=${SF_DENSE_SCAN:-../shared/data/bench/dense.scan.ply}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# Sourced by the bench/games scripts: the repository root as working
# directory, $gotiga (from the build dir given as first argument, default
# build), $corpus (the TIGA demos) and $work (a temporary directory, removed
# on exit).
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
build="${1:-build}"
gotiga="$build/bin/gotiga"
corpus="${GOTIGA_SHARED_DIR:-../shared}/uppaal-corpus/tiga"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Calls `bench LABEL MODEL GOAL` (the sourcing script's) on concur05,
# prodcell with 1-3 plates and doors with 1-3 doors: the games that each
# query kind is compared on against control: A<> GOAL.
bench_query_kind_games() {
  bench "concur05" "$corpus/concur05.xml" "Main.goal"
  for plates in 1 2 3; do
    sed "s/const int PLATES = 05;/const int PLATES = $plates;/" "$corpus/prodcell-control-det.xml" >"$work/prodcell-$plates.xml"
    bench "prodcell, $plates plates" "$work/prodcell-$plates.xml" "forall (i:int[0,PLATES-1]) Plate(i).Safe"
  done
  for doors in 1 2 3; do
    python3 bench/games/gen-doors.py "$doors" "$work/doors-$doors.xml"
    bench "doors, $doors doors" "$work/doors-$doors.xml" "Robot.Done"
  done
}

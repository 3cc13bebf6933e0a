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

#!/usr/bin/env bash
# cmake/BuildCommit.cmake, the commit `monocle --version` names: run in a
# scratch git repository it writes that repository's short commit, follows a
# new commit, marks a changed work tree "-modified", leaves the file alone
# when nothing changed (so nothing relinks), and writes "unknown" outside git.
#   tests/build_commit.sh SOURCE_DIR
set -euo pipefail
script="$1/cmake/BuildCommit.cmake"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
out="$work/build_commit.cpp"
repo="$work/repo"

fail() {
  echo "build_commit: $*" >&2
  exit 1
}
written() { sed -n 's/.*kBuildCommit = "\(.*\)";/\1/p' "$out"; }
run() { cmake -DSOURCE_DIR="$1" -DOUT="$out" -P "$script"; }

mkdir "$repo"
git -C "$repo" init -q
git -C "$repo" -c user.name=t -c user.email=t@t commit -q --allow-empty -m one
run "$repo"
[ "$(written)" = "$(git -C "$repo" rev-parse --short HEAD)" ] || fail "first commit: got '$(written)'"

touch -d '2000-01-01' "$out"
run "$repo"
[ "$(stat -c %Y "$out")" = "$(date -d '2000-01-01' +%s)" ] || fail "rewritten although unchanged"

echo text >"$repo/file"
git -C "$repo" add file
git -C "$repo" -c user.name=t -c user.email=t@t commit -q -m two
run "$repo"
[ "$(written)" = "$(git -C "$repo" rev-parse --short HEAD)" ] || fail "second commit: got '$(written)'"

echo changed >"$repo/file"
run "$repo"
[ "$(written)" = "$(git -C "$repo" rev-parse --short HEAD)-modified" ] ||
  fail "changed work tree: got '$(written)'"

mkdir "$work/plain"
run "$work/plain"
[ "$(written)" = "unknown" ] || fail "outside git: got '$(written)'"
echo "build_commit: ok"

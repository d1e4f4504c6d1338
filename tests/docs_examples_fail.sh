#!/usr/bin/env bash
# tests/docs_examples.py can fail: in a copy of the repository, an example
# with a wrong flag, an ontology example with a misspelt key, a fenced block
# without a language and a no-run line with no block after it each make it
# exit 1, naming the page and the line.
#   docs_examples_fail.sh <source dir> <build dir>
set -euo pipefail
source_dir=$1 build_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "docs_examples_fail: $*"; exit 1; }

mkdir "$work/src"
cp -r "$source_dir/docs" "$source_dir/config" "$source_dir/tests" "$source_dir/README.md" "$work/src/"
page="$work/src/docs/broken.md"
cat > "$page" <<'MD'
# A page with four mistakes

```sh
monocle check --config config/ontology.yaml
```

```sh
monocle run --source tests/data/sample/video.avi --out d.jsonl --frames 5
```

```yaml
version: 1
agents:
  optical_flow: {wieght: 2}
```

```
an untagged block
```

*no-run: a reason for nothing*

The end.
MD
set +e
python3 "$source_dir/tests/docs_examples.py" --source "$work/src" --build "$build_dir" "$page" \
  > "$work/out" 2> "$work/err"
code=$?
set -e
[ "$code" -eq 1 ] || { cat "$work/out" "$work/err"; fail "exited $code, not 1"; }
expect() {
  grep -qF -- "$1" "$work/err" || { cat "$work/out" "$work/err"; fail "no '$1' in its errors"; }
}
expect "error: docs/broken.md:7: the sh block exited 2"
expect "unrecognised option '--frames'"
expect "error: docs/broken.md:11: the yaml block monocle check"
expect "unknown key 'wieght' in agent 'optical_flow'"
expect "error: docs/broken.md:17: a fenced block without a language"
expect "error: docs/broken.md:21: a no-run line with no fenced block right after it"
grep -q "^ok      docs/broken.md:3 (sh" "$work/out" || { cat "$work/out"; fail "the good block did not pass"; }
[ "$(grep -c '^error:' "$work/err")" -eq 4 ] || { cat "$work/err"; fail "expected exactly 4 errors"; }
echo "docs_examples_fail: a wrong flag, a misspelt key, an untagged block and a stray no-run line each fail, naming page and line"

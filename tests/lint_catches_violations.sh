#!/usr/bin/env bash
# The format check must fail on code off the project's style and pass on
# code in it: copies a real source and .clang-format to a scratch folder
# (clang-format reads the style file nearest the source), checks the copy as
# it is, then with one line's layout broken, expecting exit 1 naming the
# file and line.
set -euo pipefail
source_dir=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
lint="$source_dir/tools/lint.sh"
cp "$source_dir/.clang-format" "$work/"
original="$source_dir/core/schedule/src/urgency.cpp"
cp "$original" "$work/urgency.cpp"

"$lint" "$work/urgency.cpp" >/dev/null 2>&1 || {
  echo "FAIL: the unchanged copy of $original was reported"
  "$lint" "$work/urgency.cpp" || true
  exit 1
}

# Line 3 is '#include <algorithm>': indent it and pad the brackets.
sed -i '3s/.*/   #include   <algorithm>/' "$work/urgency.cpp"
if "$lint" "$work/urgency.cpp" >"$work/out" 2>&1; then
  echo "FAIL: a misformatted line was not reported"
  exit 1
fi
grep -q "urgency.cpp:3:" "$work/out" || {
  echo "FAIL: the report does not name the file and line"
  cat "$work/out"
  exit 1
}
echo "caught: urgency.cpp:3 misformatted; the unchanged copy passed"

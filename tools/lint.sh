#!/usr/bin/env bash
# The style checks the code is kept clean under (.clang-format, .clang-tidy).
#   tools/lint.sh [FILE...]          clang-format over FILEs, default every
#                                    tracked C/C++ file but sdk/template/
#                                    (its {{placeholders}} are not C++ yet)
#   tools/lint.sh --tidy FILE.cpp... also clang-tidy over those sources, with a
#                                    compile database of a non-unity configure
#                                    in build-lint/ (a unity build has no entry
#                                    per .cpp, so clang-tidy would guess flags)
# Prints each violation as FILE:LINE:COLUMN; exit 1 on any, 0 when clean.
set -euo pipefail

tidy=false
if [[ "${1:-}" == "--tidy" ]]; then
  tidy=true
  shift
fi
# FILEs are named from where the script is called; it works from the root.
files=()
for file in "$@"; do files+=("$(realpath -m -- "$file")"); done
cd "$(dirname "$0")/.."
for tool in clang-format $($tidy && echo clang-tidy); do
  if ! command -v "$tool" >/dev/null; then
    echo "lint: $tool is not installed (tools/install-deps.sh installs it)" >&2
    exit 2
  fi
done

if ((${#files[@]} == 0)); then
  if $tidy; then
    echo "lint: --tidy needs the .cpp files to check (all of them take about an hour)" >&2
    exit 2
  fi
  if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h' '*.c' | grep -v '^sdk/template/')
  else  # a source tree without its history (an unpacked tarball)
    mapfile -t files < <(find core plugins sdk tools tests bench \( -name '*.cpp' -o -name '*.hpp' \
      -o -name '*.h' -o -name '*.c' \) -not -path 'sdk/template/*' -not -path 'tests/web/*' | sort)
  fi
fi

status=0
if ! clang-format --dry-run --Werror "${files[@]}"; then
  echo "lint: clang-format: the files above differ from .clang-format's style;" \
    "clang-format -i FILE fixes them" >&2
  status=1
fi

if $tidy; then
  if [[ ! -f build-lint/compile_commands.json ]]; then
    cmake -S . -B build-lint -G Ninja -DMONOCLE_UNITY_BUILD=OFF \
      -DCMAKE_EXPORT_COMPILE_COMMANDS=ON >/dev/null
  fi
  for file in "${files[@]}"; do
    [[ "$file" == *.cpp ]] || continue
    # Only the project's own lines: third-party headers have their own style.
    if clang-tidy -p build-lint --quiet "$file" 2>/dev/null | grep -E "^$PWD/[^:]+:[0-9]+:[0-9]+: (warning|error)"; then
      status=1
    fi
  done
fi
exit "$status"

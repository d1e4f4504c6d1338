#!/usr/bin/env bash
# Fails on an include that runs against the architecture's layering:
#   - a host role including a header of a role above it (or beside it);
#   - sdk/ including anything of the host;
#   - a plugin including anything but sdk/, plugins/common and OpenCV.
# The roles' CMake libraries enforce the first rule at compile time too; this
# check also catches headers no source of their own role includes, and says
# which rule a line breaks. Run from anywhere; exit 1 on any violation.
#   tools/check-layers.sh [TREE]    # TREE: a source tree, default this one
set -euo pipefail
cd "${1:-$(dirname "$0")/..}"

# What each role may include besides itself (direct and indirect, bottom up).
declare -A allowed=(
  [base]=""
  [plugin]="base"
  [isolation]="base plugin"
  [ontology]="base plugin"
  [messages]="base"
  [hardware]="base"
  [media]="base hardware view"
  [inputs]="base hardware"
  [agent]="base plugin isolation ontology messages"
  [schedule]="base plugin isolation ontology messages agent"
  [decide]="base plugin isolation ontology messages agent"
  [output]="base plugin isolation ontology messages agent decide"
  [view]="base plugin isolation ontology messages agent decide"
  [publish]="base plugin isolation ontology messages agent decide output"
  [live]="base plugin isolation ontology messages agent decide view"
  [run]="base plugin isolation ontology messages hardware inputs agent schedule decide output view publish live"
  [host]="base plugin isolation ontology messages hardware inputs agent schedule decide output view publish live run"
  [eval]="base plugin isolation ontology messages hardware inputs agent schedule decide output view publish live run"
  [scenegen]=""
)
host_roles="${!allowed[*]}"

violations=0
report() {
  echo "check-layers: $1" >&2
  violations=$((violations + 1))
}

folder_of() {
  case "$1" in
    eval | scenegen) echo "tools/$1" ;;
    *) echo "core/$1" ;;
  esac
}

for role in "${!allowed[@]}"; do
  folder=$(folder_of "$role")
  [ -d "$folder" ] || {
    report "$folder: role folder missing (update tools/check-layers.sh with the tree)"
    continue
  }
  while IFS=: read -r file line text; do
    included=$(sed -E 's/.*[<"]monocle\/([a-z_]+)\/.*/\1/' <<<"$text")
    [ "$included" = "$role" ] && continue
    case " $host_roles " in *" $included "*) ;; *) continue ;; esac  # sdk: monocle/abi, monocle/sdk
    case " ${allowed[$role]} " in
      *" $included "*) ;;
      *) report "$file:$line: role '$role' includes '$included' ($text); $role may include: ${allowed[$role]:-nothing of the host}" ;;
    esac
  done < <(grep -rnE '^#include [<"]monocle/[a-z_]+/' "$folder" || true)
done

while IFS=: read -r file line text; do
  report "$file:$line: sdk/ must not include the host ($text)"
done < <(grep -rnE '^#include [<"]monocle/('"${host_roles// /|}"')/' sdk || true)

while IFS=: read -r file line text; do
  header=$(sed -E 's/^#include [<"]([^>"]+)[>"].*/\1/' <<<"$text")
  case "$header" in
    monocle/abi/* | monocle/sdk/* | monocle/agent_abi.h | monocle/plugins/common/* | opencv2/*) ;;
    monocle/*) report "$file:$line: a plugin may include only sdk/, plugins/common and OpenCV ($text)" ;;
    */*) report "$file:$line: a plugin may include only sdk/, plugins/common, OpenCV and the standard library ($text)" ;;
  esac
done < <(grep -rnE '^#include [<"][^>"]*/' plugins sdk/examples || true)

# The MQTT client library (Paho) is the publish and inputs roles' own: the
# others see their interfaces (publish/decision_publisher.hpp,
# hardware/live_value.hpp), not the library.
while IFS=: read -r file line text; do
  report "$file:$line: only core/publish/src and core/inputs/src may include the MQTT client library ($text)"
done < <(grep -rnE '^#include [<"]mqtt/' core tools plugins sdk | grep -vE '^core/(publish|inputs)/src/' || true)

# OpenCV's videoio and GStreamer are the media module's own (core/media,
# loaded on demand: base/media_module.hpp); the roles see its interfaces.
# imgcodecs' header may be included elsewhere for its IMWRITE_ constants.
while IFS=: read -r file line text; do
  report "$file:$line: only core/media/src may include OpenCV's videoio or GStreamer ($text)"
done < <(grep -rnE '^#include [<"](opencv2/videoio|gst/)' core tools/eval | grep -v '^core/media/src/' || true)

if [ "$violations" -gt 0 ]; then
  echo "check-layers: $violations violation(s); see core/CMakeLists.txt for the layering" >&2
  exit 1
fi
echo "check-layers: ok (${#allowed[@]} roles, sdk/ and plugins/ clean)"

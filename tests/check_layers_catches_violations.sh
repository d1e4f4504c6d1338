#!/usr/bin/env bash
# The layering check must fail on each kind of violation it claims to catch:
# copies the tree's code, breaks one rule at a time, expects exit 1 naming
# the file.
set -euo pipefail
source_dir=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
check="$source_dir/tools/check-layers.sh"

expect_violation() {
  local file=$1 line=$2
  rm -rf "$work/tree" && mkdir -p "$work/tree"
  cp -r "$source_dir/core" "$source_dir/sdk" "$source_dir/plugins" "$source_dir/tools" "$work/tree/"
  echo "$line" >>"$work/tree/$file"
  if "$check" "$work/tree" >"$work/out" 2>&1; then
    echo "FAIL: '$line' in $file was not reported"
    exit 1
  fi
  grep -q "$file" "$work/out" || {
    echo "FAIL: the report does not name $file"
    cat "$work/out"
    exit 1
  }
  echo "caught: $file: $line"
}

"$check" "$source_dir" >/dev/null  # the real tree is clean
expect_violation core/base/include/monocle/base/cpu_clock.hpp '#include "monocle/run/session.hpp"'
expect_violation core/schedule/src/agent_step.cpp '#include "monocle/decide/arbiter.hpp"'
expect_violation core/ontology/src/ontology.cpp '#include <monocle/agent/agent_instance.hpp>'
expect_violation core/view/src/drawing.cpp '#include "monocle/run/session.hpp"'
expect_violation core/output/src/decision_json.cpp '#include "monocle/view/overlay.hpp"'
expect_violation core/run/src/run_session.cpp '#include <mqtt/async_client.h>'
expect_violation core/publish/include/monocle/publish/mqtt_publisher.hpp '#include <mqtt/async_client.h>'
expect_violation core/view/src/overlay.cpp '#include <opencv2/videoio.hpp>'
expect_violation core/hardware/src/frame_source.cpp '#include <gst/gst.h>'
expect_violation sdk/include/monocle/sdk/opencv.hpp '#include <monocle/plugin/plugin_library.hpp>'
expect_violation plugins/common/entropy.cpp '#include <spdlog/spdlog.h>'
expect_violation plugins/optical_flow/plugin.cpp '#include "monocle/base/diagnostics.hpp"'
echo "check-layers catches every kind of violation"

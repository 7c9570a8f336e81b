#!/usr/bin/env bash
# Issue 45's before/after table: runs `poisson-lab generate` on each option set of
# tests/equivalence/cases.txt and prints `name sha256 bytes` a line (stdout's bytes; the summary
# line on stderr is left out: it holds times; a case's `@OUT.ext` is a file it writes, hashed
# instead), or `name error <its first line>`. Usage:
#   bash scripts/equivalence_hashes.sh [BIN] > hashes.txt   (BIN: default target/debug/poisson-lab)
# The GPU cases need an adapter (lavapipe in CI). What a file says of its run (issue 51: the
# `# poisson-lab ...` line under a CSV's header, the keys before a JSON object's `points`) is
# taken out before hashing: it was added after these hashes were made, and the points are what
# the table holds. Outputs without it (.npy, SVG, classes, meshes) are hashed as written.
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${1:-target/debug/poisson-lab}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
grep -v '^#' tests/equivalence/cases.txt | while IFS='|' read -r name args; do
  name="$(echo "$name" | xargs)"
  [ -n "$name" ] || continue
  # `@OUT.ext` in a case is a file the run writes (streamed), hashed in place of stdout.
  file="$tmp/out"
  if [[ "$args" == *@OUT* ]]; then
    ext="${args##*@OUT}"
    ext="${ext%% *}"
    file="$tmp/file$ext"
    args="${args//@OUT$ext/$file}"
  fi
  rm -f "$tmp/file"*
  # shellcheck disable=SC2086
  if "$bin" generate $args >"$tmp/out" 2>"$tmp/err" </dev/null; then
    if head -c 6 "$file" | grep -q NUMPY; then
      cp "$file" "$tmp/points"
    else
      sed -E -e '/^# poisson-lab /d' -e '1s/^\{"dim":([0-9]+),.*"points":\[/{"dim":\1,"points":[/' \
        "$file" >"$tmp/points"
    fi
    echo "$name $(sha256sum <"$tmp/points" | cut -d' ' -f1) $(wc -c <"$tmp/points")"
  else
    echo "$name error $(head -1 "$tmp/err")"
  fi
done

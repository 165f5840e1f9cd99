#!/usr/bin/env bash
# check_scenarios.sh - the good paths of `roverlab scenarios` and `roverlab sim --variant`.
#
#   check_scenarios.sh list     ROVERLAB ASSETS
#       `roverlab scenarios --assets ASSETS` exits 0 with an empty stderr and lists every
#       ASSETS/scenarios/*.json, each once, by its name (a line "NAME  rover ...").
#   check_scenarios.sh variants ROVERLAB ASSETS SCENARIO N
#       `roverlab scenarios SCENARIO --assets ASSETS` exits 0, its line says "N variants" and
#       the instances follow numbered 1 to N, each once and in order.
#   check_scenarios.sh metrics  OUTDIR K TEXT -- ROVERLAB ARGS...
#       `ROVERLAB ARGS...` (which must write OUTDIR) exits 0 with an empty stderr, and
#       OUTDIR/metrics.json holds "variant": K and "variant_values": "TEXT".
#
# Prints what it got on failure and exits 1; exits 0 when every check holds.
set -u

fail() {
  echo "FAIL: $*"
  if [ -s "$tmp/stderr" ]; then echo "  --- stderr ---"; head -c 4000 "$tmp/stderr" | sed 's/^/  | /'; fi
  if [ -s "$tmp/stdout" ]; then echo "  --- stdout ---"; head -n 60 "$tmp/stdout" | sed 's/^/  | /'; fi
  exit 1
}

tmp=$(mktemp -d "${TMPDIR:-/tmp}/check_scenarios.XXXXXX") || exit 1
trap 'rm -rf -- "$tmp"' EXIT

# runs the command into $tmp/stdout, $tmp/stderr; fails unless it exits 0 with an empty stderr
run_ok() {
  "$@" >"$tmp/stdout" 2>"$tmp/stderr" </dev/null
  local rc=$?
  [ $rc -lt 128 ] || fail "$* crashed: exit status $rc (signal $((rc - 128)))"
  [ $rc -eq 0 ] || fail "$* exited with $rc, expected 0"
  [ ! -s "$tmp/stderr" ] || fail "$* wrote to stderr on success"
}

mode=${1:-}
case $mode in
  list)
    [ $# -eq 3 ] || { echo "usage: $0 list ROVERLAB ASSETS" >&2; exit 2; }
    exe=$2 assets=$3
    run_ok "$exe" scenarios --assets "$assets"
    n=0
    for f in "$assets"/scenarios/*.json; do
      [ -e "$f" ] || fail "no scenario files in $assets/scenarios"
      name=$(basename "$f" .json)
      c=$(grep -c "^$name  *rover " "$tmp/stdout")
      [ "$c" -eq 1 ] || fail "scenario $name (from $f) listed $c times, expected once"
      n=$((n + 1))
    done
    lines=$(grep -c '^[^ ].*  *rover ' "$tmp/stdout")
    [ "$lines" -eq "$n" ] || fail "$lines scenarios listed, expected the $n files of $assets/scenarios"
    echo "ok: $n scenarios listed"
    ;;
  variants)
    [ $# -eq 5 ] || { echo "usage: $0 variants ROVERLAB ASSETS SCENARIO N" >&2; exit 2; }
    exe=$2 assets=$3 scen=$4 want=$5
    run_ok "$exe" scenarios "$scen" --assets "$assets"
    grep -q "^$scen  *rover .* $want variants\$" "$tmp/stdout" || fail "no line \"$scen ... $want variants\""
    got=$(grep -E '^ +[0-9]+  ' "$tmp/stdout" | awk '{print $1}' | tr '\n' ' ')
    exp=$(seq 1 "$want" | tr '\n' ' ')
    [ "$got" = "$exp" ] || fail "instances numbered \"$got\", expected \"$exp\""
    echo "ok: $scen lists $want numbered variants"
    ;;
  metrics)
    [ $# -ge 6 ] && [ "$5" = "--" ] || { echo "usage: $0 metrics OUTDIR K TEXT -- ROVERLAB ARGS..." >&2; exit 2; }
    outdir=$2 k=$3 text=$4
    shift 5
    rm -f -- "$outdir/metrics.json" "$outdir/telemetry.csv"
    run_ok "$@"
    m=$outdir/metrics.json
    [ -s "$m" ] || fail "$m was not written (or is empty)"
    [ -s "$outdir/telemetry.csv" ] || fail "$outdir/telemetry.csv was not written (or is empty)"
    grep -Eq "\"variant\":[[:space:]]*$k,\$" "$m" || fail "$m lacks \"variant\": $k ($(grep '"variant' "$m"))"
    grep -Fq "\"variant_values\":" "$m" || fail "$m lacks variant_values"
    grep -Eq "\"variant_values\":[[:space:]]*\"$text\",\$" "$m" ||
      fail "$m: variant_values is not \"$text\" ($(grep '"variant_values' "$m"))"
    echo "ok: $m has \"variant\": $k, \"variant_values\": \"$text\""
    ;;
  *)
    echo "usage: $0 list|variants|metrics ..." >&2
    exit 2
    ;;
esac
exit 0

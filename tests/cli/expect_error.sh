#!/usr/bin/env bash
# expect_error.sh - runs the roverlab executable on bad input and checks how it fails.
#
#   expect_error.sh ROVERLAB EXIT_CODE "substring1" ["substring2"...] -- ARGS...
#
# Runs `ROVERLAB ARGS...` and checks that
#   - it exits with EXIT_CODE (a crash, i.e. death by a signal, is always reported as such),
#   - stderr holds exactly one line (one message, no sanitizer report or usage text),
#   - that line contains every substring (fixed strings, not patterns),
#   - when `--out DIR` is among ARGS: DIR holds no telemetry.csv and no metrics.json
#     afterwards (both are removed before the run, so leftovers of earlier runs do not count).
#
# EXIT_CODE 0 checks a successful run instead: stderr must be empty, the substrings are looked
# for in stdout, and DIR/telemetry.csv and DIR/metrics.json must exist and be non-empty.
#
# Prints what it got on failure and exits 1; exits 0 when every check holds.
set -u

usage() {
  echo "usage: $0 ROVERLAB EXIT_CODE [SUBSTRING...] -- ARGS..." >&2
  exit 2
}

[ $# -ge 3 ] || usage
exe=$1
want_rc=$2
shift 2
case $want_rc in
  '' | *[!0-9]*) echo "$0: EXIT_CODE \"$want_rc\" is not a number" >&2; usage ;;
esac

subs=()
found_sep=0
while [ $# -gt 0 ]; do
  if [ "$1" = "--" ]; then
    found_sep=1
    shift
    break
  fi
  subs+=("$1")
  shift
done
[ $found_sep = 1 ] || { echo "$0: missing -- before the roverlab arguments" >&2; usage; }
args=("$@")

if [ ! -x "$exe" ]; then
  echo "FAIL: $exe is not an executable file"
  exit 1
fi

# the output folder, if any (the last --out wins, as in the executable)
outdir=
for ((i = 0; i < ${#args[@]}; i++)); do
  if [ "${args[i]}" = "--out" ] && [ $((i + 1)) -lt ${#args[@]} ]; then
    outdir=${args[i + 1]}
  fi
done
if [ -n "$outdir" ]; then
  rm -f -- "$outdir/telemetry.csv" "$outdir/metrics.json"
fi

tmp=$(mktemp -d "${TMPDIR:-/tmp}/expect_error.XXXXXX") || exit 1
trap 'rm -rf -- "$tmp"' EXIT

"$exe" "${args[@]}" >"$tmp/stdout" 2>"$tmp/stderr" </dev/null
rc=$?

failures=()
if [ $rc -ge 128 ]; then
  sig=$((rc - 128))
  failures+=("crashed: exit status $rc (signal $sig, $(kill -l $sig 2>/dev/null || echo '?')), expected exit code $want_rc")
elif [ "$rc" != "$want_rc" ]; then
  failures+=("exit code $rc, expected $want_rc")
fi

nlines=$(wc -l <"$tmp/stderr")
nbytes=$(wc -c <"$tmp/stderr")
if [ "$want_rc" = 0 ]; then
  [ "$nbytes" -eq 0 ] || failures+=("stderr is not empty on a successful run")
  haystack=$tmp/stdout
  where=stdout
else
  if [ "$nbytes" -eq 0 ]; then
    failures+=("stderr is empty, expected one error message")
  elif [ "$nlines" -ne 1 ] || [ "$(tail -c 1 "$tmp/stderr" | od -An -c | tr -d ' ')" != '\n' ]; then
    failures+=("stderr has $nlines newline(s) in $nbytes bytes, expected exactly one line ending in a newline")
  fi
  haystack=$tmp/stderr
  where=stderr
fi

for s in "${subs[@]+"${subs[@]}"}"; do
  grep -qF -- "$s" "$haystack" || failures+=("$where lacks the text: $s")
done

if [ -n "$outdir" ]; then
  for f in telemetry.csv metrics.json; do
    if [ "$want_rc" = 0 ]; then
      [ -s "$outdir/$f" ] || failures+=("$outdir/$f was not written (or is empty)")
    else
      [ -e "$outdir/$f" ] && failures+=("$outdir/$f was written although the input is bad ($(wc -c <"$outdir/$f") bytes)")
    fi
  done
fi

if [ ${#failures[@]} -eq 0 ]; then
  echo "ok: exit $rc; $where: $(head -c 400 "$haystack" | head -n 1)"
  exit 0
fi

echo "FAIL: $exe ${args[*]}"
for f in "${failures[@]}"; do echo "  - $f"; done
echo "  exit code: $rc"
echo "  --- stderr ($nlines lines, $nbytes bytes) ---"
head -c 4000 "$tmp/stderr" | sed 's/^/  | /'
echo "  --- stdout ($(wc -l <"$tmp/stdout") lines) ---"
head -n 20 "$tmp/stdout" | head -c 4000 | sed 's/^/  | /'
if [ -n "$outdir" ] && [ -d "$outdir" ]; then
  echo "  --- $outdir ---"
  ls -la -- "$outdir" | sed 's/^/  | /'
fi
exit 1

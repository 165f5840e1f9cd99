#!/usr/bin/env bash
# run_fuzz.sh SECONDS - builds the libFuzzer target tests/fuzz/fuzz_loaders.c with clang
# (AddressSanitizer, UndefinedBehaviorSanitizer, leak checks) in a temporary folder and runs it
# for SECONDS on a copy of tests/fuzz/corpus.
#
# Exits 0 when the time runs out without a finding, non-zero on a crash, leak, sanitizer report,
# hang (> 10 s for one input) or build failure. Crashing inputs are kept in
# $FUZZ_ARTIFACT_DIR (default ./fuzz-artifacts); reproduce one with
#   <the printed fuzzer binary path> <artifact>     (the binary is kept when something is found)
# Environment: CC (default clang), FUZZ_ARTIFACT_DIR, FUZZ_EXTRA_ARGS (more libFuzzer flags),
# FUZZ_ONE_LINE=1 (also fail on multi-line error messages), FUZZ_MATHEVAL_LEAKS=1 (report the
# leaks inside libmatheval too: its parser leaks its nodes on some syntax errors, e.g.
# evaluator_create("a b"), which the fuzzer finds within seconds; suppressed by default so that
# the run can look for other problems. roverlab's own evaluator_create/evaluator_destroy pairs
# are in sim/params.c.)
set -u

if [ $# -ne 1 ] || ! [ "$1" -gt 0 ] 2>/dev/null; then
  echo "usage: $0 SECONDS" >&2
  exit 2
fi
seconds=$1
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
cc=${CC:-clang}
case $cc in *clang*) ;; *) cc=clang ;; esac
command -v "$cc" >/dev/null || { echo "$0: $cc not found: libFuzzer needs clang" >&2; exit 2; }

tmp=$(mktemp -d "${TMPDIR:-/tmp}/roverlab-fuzz.XXXXXX") || exit 2
keep=0
cleanup() { if [ "$keep" = 0 ]; then rm -rf -- "$tmp"; else echo "kept $tmp"; fi; }
trap cleanup EXIT

echo "building $tmp/fuzz_loaders with $cc"
# -fno-sanitize-recover: an undefined-behaviour report stops the run like a crash
if ! "$cc" -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
    -fno-omit-frame-pointer -D_DEFAULT_SOURCE -std=c11 \
    -I "$root/sim/include" -I "$root/sim" -I "$root/terra" -I/usr/include/cjson \
    "$here/fuzz_loaders.c" "$root"/sim/*.c "$root"/terra/*.c \
    -lode -lcjson -lmatheval -lpng -lqhull_r -llapacke -lopenblas -lm -o "$tmp/fuzz_loaders" 2>"$tmp/build.log"; then
  cat "$tmp/build.log" >&2
  echo "$0: the build failed" >&2
  exit 2
fi

mkdir -p "$tmp/corpus"
cp "$here"/corpus/* "$tmp/corpus/" 2>/dev/null || true
artifacts=${FUZZ_ARTIFACT_DIR:-$PWD/fuzz-artifacts}
mkdir -p "$artifacts" || exit 2
artifacts=$(cd "$artifacts" && pwd)

echo "fuzzing for $seconds s on a copy of $here/corpus ($(ls "$tmp/corpus" | wc -l) seeds)"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:symbolize=1}
if [ "${FUZZ_MATHEVAL_LEAKS:-0}" != 1 ]; then
  echo "leak:libmatheval.so" >"$tmp/lsan.supp"
  export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$tmp/lsan.supp:print_suppressions=0}
  echo "(leaks inside libmatheval are suppressed; FUZZ_MATHEVAL_LEAKS=1 reports them)"
fi
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# the target's stdout goes to a file: libmatheval's flex lexer echoes characters it does not
# know (e.g. '#' in an expression) to stdout
# shellcheck disable=SC2086
"$tmp/fuzz_loaders" "$tmp/corpus" \
  -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$artifacts/" ${FUZZ_EXTRA_ARGS:-} \
  2>&1 >"$tmp/target-stdout.log" | tee "$tmp/fuzz.log" |
  sed -e '/^###### Recommended dictionary/,/^###### End of recommended dictionary/d' |
  grep -a -v -E '^#[0-9]+.*(NEW|REDUCE|pulse)'
rc=${PIPESTATUS[0]}

if [ "$rc" -ne 0 ]; then
  keep=1
  echo "$0: the fuzzer found a problem (exit $rc); full log: $tmp/fuzz.log" >&2
  ls -la "$artifacts" >&2
  exit 1
fi
rmdir "$artifacts" 2>/dev/null || true
echo "no crash in $seconds s"
exit 0

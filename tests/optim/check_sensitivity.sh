#!/usr/bin/env bash
# check_sensitivity.sh ROVERLAB OUTDIR ASSETS FIXTURES - roverlab sensitivity end to end on the
# benchmarks: a ZDT1 design from the pareto.csv of a small search (f1 = x1: gradient 1 on x1,
# 0 elsewhere, R² 1), a row of its evaluations.csv, a TNK design (f1 = x1, f2 = x2) from a
# fixture, the same CSV for the same seed, and the columns; then a rover problem whose
# scenario parameter (the slope of a climb) joins the wheel radius as a regressor
set -u
exe=$1 out=$2 assets=$3 fix=$4
rm -rf -- "$out"
mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
"$exe" optimize zdt1 --out "$out/z" --evaluations 200 --jobs 1 --seed 2 --assets "$assets" --quiet ||
  fail "roverlab optimize zdt1 exited with $?"
sens() { "$exe" sensitivity "$@" --assets "$assets" || fail "roverlab sensitivity $* exited with $?"; }
sens zdt1 --design "$out/z/pareto.csv:2" --out "$out/z1.csv" --jobs 2 --quiet
head -1 "$out/z1.csv" | grep -qx 'objective,variable,gradient,elasticity,range_effect,r2,samples,failed' ||
  fail "z1.csv header: $(head -1 "$out/z1.csv")"
[ "$(wc -l < "$out/z1.csv")" = 61 ] || fail "z1.csv: expected 60 rows (2 objectives x 30 variables)"
# f1 = x1 exactly: gradient 1 on x1, |g| < 1e-9 on the others, R² = 1, 61 samples, none failed
awk -F, 'NR > 1 && $1 == "f1" {
  want = ($2 == "x1") ? 1 : 0
  d = $3 - want; if (d < 0) d = -d
  if (d > 1e-9) { print "f1 gradient on " $2 ": " $3; bad = 1 }
  d = $6 - 1; if (d < 0) d = -d
  if (d > 1e-12) { print "f1 r2 " $6; bad = 1 }
  if ($7 != 61 || $8 != 0) { print "samples " $7 ", failed " $8; bad = 1 }
} END { exit bad }' "$out/z1.csv" || fail "zdt1 f1 is not recovered"
# the same seed, the same file; a row of evaluations.csv works too
sens zdt1 --design "$out/z/pareto.csv:2" --out "$out/z1b.csv" --jobs 1 --quiet
cmp -s "$out/z1.csv" "$out/z1b.csv" || fail "the same seed gave a different file"
sens zdt1 --design "$out/z/evaluations.csv:17" --out "$out/z17.csv" --samples 40 --step 0.02 --seed 9 --quiet
[ "$(wc -l < "$out/z17.csv")" = 61 ] || fail "z17.csv rows"
grep -q '^f1,x1,1,.*,40,0$' "$out/z17.csv" || fail "z17.csv: f1 on x1: $(grep '^f1,x1,' "$out/z17.csv")"
# TNK: f1 = x1, f2 = x2 (quoted field in the fixture); the summary names the row and file
sens tnk --design "$fix/design_tnk.csv:2" --out "$out/tnk.csv" --jobs 1 > "$out/tnk.txt"
grep -q 'sensitivity at row 2 of .*design_tnk.csv: 5 samples' "$out/tnk.txt" || fail "tnk summary: $(cat "$out/tnk.txt")"
grep -q '^f1,x1,1,1,3.92699081699,1,5,0$' "$out/tnk.csv" || fail "tnk f1/x1: $(grep '^f1,x1' "$out/tnk.csv")"
grep -q '^f2,x2,1,1,2.61799387799,1,5,0$' "$out/tnk.csv" || fail "tnk f2/x2: $(grep '^f2,x2' "$out/tnk.csv")"
# an output that cannot be written: exit 1
"$exe" sensitivity tnk --design "$fix/design_tnk.csv:1" --out /dev/full --jobs 1 --assets "$assets" --quiet 2> "$out/full.err"
rc=$?
[ $rc = 1 ] || fail "--out /dev/full exited with $rc"
grep -q '/dev/full: write error' "$out/full.err" || fail "--out /dev/full: $(cat "$out/full.err")"
[ -c /dev/full ] || fail "/dev/full is no longer a device"
# a scenario parameter: slope_deg of the case "climb" (slope_soft, 10 deg, window +-5 deg)
# beside wheel_radius. The mass does not depend on the ground: its range effect is below 1e-4
# (what the fit leaks from the mass's curvature in the radius is ~3e-6). Climbing power grows
# with the slope by about m g v cos(10 deg) = 300 kg x 3.71 m/s2 x 0.03 m/s x 0.98 per radian,
# 0.57 W/deg at full speed, less over the speed ramp: 0.31-0.38 W/deg on seeds 1-3 with R²
# 0.98-0.99. A slope that the evaluator did not apply gives 0, and fails [0.1, 1] W/deg.
sens "$fix/problem_scenario.json" --design "$fix/design_scenario.csv:1" --out "$out/slope.csv" \
  --samples 9 --step 0.25 --seed 1 --jobs 2 --quiet
[ "$(cut -d, -f1,2 "$out/slope.csv" | tr '\n' ' ')" = \
  "objective,variable mass_kg,wheel_radius mass_kg,slope_deg@climb avg_power_W,wheel_radius avg_power_W,slope_deg@climb " ] ||
  fail "slope.csv rows: $(cut -d, -f1,2 "$out/slope.csv" | tr '\n' ' ')"
awk -F, '$1 == "mass_kg" && $2 == "slope_deg@climb" { e = $5 < 0 ? -$5 : $5; if (e >= 1e-4) { print "mass on slope: " $0; bad = 1 } }
  $1 == "avg_power_W" && $2 == "slope_deg@climb" { if (!($3 > 0.1 && $3 < 1) || !($6 > 0.9)) { print "power on slope: " $0; bad = 1 } }
  END { exit bad }' "$out/slope.csv" || fail "the slope's sensitivity"
echo "ok: sensitivity on zdt1, tnk and a scenario parameter"

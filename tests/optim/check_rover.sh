#!/usr/bin/env bash
# check_rover.sh ROVERLAB OUTDIR demo|jobs|mpi|tipping|map|choices|resume_changed ASSETS PROBLEMS [MPIRUN] - rover
# problems end to end:
#   demo     the demo problem on a budget of one generation: pareto.csv with its variable and
#            objective columns and feasible designs, evaluations.csv with per-case metrics,
#            plots/front.png
#   jobs     a short rover problem gives byte-identical pareto.csv and evaluations.csv with
#            --jobs 1 and --jobs 2
#   mpi      the same problem under MPIRUN with 3 ranks gives the files of --jobs 1
#   tipping  designs that tip over on a cross slope: the search completes, the tipped designs
#            are recorded infeasible with their outcome and reason, the others feasible; without
#            an outcome constraint a tipped design is a failed evaluation
#   map      roverlab map on a 3 x 3 grid: map.csv's header and rows, a non-empty set S of
#            feasible points, plots/map.png
#   choices  the rover family and the soil as choice variables: a map over both (and two wheel
#            radii) gives, at each point, the mass and power roverlab sim gives with that
#            --rover, --soil and radius; a search writes the chosen names in pareto.csv and
#            evaluations.csv, tries both families and both soils, and agrees across --jobs 1 and 2
#   resume_changed  a search of the choices problem (one generation) is not resumed from a
#            copy of the problem with the soils listed in another order, or with another case
#            duration (exit 2, the message names the checkpoint); from an unchanged copy it is,
#            and ends with the files of one search of the larger budget
set -u
exe=$1 out=$2 what=$3 assets=$4 problems=$5 mpirun=${6:-}
rm -rf -- "$out"
mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
run() { "$exe" "$@" --assets "$assets" --quiet || fail "roverlab $* exited with $?"; }
# map PROBLEM DIR HEADER ROWS: roverlab map, then map.csv's header and number of rows
map_checked() {
  run map "$1" --out "$2" --jobs 2
  head -1 "$2/map.csv" | grep -qx "$3" || fail "map.csv header: $(head -1 "$2/map.csv")"
  [ "$(wc -l < "$2/map.csv")" = $(($4 + 1)) ] || fail "map.csv: expected $4 rows"
}
case $what in
  demo)
    run optimize demo --out "$out/d" --jobs 2 --evaluations 20
    head -1 "$out/d/pareto.csv" | grep -qx 'wheel_radius,wheel_width,track,side_bogie_length,mass_kg,avg_power_W,static_stability_p05_deg,violation,outcome' \
      || fail "pareto.csv header: $(head -1 "$out/d/pareto.csv")"
    [ "$(grep -c ',0,completed$' "$out/d/pareto.csv")" -ge 1 ] || fail "no feasible design on the front"
    [ "$(wc -l < "$out/d/evaluations.csv")" = 21 ] || fail "evaluations.csv rows"
    grep -q '"flat_soft: completed, mass_kg [0-9.]*, avg_power_W [0-9.]*' "$out/d/evaluations.csv" || fail "per-case metrics in detail"
    grep -q 'plane_step: ' "$out/d/evaluations.csv" || fail "second case in detail"
    [ -s "$out/d/plots/front.png" ] || fail "plots/front.png missing"
    echo "ok: demo"
    ;;
  jobs)
    run optimize "$problems/tiny.json" --out "$out/j1" --jobs 1
    run optimize "$problems/tiny.json" --out "$out/j2" --jobs 2
    for f in pareto.csv evaluations.csv; do
      cmp -s "$out/j1/$f" "$out/j2/$f" || fail "$f differs between --jobs 1 and --jobs 2"
    done
    [ "$(wc -l < "$out/j1/evaluations.csv")" = 25 ] || fail "evaluations.csv rows"
    echo "ok: --jobs 1 and --jobs 2 agree"
    ;;
  mpi)
    run optimize "$problems/tiny.json" --out "$out/j1" --jobs 1
    # Open MPI's runtime keeps allocations to the end (see check_optimize.sh): the leak checker
    # covers roverlab's paths in the runs without MPI
    export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
    "$mpirun" --allow-run-as-root --oversubscribe --mca btl self,vader --mca oob_tcp_if_include lo \
      -np 3 "$exe" optimize "$problems/tiny.json" --out "$out/m" --assets "$assets" --quiet \
      || fail "mpirun roverlab optimize exited with $?"
    for f in pareto.csv evaluations.csv; do
      cmp -s "$out/j1/$f" "$out/m/$f" || fail "$f differs between --jobs 1 and MPI"
    done
    echo "ok: MPI agrees with --jobs 1"
    ;;
  tipping)
    run optimize "$problems/tipping.json" --out "$out/t" --jobs 2
    e=$out/t/evaluations.csv
    [ "$(wc -l < "$e")" = 17 ] || fail "evaluations.csv rows"
    grep -q ',1,1,tipped@cross_slope_soft,,"cross_slope_soft: tipped (chassis tilted' "$e" \
      || fail "no tipped design recorded infeasible with its reason"
    grep -q ',0,0,completed,,' "$e" || fail "no completed feasible design"
    [ -s "$out/t/pareto.csv" ] || fail "pareto.csv missing"
    run optimize "$problems/tipping_failed.json" --out "$out/f" --jobs 2
    grep -q ',inf,tipped@cross_slope_soft,evaluation failed (code 1): tipped@cross_slope_soft,"cross_slope_soft: tipped' "$out/f/evaluations.csv" \
      || fail "without the outcome constraint: no failed tipped design"
    [ -s "$out/f/plots/front.png" ] || fail "plots/front.png missing"
    echo "ok: tipped designs recorded"
    ;;
  map)
    map_checked "$problems/tiny.json" "$out/m" \
      'wheel_radius,track,mass_kg,avg_power_W_mean,outcome=completed,static_stability_p05_deg>=20,feasible,on_front' 9
    m=$out/m/map.csv
    [ "$(cut -d, -f1 "$m" | sed 1d | sort -u | wc -l)" = 3 ] || fail "3 values of wheel_radius"
    grep -q '^0.11,1,' "$m" && grep -q '^0.2,1.5,' "$m" || fail "grid corners"
    [ "$(grep -c ',1,1$' "$m")" -ge 1 ] || fail "no point in S"
    [ "$(grep -c ',0,1$' "$m")" = 0 ] || fail "an infeasible point in S"
    [ -s "$out/m/plots/map.png" ] || fail "plots/map.png missing"
    echo "ok: map"
    ;;
  choices)
    map_checked "$problems/choices.json" "$out/m" 'wheel_radius,rover,soil,mass_kg,avg_power_W,feasible,on_front' 8
    m=$out/m/map.csv
    n=0
    while IFS=, read -r radius rover soil mass power _; do
      run sim flat_soft --rover "$rover" --soil "$soil" --set wheel_radius="$radius" --duration 4 \
        --out "$out/s$n"
      # map.csv writes %.12g; metrics.json the full double
      got=$(awk -F'[:,]' '/^\t"(mass_kg|avg_power_W)":/ && !seen[$1]++ { printf "%.12g,", $2 }' "$out/s$n/metrics.json")
      [ "$got" = "$mass,$power," ] || fail "$rover on $soil, radius $radius: map $mass,$power, roverlab sim $got"
      n=$((n + 1))
    done < <(sed 1d "$m")
    [ "$n" = 8 ] || fail "checked $n map points"
    # the soil and the family change the result: 4 masses (2 radii x 2 families), 8 powers
    [ "$(sed 1d "$m" | cut -d, -f4 | sort -u | wc -l)" = 4 ] || fail "masses: $(cut -d, -f4 "$m" | tr '\n' ' ')"
    [ "$(sed 1d "$m" | cut -d, -f5 | sort -u | wc -l)" = 8 ] || fail "powers: $(cut -d, -f5 "$m" | tr '\n' ' ')"
    run optimize "$problems/choices.json" --out "$out/j1" --jobs 1
    run optimize "$problems/choices.json" --out "$out/j2" --jobs 2
    for f in pareto.csv evaluations.csv; do
      cmp -s "$out/j1/$f" "$out/j2/$f" || fail "$f differs between --jobs 1 and --jobs 2"
    done
    e=$out/j1/evaluations.csv
    [ "$(wc -l < "$e")" = 25 ] || fail "evaluations.csv rows"
    [ "$(sed 1d "$e" | cut -d, -f4 | sort -u | tr '\n' ' ')" = "exomars rocker_bogie " ] || fail "rover column: $(sed 1d "$e" | cut -d, -f4 | sort -u | tr '\n' ' ')"
    [ "$(sed 1d "$e" | cut -d, -f5 | sort -u | tr '\n' ' ')" = "lete_sand mars_simulant " ] || fail "soil column: $(sed 1d "$e" | cut -d, -f5 | sort -u | tr '\n' ' ')"
    sed 1d "$out/j1/pareto.csv" | cut -d, -f2,3 | grep -qvE '^(exomars|rocker_bogie),(lete_sand|mars_simulant)$' \
      && fail "pareto.csv: a rover or soil that is not a choice"
    echo "ok: rover and soil chosen"
    ;;
  resume_changed)
    cp "$problems/choices.json" "$out/same.json"
    sed 's/"choice": \["lete_sand", "mars_simulant"\]/"choice": ["mars_simulant", "lete_sand"]/' \
      "$problems/choices.json" > "$out/soils.json"
    sed 's/"duration_s": 4/"duration_s": 5/' "$problems/choices.json" > "$out/duration.json"
    for f in soils duration; do
      cmp -s "$out/same.json" "$out/$f.json" && fail "$f.json: the edit did not apply"
    done
    run optimize "$out/same.json" --out "$out/r" --jobs 2 --evaluations 8
    for f in soils duration; do
      "$exe" optimize "$out/$f.json" --out "$out/r" --jobs 2 --evaluations 16 --resume \
        --assets "$assets" --quiet 2>"$out/$f.log"
      rc=$?
      [ $rc = 2 ] || { cat "$out/$f.log"; fail "resuming with $f.json exited with $rc, expected 2"; }
      grep -qF "$out/r/checkpoint.json: written by a search with another problem" "$out/$f.log" \
        || fail "resuming with $f.json: $(cat "$out/$f.log")"
    done
    run optimize "$out/same.json" --out "$out/r" --jobs 2 --evaluations 16 --resume
    run optimize "$out/same.json" --out "$out/one" --jobs 2 --evaluations 16
    for f in pareto.csv evaluations.csv; do
      cmp -s "$out/r/$f" "$out/one/$f" || fail "$f differs between the resumed and the single search"
    done
    [ "$(wc -l < "$out/r/evaluations.csv")" = 17 ] || fail "evaluations.csv rows after resuming"
    echo "ok: a changed problem is refused, the same one resumed"
    ;;
  *) fail "unknown check $what" ;;
esac

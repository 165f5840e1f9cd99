#!/usr/bin/env bash
# check_render_cli.sh - roverlab render end to end.
#
#   check_render_cli.sh ROVERLAB ASSETS CASE DIR
#
# CASE frames:   a short run: exit 0, empty stderr, one PNG per frame (fps x duration + 1),
#                each a 320x180 RGB PNG; the summary names the frames
# CASE compare:  two designs side by side: exit 0, both named in the summary
# CASE unstable: a step beyond the rover's bound blows the iterative solver's run up: exit 1, one stderr line
#                saying it went unstable and how many frames were kept, and those frames exist
# CASE video:    --video: DIR/animation.mp4, an MP4 (ftyp box) of H.264 video; exits 77 (a
#                skip for ctest) when ffmpeg is not on the PATH
set -u
exe=$1 assets=$2 case=$3 dir=$4
fail() { echo "FAIL: $*"; [ -f "$dir.stderr" ] && sed 's/^/  stderr| /' "$dir.stderr"; exit 1; }
rm -rf -- "$dir"
mkdir -p "$dir"

# width and height of a PNG from its IHDR chunk, and its colour type (2 = RGB)
png_info() { od -An -tu1 -j16 -N10 "$1" | awk '{print $3*256+$4 "x" $7*256+$8 " type " $10}'; }

case $case in
  frames)
    "$exe" render flat_soft --assets "$assets" --duration 2.4 --fps 5 --size 320x180 --out "$dir" \
      >"$dir.stdout" 2>"$dir.stderr"
    rc=$?
    [ $rc = 0 ] || fail "exit $rc, expected 0"
    [ -s "$dir.stderr" ] && fail "stderr not empty"
    n=$(ls "$dir" | grep -c '^frame_[0-9]\{6\}\.png$')
    [ "$n" = 13 ] || fail "$n frames, expected 13 (2.4 s at 5 fps, and the first at t = 0)"
    for f in "$dir"/frame_000001.png "$dir"/frame_000013.png; do
      [ "$(head -c 8 "$f" | od -An -tx1 | tr -d ' ')" = 89504e470d0a1a0a ] || fail "$f is not a PNG"
      [ "$(png_info "$f")" = "320x180 type 2" ] || fail "$f: $(png_info "$f"), expected 320x180 type 2 (RGB)"
    done
    cmp -s "$dir/frame_000001.png" "$dir/frame_000013.png" && fail "the first and last frames are the same"
    grep -q "13 frames in" "$dir.stdout" || fail "the summary does not count 13 frames"
    ;;
  compare)
    "$exe" render flat_soft --assets "$assets" --duration 2.2 --fps 5 --size 320x180 --out "$dir" \
      --compare exomars --compare-set wheel_radius=0.14 >"$dir.stdout" 2>"$dir.stderr"
    rc=$?
    [ $rc = 0 ] || fail "exit $rc, expected 0"
    grep -q "^A exomars on flat_soft" "$dir.stdout" || fail "no summary line for run A"
    grep -q "^B exomars on flat_soft" "$dir.stdout" || fail "no summary line for run B"
    [ "$(ls "$dir" | grep -c '^frame_')" = 12 ] || fail "expected 12 frames"
    ;;
  unstable)
    "$exe" render flat_hard --assets "$assets" --solver iterative --dt 0.05 --unchecked-step --duration 5 --fps 10 \
      --size 160x120 --out "$dir" >"$dir.stdout" 2>"$dir.stderr"
    rc=$?
    [ $rc = 1 ] || fail "exit $rc, expected 1"
    [ "$(wc -l <"$dir.stderr")" = 1 ] || fail "expected one line on stderr"
    grep -q "went unstable at t = " "$dir.stderr" || fail "the message does not say the run went unstable"
    kept=$(sed -n 's/.*: \([0-9]*\) frames kept in .*/\1/p' "$dir.stderr")
    [ -n "$kept" ] && [ "$kept" -gt 0 ] || fail "the message does not say how many frames were kept"
    n=$(ls "$dir" | grep -c '^frame_')
    [ "$n" = "$kept" ] || fail "$n frames in $dir, the message says $kept"
    ;;
  video)
    if ! command -v ffmpeg >/dev/null 2>&1; then
      echo "skipped: ffmpeg is not on the PATH"
      exit 77
    fi
    "$exe" render flat_soft --assets "$assets" --duration 2.4 --fps 10 --size 320x180 --video \
      --out "$dir" >"$dir.stdout" 2>"$dir.stderr"
    rc=$?
    [ $rc = 0 ] || fail "exit $rc, expected 0"
    v=$dir/animation.mp4
    [ -s "$v" ] || fail "no $v"
    [ "$(head -c 8 "$v" | tail -c 4)" = ftyp ] || fail "$v is not an MP4 (no ftyp box)"
    grep -q avc1 "$v" || fail "$v holds no H.264 (avc1) track"
    grep -q "video: $v" "$dir.stdout" || fail "the summary does not name the video"
    # without ffmpeg on the PATH: said clearly, exit 1, the frames kept
    PATH=/nonexistent "$exe" render flat_soft --assets "$assets" --duration 2.1 --fps 5 \
      --size 160x120 --video --out "$dir/noff" >/dev/null 2>"$dir.stderr"
    rc=$?
    [ $rc = 1 ] || fail "without ffmpeg: exit $rc, expected 1"
    grep -q "ffmpeg not found on the PATH" "$dir.stderr" || fail "without ffmpeg: no clear message"
    [ -e "$dir/noff/animation.mp4" ] && fail "without ffmpeg: a video appeared"
    [ "$(ls "$dir/noff" | grep -c "^frame_")" = 11 ] || fail "without ffmpeg: the frames are not kept"
    ;;
  *) echo "unknown case $case"; exit 2 ;;
esac
echo "ok: $case"

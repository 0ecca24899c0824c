#!/usr/bin/env bash
# results/plot_suite.py on a tiny hand-written suite result directory (no binary needed):
# every figure and report.md are written and a second run gives the same bytes. Then bad
# inputs, each on a fresh copy of that directory: every one must exit 2 with exactly one line
# on stderr ("PROG: FILE: reason", under 200 characters, no traceback) and write no figure and
# no report; a few of them go to plot_env.py and plot_example51.py, which share the reader.
# Usage: test_plot_suite.sh [SOURCE_DIR]  (default: the repository holding this script)
set -euo pipefail
SRC=${1:-$(cd "$(dirname "$0")/.." && pwd)}
PLOT=$SRC/results/plot_suite.py
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
trap 'echo "test_plot_suite: failed at line $LINENO: $BASH_COMMAND" >&2' ERR
D=$OUT/suite
mkdir -p "$D/envs" "$D/arcs/tiny/hybrid/saddle" "$D/arcs/tiny/ompl:RRTConnect/saddle"

cat >"$D/envs/tiny.json" <<'EOF'
{"name": "tiny", "file": "tiny.yaml", "bounds": {"lo": [-1, -1], "hi": [3, 1]},
 "target": [2, 0], "vehicle_radius": 0.0, "barrier_width": 0.5,
 "obstacles": [{"name": "disk", "type": "circle", "center": [1, 0], "radius": 0.1},
               {"name": "box", "type": "box",
                "outline": [[1.5, 0.5], [1.8, 0.5], [1.8, 0.8], [1.5, 0.8]]}],
 "starts": [{"name": "s0", "position": [0, 0]}],
 "wedges": {"1": [], "2": []},
 "critical_points": {"single_barrier": [
     {"kind": "saddle", "position": [0.7, 0], "stable_direction": [1, 0],
      "unstable_direction": [0, 1], "value": 1.0},
     {"kind": "minimum", "position": [2, 0], "value": 0.0}], "V_1": [], "V_2": []},
 "hybrid": {"valid": true, "reasons": []}}
EOF

H=id,env,contender,family,start_set,start,noise,eps,index,seed,x0_1,x0_2,outcome,success,time,jumps,path_length,min_clearance,plan_status,plan_length,plan_states,replans,homotopy_switches
cat >"$D/trials.csv" <<EOF
$H
0,tiny,hybrid,hybrid,saddle,saddle0,zero,0,0,11,0.7,0,reached,1,3.1,1,2.0,0.2,,,,,
1,tiny,hybrid,hybrid,saddle,saddle0,separatrix,0.01,0,12,0.7,0,reached,1,3.3,2,2.1,0.2,,,,,
2,tiny,hybrid,hybrid,saddle,saddle0,separatrix,0.1,0,13,0.7,0,chattering,0,0,51,0,0.3,,,,,
3,tiny,hybrid,hybrid,grid,g0_0,zero,0,0,14,0,-0.5,reached,1,3,0,2.4,0.3,,,,,
4,tiny,hybrid,hybrid,grid,g0_1,zero,0,0,15,0,0.5,reached,1,3,0,2.4,0.3,,,,,
5,tiny,hybrid,hybrid,grid,g1_0,zero,0,0,16,0.5,-0.5,reached,1,3,0,2.0,0.3,,,,,
6,tiny,hybrid,hybrid,grid,g1_1,zero,0,0,17,0.5,0.5,reached,1,3,0,2.0,0.3,,,,,
7,tiny,ompl:RRTConnect,ompl,saddle,saddle0,zero,0,0,18,0.7,0,reached,1,4,,2.2,0.1,exact,2.1,7,0,0
8,tiny,ompl:RRTConnect,ompl,saddle,saddle0,separatrix,0.01,0,19,0.7,0,reached,1,4,,2.2,0.1,exact,2.1,7,0,0
9,tiny,ompl:RRTConnect,ompl,saddle,saddle0,separatrix,0.1,0,20,0.7,0,collision,0,1,,0.5,0,exact,2.1,7,0,0
10,tiny,ompl:RRTConnect,ompl,grid,g0_0,zero,0,0,21,0,-0.5,reached,1,4,,2.5,0.1,exact,2.4,6,0,0
11,tiny,ompl:RRTConnect,ompl,grid,g0_1,zero,0,0,22,0,0.5,no_plan,0,0,,0,,none,,,0,0
12,tiny,ompl:RRTConnect,ompl,grid,g1_0,zero,0,0,23,0.5,-0.5,reached,1,4,,2.1,0.1,exact,2.0,5,0,0
13,tiny,ompl:RRTConnect,ompl,grid,g1_1,zero,0,0,24,0.5,0.5,reached,1,4,,2.1,0.1,exact,2.0,5,0,0
EOF

S=env,contender,family,start_set,noise,eps,trials,successes,rate,wilson_lo,wilson_hi,reached,collision,left_workspace,timeout,no_solution,chattering,jump_limit,non_finite,no_plan,mean_time,mean_path_length,mean_min_clearance
cat >"$D/summary.csv" <<EOF
$S
tiny,hybrid,hybrid,grid,zero,0,4,4,1,0.51,1,4,0,0,0,0,0,0,0,0,3,2.2,0.3
tiny,hybrid,hybrid,saddle,separatrix,0.01,1,1,1,0.21,1,1,0,0,0,0,0,0,0,0,3.3,2.1,0.2
tiny,hybrid,hybrid,saddle,separatrix,0.1,1,0,0,0,0.79,0,0,0,0,0,1,0,0,0,0,0,0.3
tiny,hybrid,hybrid,saddle,zero,0,1,1,1,0.21,1,1,0,0,0,0,0,0,0,0,3.1,2,0.2
tiny,ompl:RRTConnect,ompl,grid,zero,0,4,3,0.75,0.3,0.95,3,0,0,0,0,0,0,0,1,3,1.7,0.1
tiny,ompl:RRTConnect,ompl,saddle,separatrix,0.01,1,1,1,0.21,1,1,0,0,0,0,0,0,0,0,4,2.2,0.1
tiny,ompl:RRTConnect,ompl,saddle,separatrix,0.1,1,0,0,0,0.79,0,1,0,0,0,0,0,0,0,1,0.5,0
tiny,ompl:RRTConnect,ompl,saddle,zero,0,1,1,1,0.21,1,1,0,0,0,0,0,0,0,0,4,2.2,0.1
EOF

T=env,contender,family,start_set,noise,threshold,eps_star,status,eps_pass,eps_fail,trials_per_eps,max_speed,reported,starts,nominal_starts,pass_successes,pass_trials,pass_wilson_lo,fail_successes,fail_trials,fail_wilson_hi,recovers_at,worst_case,worst_case_model
cat >"$D/tolerance.csv" <<EOF
$T
tiny,hybrid,hybrid,saddle,separatrix,1,0.04,bisected,0.04,0.05,1,inf,0.04,2,1,1,1,0.2,0,1,0.8,,0.04,separatrix
tiny,ompl:RRTConnect,ompl,saddle,separatrix,1,0,none_pass,,0.01,1,inf,<0.01,1,1,,,,0,1,0.8,,<0.01,separatrix
tiny,hybrid,hybrid,grid,zero,1,0,all_pass,0,,4,inf,>=0,4,4,4,4,0.5,,,,,,
tiny,ompl:RRTConnect,ompl,grid,zero,1,,no_nominal,,,4,inf,,4,0,,,,,,,,,
EOF

cat >"$D/manifest.json" <<'EOF'
{"suite": "tiny", "seed": 7, "commit": "abc123", "wall_time": 1.5, "trials_per_second": 9.3}
EOF

for c in hybrid ompl:RRTConnect; do
  for n in zero__0 separatrix__0.1; do
    cat >"$D/arcs/tiny/$c/saddle/saddle0__$n.csv" <<'EOF'
t,j,x1,x2,q,y1,y2,e1,e2
0,0,0.7,0,1,0.7,0,0,0
1,0,1.0,0.3,1,1.0,0.3,0,0
2,1,1.5,0.2,2,1.5,0.2,0,0
3,1,2.0,0.0,2,2.0,0.0,0,0
EOF
  done
done

/usr/bin/python3 "$PLOT" "$D" --dpi 40 >/dev/null 2>"$OUT/notes"
for f in success_tiny held_tiny trajectories_tiny successmap_tiny tolerance; do
  test -s "$D/figures/$f.png" || { echo "missing $f.png"; exit 1; }
done
test -s "$D/report.md" || { echo "missing report.md"; exit 1; }
for want in "# hybridbench suite report: tiny" "figures/tolerance.png" "| tiny | hybrid |" \
    "abc123" "≥ 0" "< 0.01" "0.04 (1/2 nominal)" "no nominal start" "0.04 (separatrix)"; do
  grep -qF -- "$want" "$D/report.md" || { echo "report.md lacks '$want'"; exit 1; }
done

# Same inputs, same bytes.
md5sum "$D/report.md" "$D"/figures/*.png >"$OUT/first"
/usr/bin/python3 "$PLOT" "$D" --dpi 40 >/dev/null 2>&1
md5sum "$D/report.md" "$D"/figures/*.png | cmp -s - "$OUT/first" ||
  { echo "second run gave different bytes"; exit 1; }

# ---------------------------------------------------------------------------------------------
# Bad inputs. GOOD is the directory above without its outputs; bad NAME SCRIPT WANT CODE copies
# it to $C, runs the shell CODE there (it damages one input), then runs results/SCRIPT on $C.
GOOD=$OUT/good
cp -r "$D" "$GOOD"
rm -rf "$GOOD/figures" "$GOOD/report.md"
C=$OUT/case
failures=0
bad() {  # name, script, text the error line must contain, shell code damaging $C
  local name=$1 script=$2 want=$3 rc=0 problem=""
  rm -rf "$C" && mkdir -p "$(dirname "$C")" && cp -r "$GOOD" "$C"
  (cd "$C" && eval "$4")
  /usr/bin/python3 "$SRC/results/$script" "$C" --dpi 40 >"$OUT/out" 2>"$OUT/err" || rc=$?
  if [ "$rc" -ne 2 ]; then problem="exit $rc, expected 2"
  elif grep -q Traceback "$OUT/err"; then problem="a traceback"
  elif [ "$(wc -l <"$OUT/err")" -ne 1 ]; then problem="$(wc -l <"$OUT/err") lines on stderr, expected 1"
  elif [ "$(wc -c <"$OUT/err")" -gt 200 ]; then problem="an error line of $(($(wc -c <"$OUT/err") - 1)) bytes"
  elif ! grep -qF -- "$want" "$OUT/err"; then problem="no '$want' in the error line"
  elif [ -n "$(find "$C" \( -name '*.png' -o -name 'report.md' -o -name '*.tmp' \) -print)" ]; then
    problem="output written: $(cd "$C" && find . \( -name '*.png' -o -name 'report.md' -o -name '*.tmp' \) | tr '\n' ' ')"
  fi
  if [ -n "$problem" ]; then
    echo "bad input '$name': $problem; stderr:"
    head -n 4 "$OUT/err" | cut -c1-300 | sed 's/^/  /'
    failures=$((failures + 1))
  fi
}
S=plot_suite.py
long_header=$(for i in $(seq 1 30); do printf 'column_%02d_of_a_damaged_header,' "$i"; done)
bad "non-UTF-8 byte in trials.csv" $S "trials.csv: line 16: not UTF-8 (byte 0xff)" \
  "printf '\377\n' >>trials.csv"
bad "damaged header in trials.csv" $S "trials.csv: line 1: header lacks columns id, env," \
  "sed -i '1s/,/;/g' trials.csv"
bad "header over 300 characters" $S "trials.csv: line 1: header lacks columns" \
  "sed -i '1s/^.*\$/${long_header%,}/' trials.csv"
bad "malformed number" $S "trials.csv: line 3: column 'eps': malformed number '0.0x1'" \
  "sed -i '3s/,0.01,0,12,/,0.0x1,0,12,/' trials.csv"
bad "missing column" $S "summary.csv: line 1: header lacks column rate" \
  "cut -d, -f1-8,10- summary.csv >s && mv s summary.csv"
bad "empty file" $S "trials.csv: empty file" ": >trials.csv"
bad "NaN in a numeric column" $S "summary.csv: line 3: column 'wilson_lo': non-finite value 'nan'" \
  "sed -i '3s/,0.21,1,/,nan,1,/' summary.csv"
bad "a directory named trials.csv" $S "trials.csv: is a directory" \
  "rm trials.csv && mkdir trials.csv"
bad "missing summary.csv" $S "summary.csv: missing" "rm summary.csv"
bad "unreadable (a dangling symlink)" $S "tolerance.csv: dangling symlink" \
  "rm tolerance.csv && ln -s no-such-file tolerance.csv"
bad "truncated manifest.json" $S "manifest.json: line 1, column 50: malformed JSON" \
  "head -c 50 manifest.json >m && mv m manifest.json"
bad "NaN in a map report" $S "envs/tiny.json: malformed JSON (NaN is not a JSON number)" \
  "sed -i 's/\"vehicle_radius\": 0.0/\"vehicle_radius\": NaN/' envs/tiny.json"
bad "3-D map report, radius not a number" $S "envs/tiny.json: key 'obstacles[0].radius'" \
  "printf '%s' '{\"dimension\": 3, \"name\": \"tiny\", \"bounds\": {\"lo\": [-1, -1, -1],
   \"hi\": [3, 1, 1]}, \"target\": [2, 0, 0], \"obstacles\": [{\"type\": \"sphere\",
   \"center\": [1, 0, 0], \"quaternion\": [1, 0, 0, 0], \"radius\": \"x\"}]}' >envs/tiny.json"
bad "arc with a bad number" $S "saddle0__zero__0.csv: line 3: column 'x1': malformed number" \
  "sed -i '3s/^1,0,1.0,/1,0,1.o,/' arcs/tiny/hybrid/saddle/saddle0__zero__0.csv"
C=$OUT/$(printf 'd%.0s' $(seq 1 120))/$(printf 'e%.0s' $(seq 1 120))
bad "a long path, clipped" $S "e/trials.csv: line 16: not UTF-8" \
  "printf '\377\n' >>trials.csv"
C=$OUT/case
bad "plot_env.py: truncated env.json" plot_env.py "env.json: line 2, column 1: malformed JSON" \
  "printf '{\"bounds\":\n' >env.json"
bad "plot_env.py: targets not a list" plot_env.py "env.json: key 'targets' has bad value 5" \
  "sed 's/\"target\": \[2, 0\],/\"target\": [2, 0], \"targets\": 5,/' envs/tiny.json >env.json"
bad "plot_example51.py: non-UTF-8 sets.csv" plot_example51.py "sets.csv: line 2: not UTF-8" \
  "printf 'x1,x2,V1,V2,hC1,hC2,hD1,hD2\n0,0,\351\n' >sets.csv"
[ "$failures" -eq 0 ] || { echo "$failures bad-input case(s) failed"; exit 1; }
echo "plot_suite ok"

#!/usr/bin/env bash
# End-to-end tests of the soc command line: exit codes, error messages, output
# folders that appear whole or not at all, and byte-identical results whatever
# the thread count. Run by ctest with SOC_BIN (the executable) and SOC_SOURCE set.
source "$(dirname "$0")/lib.sh"

# --- help, version, usage errors
expect "help" 0 "maze" -- --help
expect "maze help" 0 "--set" -- maze --help
expect "version" 0 "^soc [0-9]+\.[0-9]+\.[0-9]+" -- --version
expect "no subcommand" 2 "subcommand" --
expect "unknown subcommand" 2 "soc --help" -- mazes
expect "a mistyped subcommand gets the nearest" 2 'did you mean "maze"' -- maz
expect "a mistyped option gets the nearest" 2 "did you mean --runs" -- maze --rusn 5
expect "unknown option" 2 "--bogus" -- maze --bogus
expect "runs must be positive" 2 "runs" -- maze --runs 0
expect "threads not a number" 2 "threads" -- maze --threads many

# --- configuration errors name the key and the place, exit 2 and leave nothing behind
cd "$work"
expect "unknown key lists the valid ones" 2 "--set: unknown key agents.frustration.laek \(did you mean leak\?\); valid keys in \[agents.frustration\]:.*leak" \
  -- maze --runs 2 --out out1 --set agents.frustration.laek=0.5
expect "wrong type" 2 "--set: agents.frustration.leak: expected a number, got string \"fast\"" \
  -- maze --runs 2 --out out1 --set agents.frustration.leak=fast
expect "out of range" 2 "agents.frustration.leak = -1 is out of range: must be >= 0" \
  -- maze --runs 2 --out out1 --set agents.frustration.leak=-1
expect "non-positive temperature floor" 2 "agents.frustration.floor = 0 is out of range: must be > 0" \
  -- maze --runs 2 --out out1 --set agents.frustration.floor=0
expect "a misspelt optional key: the nearest valid one, all of them listed" 2 \
  "unknown key agents.frustration.slowleak \(did you mean slow_leak\?\); valid keys in \[agents.frustration\]: .*minimum, .*slow_leak" \
  -- maze --runs 2 --quiet --out tslow --set agents.frustration.slowleak=0.1
expect "a slow integrator not slower than the fast one" 2 "configs/maze.toml:[0-9]*: \[agents.frustration\]: slow_leak must be above 0 and below leak" \
  -- maze --runs 2 --out out1 --set agents.frustration.slow_leak=1.5
expect "a negative prediction-error weight" 2 "agents.frustration.prediction_error = -1 is out of range: must be >= 0" \
  -- maze --runs 2 --out out1 --set agents.frustration.prediction_error=-1
expect "a minimum above the initial level" 2 "initial \(0\) must be >= minimum \(0.5\)" \
  -- maze --runs 2 --out out1 --set agents.frustration.minimum=0.5
# The named variant of the signal (configs/variants.toml) runs beside the paper's agents.
expect "configs/variants.toml runs" 0 "M1\[frustration-nonreward\]" -- maze --runs 3 --out variants --config "$src/configs/variants.toml"
cat > typo.toml <<TOML
[maze]
layouts = ["$src/data/mazes/m1.txt", "$src/data/mazes/m2.txt"]
capp = 3
[agents.greedy]
temperature = "constant"
value = 0.01
TOML
expect "unknown key in a file names file:line" 2 "typo.toml:3: unknown key maze.capp \(did you mean cap\?\); valid keys in \[maze\]: cap, cols, epochs, family" -- maze --config typo.toml --out out1
printf '...G...\n......\n' > ragged.txt
expect "bad maze file names file:line" 2 "ragged.txt:2: ragged row" \
  -- maze --runs 2 --out out1 --set 'maze.layouts=["ragged.txt"]' --set maze.switch_after=[]
expect "missing config file" 2 "typo2.toml" -- maze --config typo2.toml
expect "seed out of range" 2 "--seed 99999999999999999999: must be an integer" -- maze --seed 99999999999999999999
expect "seed not a number" 2 "--seed x1" -- maze --seed x1
expect "empty --out" 2 "output folder name is empty" -- maze --runs 2 --out ''
expect "--out the working folder" 2 "not the working folder" -- maze --runs 2 --out .
mkdir amaze
expect "a folder as a maze file" 2 "amaze: the maze file is not a regular file" \
  -- maze --runs 2 --out out1 --set 'maze.layouts=["amaze"]' --set maze.switch_after=[]
printf 'S.G\n' > small.txt
expect "layouts of different sizes name maze.layouts" 2 "maze.layouts: .*small.txt is 1x3" \
  -- maze --runs 2 --out out1 --set "maze.layouts=[\"$src/data/mazes/m1.txt\", \"small.txt\"]"
expect "bad body is a configuration error" 2 "body.torso = -1 is out of range: must be in \\(0, 1000\\]" -- reaching --runs 2 --out out1 --set body.torso=-1
expect "body limits in order" 2 "--set: body.lean_min: the lower limit body.lean_min = 50 is above the upper limit body.lean_max = 45" -- reaching --runs 2 --out out1 --set body.lean_min=50
expect "a reachable probe is refused" 2 "sessions.probe: the 47 cm object is within the seated body's reach" \
  -- reaching --runs 2 --out out1 --set sessions.probe=47
expect "the infants' probe must not be a close distance" 2 "protocol.probe: 37 cm is also a close distance" \
  -- infants --runs 2 --out out1 --set protocol.probe=37
expect "close distances must be reachable" 2 "protocol.close: 60 cm is out of the infant body's reach" \
  -- infants --runs 2 --out out1 --set protocol.close=[30,60] --set protocol.probe=70
expect "duplicate distances" 2 "sessions.distances: lists a distance twice" \
  -- reaching --runs 2 --out out1 --set sessions.distances=[30,30,60]
# A dead soc run's staging folder (its marker says so) is removed; a user's folder that
# only has such a name is not, nor does a name with a huge number break the run.
mkdir -p .out9.tmp-999999999 .out9.tmp-999999998 .out9.tmp-99999999999999999999
touch .out9.tmp-999999999/half.csv && echo precious > .out9.tmp-999999998/mine.csv
echo "soc-output-1 0123456789abcdef0123456789abcdef" > .out9.tmp-999999999/.soc-output
expect "a run beside a dead run's staging folder" 0 "wrote" -- maze --runs 2 --quiet --out out9
[ -e .out9.tmp-999999999 ] && bad "stale staging folder removed" || ok "stale staging folder removed"
[ "$(cat .out9.tmp-999999998/mine.csv)" = precious ] && ok "a look-alike user folder is kept" \
  || bad "a look-alike user folder is kept"
rm -rf out9 .out9.tmp-*
if [ -e out1 ] || ls -a | grep -q 'tmp-'; then bad "no output left after errors" "$(ls -a)"; else ok "no output left after errors"; fi
mkdir foreign && echo precious > foreign/notes.txt
expect "refuses to replace a foreign folder" 2 "not a soc output" -- maze --runs 2 --out foreign
[ "$(cat foreign/notes.txt)" = precious ] && ok "foreign folder untouched" || bad "foreign folder untouched"
mkdir webapp && echo '{"name": "my-web-app"}' > webapp/manifest.json && echo precious > webapp/notes.txt
expect "refuses a folder whose manifest.json is not soc's" 2 "not a soc output" -- maze --runs 2 --out webapp
[ "$(cat webapp/notes.txt)" = precious ] && ok "that folder untouched" || bad "that folder untouched"

# A run stopped by SIGTERM or SIGINT removes its staging folder and leaves no output. One
# killed outright (SIGKILL) leaves its staging folder, which the next run with the same
# --out removes. (set -m: a background job of a script would otherwise ignore SIGINT.)
for sig in TERM INT KILL; do
  mkdir killtest && (
    set -m
    cd killtest || exit 1
    "$soc" maze --runs 20000 --threads 1 --quiet --out k >/dev/null 2>&1 &
    pid=$!
    trap 'kill -KILL "$pid" 2>/dev/null' EXIT  # never left running
    for _ in $(seq 600); do ls -a | grep -q '^\.k\.tmp-' && break; sleep 0.1; done
    ls -a | grep -q '^\.k\.tmp-' || echo "$sig: no staging folder seen" >&2
    kill -"$sig" "$pid"; wait "$pid" 2>/dev/null
    rc=$?
    [ -e k ] && echo "$sig: output folder exists" >&2
    if [ "$sig" = KILL ]; then
      ls -a | grep -q '^\.k\.tmp-' || echo "KILL: no staging folder left to sweep" >&2
      "$soc" maze --runs 2 --quiet --out k >/dev/null 2>&1 || echo "KILL: the next run failed" >&2
      [ -s k/steps.csv ] || echo "KILL: the next run wrote nothing" >&2
    else
      [ "$rc" -eq $((128 + $(kill -l "$sig"))) ] || echo "$sig: exit $rc" >&2
    fi
    ls -a | grep -q '^\.k\.tmp-' && echo "$sig: a staging folder is left" >&2
    true
  ) 2>killtest.err
  [ ! -s killtest.err ] && ok "SIG$sig in the middle of a run leaves no output and no staging folder" \
    || bad "SIG$sig in the middle of a run" "$(cat killtest.err)"
  rm -rf killtest killtest.err
done

# --- a small run: the outputs, the claims, determinism across thread counts
expect "small run" 0 "M4" -- maze --runs 12 --threads 1 --quiet --out t1
for f in steps.csv summary.csv claims.csv manifest.json fig5.svg fig5.png fig5.gp; do
  [ -s "t1/$f" ] && ok "t1/$f written" || bad "t1/$f written"
done
head -1 t1/steps.csv | grep -qx 'agent,run,epoch,steps,reached,frustration_mean,regime' && ok "steps.csv header" || bad "steps.csv header" "$(head -1 t1/steps.csv)"
[ "$(wc -l < t1/steps.csv)" -eq $((4 * 12 * 140 + 1)) ] && ok "steps.csv rows" || bad "steps.csv rows" "$(wc -l < t1/steps.csv)"
head -1 t1/summary.csv | grep -qx 'agent,epoch,mean,ci_low,ci_high,median,capped_fraction' && ok "summary.csv header" || bad "summary.csv header"
grep -q '"runs": 12' t1/manifest.json && grep -q '"leak": 1.0' t1/manifest.json && ok "manifest has the resolved configuration" || bad "manifest has the resolved configuration" "$(head -30 t1/manifest.json)"
grep -q '"stepper": {' t1/manifest.json && grep -q '"frustration": "float lanes"' t1/manifest.json \
  && grep -q '"target": "' t1/manifest.json && ok "manifest records what stepped the runs" \
  || bad "manifest records what stepped the runs" "$(grep -A8 '"engine"' t1/manifest.json)"
config_sha=$(sha256sum "$SOC_SOURCE/configs/maze.toml" | cut -d' ' -f1)
m1_sha=$(sha256sum "$SOC_SOURCE/data/mazes/m1.txt" | cut -d' ' -f1)
grep -q "\"sha256\": \"$config_sha\"" t1/manifest.json && grep -q "\"sha256\": \"$m1_sha\"" t1/manifest.json \
  && grep -q '"compiler": "' t1/manifest.json && grep -q '"build_type": "' t1/manifest.json \
  && ok "manifest hashes the input files and names the build" \
  || bad "manifest hashes the input files and names the build" "$(grep -A20 '"inputs"' t1/manifest.json)"
expect "--agents runs only those agents" 0 "wrote" -- maze --runs 2 --quiet --out tagents --agents frustration,constant-0.1
[ "$(tail -n +2 tagents/summary.csv | cut -d, -f1 | sort -u | tr '\n' ' ')" = "constant-0.1 frustration " ] \
  && ! grep -q 'annealed-0.001' tagents/steps.csv && ok "--agents: the tables hold those agents alone" \
  || bad "--agents: the tables hold those agents alone" "$(cut -d, -f1 tagents/summary.csv | sort -u)"
expect "--agents with a misspelt name" 2 'did you mean "frustration"' -- maze --runs 2 --quiet --out tagents2 --agents frustraton
[ ! -e tagents2 ] && ok "--agents with a misspelt name writes nothing" || bad "--agents with a misspelt name writes nothing"
# compare's [sweep.values] name every agent; those --agents leaves out are not typos, a misspelt one is.
expect "compare --agents two of them" 0 "wrote" -- compare --agents frustration,epsilon-greedy --runs 2 --quiet --out tcmpa
expect "compare --agents: a misspelt [sweep.values] key is still one" 2 "unknown key sweep.values.frustraton \(did you mean frustration\?\)" \
  -- compare --agents frustration --runs 2 --quiet --out tcmpb --set 'sweep.values.frustraton=[1.0]'
expect "--agents where there are none" 2 "has no \[agents\]" -- reaching --runs 2 --quiet --out tagents3 --agents x
# --print-config: the resolved TOML, every default included, nothing run or written; and it is a
# configuration that runs the same runs.
"$soc" maze --print-config --runs 3 --set maze.cap=3000 > printed.toml 2>printed.err
code=$?
[ "$code" -eq 0 ] && grep -q '^cap = 3000' printed.toml && grep -q '^\[agents.frustration\]' printed.toml \
  && grep -q '^leak = 1' printed.toml && [ ! -e results ] && ok "--print-config prints the resolved TOML and writes nothing" \
  || bad "--print-config prints the resolved TOML and writes nothing" "exit $code: $(head -20 printed.toml) $(cat printed.err)"
setup "maze --out tprinted" -- maze --config printed.toml --quiet --out tprinted
setup "maze --out tunprinted" -- maze --runs 3 --set maze.cap=3000 --quiet --out tunprinted
cmp -s tprinted/steps.csv tunprinted/steps.csv && ok "the printed configuration runs the same runs" \
  || bad "the printed configuration runs the same runs"
expect "--print-config checks the configuration" 2 "maze.capp" -- maze --print-config --set maze.capp=3
expect "run.engine must be float, double, reference or lanes" 2 "run.engine" -- maze --runs 2 --quiet --out tbad --set 'run.engine="fast"'
[ ! -e tbad ] && ok "a bad run.engine writes nothing" || bad "a bad run.engine writes nothing"
expect "the double lanes run" 0 "wrote" -- maze --runs 2 --quiet --out tdouble --set 'run.engine="double"'
expect "lanes, the double lanes' old name, runs" 0 "wrote" -- maze --runs 2 --quiet --out tlanes --set 'run.engine="lanes"'
cmp -s tdouble/steps.csv tlanes/steps.csv && ok "lanes are the double lanes" || bad "lanes are the double lanes"
grep -q '"frustration": "double lanes"' tdouble/manifest.json && ok "the manifest names the double lanes" \
  || bad "the manifest names the double lanes" "$(grep -A8 '"stepper"' tdouble/manifest.json)"
expect "the reference engine runs" 0 "wrote" -- maze --runs 2 --quiet --out tref --set 'run.engine="reference"'
grep -q '"frustration": "reference"' tref/manifest.json && ok "manifest says reference" || bad "manifest says reference"
setup "maze --out t2" -- maze --runs 12 --threads 2 --quiet --out t2
cmp -s t1/steps.csv t2/steps.csv && cmp -s t1/summary.csv t2/summary.csv && cmp -s t1/claims.csv t2/claims.csv \
  && ok "same seed, 1 and 2 threads: identical bytes" || bad "same seed, 1 and 2 threads: identical bytes"
setup "maze --out t3" -- maze --runs 12 --seed 7 --quiet --out t3
if [ -s t3/steps.csv ] && ! cmp -s t1/steps.csv t3/steps.csv; then ok "another seed differs"; else bad "another seed differs"; fi
# A completed run exits 0 whatever its claims say; --strict exits 1 on a failed claim. An annealed
# agent whose temperature never falls below 1 does not get stuck after the switch: M2 fails.
expect "a failed claim: the run completed, exit 0" 0 "M2 +FAIL" -- maze --runs 2 --quiet --out tfail \
  --set 'agents."annealed-0.001".floor=1'
grep -q '^M2,.*,false,test,' tfail/claims.csv && ok "the failed claim is in claims.csv" \
  || bad "the failed claim is in claims.csv" "$(cat tfail/claims.csv)"
expect "--strict: a failed claim exits 1" 1 "M2: measured" -- maze --runs 2 --quiet --out tfail --strict \
  --set 'agents."annealed-0.001".floor=1'
[ -s tfail/steps.csv ] && ok "--strict: the run is written all the same" || bad "--strict: the run is written all the same"
expect "--strict with every claim passing exits 0" 0 "4 of 4 tested claims reproduced" -- maze --runs 2 --quiet --out tfail \
  --strict --agents frustration,annealed-0.001
expect "a two-sided claim prints its band" 0 "M4 +FAIL +0\.[0-9]+ .* in \[0.5, 1\]" -- maze --runs 4 --quiet --out tband
# --strict, for every experiment and replicate: exit 1 exactly when claims.csv holds a failed claim
# (a test claim not reproduced or undecided, a by-construction one whose value misses; whatever
# the claims of a 3-run run say), 0 otherwise, and the run written either way. Both
# outcomes must occur among these runs, so the check cannot pass on one branch alone.
strict_seen=""
for e in maze compare reaching infants helplessness replicate; do
  "$soc" "$e" --runs 3 --quiet --strict --out "strict_$e" >"strict_$e.log" 2>&1
  code=$?
  failed=$(python3 -c 'import csv, sys; print(sum((r["verdict"] in ("not reproduced", "undecided")) if r["kind"] == "test" else r["pass"] == "false" for f in sys.argv[1:] for r in csv.DictReader(open(f))))' \
    $(ls "strict_$e"/claims.csv "strict_$e"/*/claims.csv 2>/dev/null))
  want=$([ "$failed" -gt 0 ] && echo 1 || echo 0)
  strict_seen="$strict_seen $want"
  [ "$code" -eq "$want" ] && [ -s "strict_$e/manifest.json" ] \
    && ok "--strict: $e exits $code with $failed failed claims, its run written" \
    || bad "--strict: $e exits $code with $failed failed claims (expected $want)" "$(tail -5 "strict_$e.log")"
done
grep -qw 0 <<<"$strict_seen" && grep -qw 1 <<<"$strict_seen" && ok "--strict: runs with and without a failed claim" \
  || bad "--strict: only one outcome among the runs ($strict_seen)"
# --print-config, for every experiment: the printed configuration runs the same runs, file for file.
for e in maze compare reaching infants helplessness; do
  "$soc" "$e" --print-config --runs 3 >"printed_$e.toml" 2>"printed_$e.err" || bad "--print-config: $e" "$(cat "printed_$e.err")"
  setup "$e --config printed_$e.toml" -- "$e" --config "printed_$e.toml" --quiet --out "pc_$e"
  setup "$e --runs 3" -- "$e" --runs 3 --quiet --out "npc_$e"
  diffs=""
  files=$(cd "npc_$e" && ls *.csv)
  for f in $files; do cmp -s "npc_$e/$f" "pc_$e/$f" || diffs="$diffs $f"; done
  [ -n "$files" ] && [ -z "$diffs" ] && [ "$(cd "pc_$e" && ls *.csv)" = "$files" ] \
    && ok "--print-config: $e's printed configuration runs the same runs ($(wc -w <<<"$files") tables)" \
    || bad "--print-config: $e's printed configuration runs other runs:$diffs" "$(ls "pc_$e" "npc_$e")"
done
# Exit 3, any other failure: a write that fails (a file size limit, with SIGXFSZ ignored, so writes
# fail with EFBIG) names the file, and the half-written output is removed.
out=$(trap '' XFSZ; ulimit -f 100; "$soc" maze --runs 20 --quiet --out tfull 2>&1)
code=$?
[ "$code" -eq 3 ] && grep -q "steps.csv: write error" <<<"$out" && [ -z "$(ls -a | grep -E '^\.?tfull')" ] \
  && ok "a failed write: exit 3, the file named, nothing left" || bad "a failed write (exit $code)" "$out $(ls -a | grep tfull)"
# --yes: a run past the limits goes ahead. A cap of 10^9 steps on a maze the agent has learned asks
# for 2.8e11 steps it will not take; traces of a 10^6 cap, 20.9 GiB it will not write.
onemaze=(--agents frustration --set "maze.layouts=[\"$src/data/mazes/m1.txt\"]" --set 'maze.switch_after=[]')
expect "past 10^11 steps: refused" 2 "up to 2.8e\+11 agent steps.*pass --yes" -- maze --runs 2 --quiet --out tyes \
  "${onemaze[@]}" --set maze.cap=1000000000
expect "past 10^11 steps with --yes: runs" 0 "1 of 1 tested claims reproduced" -- maze --runs 2 --quiet --out tyes \
  "${onemaze[@]}" --set maze.cap=1000000000 --yes
expect "past 8 GiB and a 1 GiB trace: refused" 2 "about 20.9 GiB of results.*a trace of about 20.9 GiB" -- maze --runs 2 \
  --quiet --out tyes2 "${onemaze[@]}" --set maze.cap=1000000 --set output.trace_runs=2
expect "past 8 GiB and a 1 GiB trace with --yes: runs" 0 "wrote" -- maze --runs 2 --out tyes2 "${onemaze[@]}" \
  --set maze.cap=1000000 --set output.trace_runs=2 --yes
[ -s tyes2/trace.csv ] && ok "--yes: the trace written" || bad "--yes: the trace written" "$(ls tyes2)"
# A run that would take hours goes ahead with --yes (stopped here after 3 s: nothing left behind).
timeout 3 "$soc" maze --runs 10000000 --agents frustration --quiet --yes --out tlong >tlong.log 2>&1
code=$?
[ "$code" -eq 124 ] && [ -z "$(ls -a | grep -E '^\.?tlong($|\.tmp)')" ] && ok "10^7 runs with --yes start, and SIGTERM leaves nothing" \
  || bad "10^7 runs with --yes (exit $code)" "$(cat tlong.log; ls -a | grep tlong)"
# --config is layered over the experiment's own configuration, key by key: [maze] alone keeps the
# paper's agents; a new agent is added beside them, [agents] replace = true keeps the file's only;
# its relative paths are relative to the file.
mkdir -p layer
printf '[maze]\ncap = 3000\n' > layer/cap.toml
expect "--config with [maze] alone" 0 "wrote" -- maze --config layer/cap.toml --runs 2 --quiet --out tlayer
[ "$(cut -d, -f1 tlayer/summary.csv | sort -u | tr '\n' ' ')" = "agent annealed-0.001 annealed-0.05 constant-0.1 frustration " ] \
  && grep -q '"cap": 3000' tlayer/manifest.json && ok "--config [maze] alone: the paper's agents, the file's cap" \
  || bad "--config [maze] alone: the paper's agents, the file's cap" "$(cut -d, -f1 tlayer/summary.csv | sort -u)"
grep -q 'configs/maze.toml' tlayer/manifest.json && grep -q 'layer/cap.toml' tlayer/manifest.json \
  && ok "--config layered: both files hashed in the manifest" || bad "--config layered: both files hashed in the manifest"
cp "$src/data/mazes/m1.txt" "$src/data/mazes/m2.txt" layer/
printf '[maze]\nlayouts = ["m2.txt", "m1.txt"]\n[agents]\nreplace = true\n[agents.mine]\ntemperature = "constant"\nvalue = 0.2\n' > layer/mine.toml
expect "--config with [agents] replace = true" 0 "wrote" -- maze --config layer/mine.toml --runs 2 --quiet --out tmine
[ "$(cut -d, -f1 tmine/summary.csv | sort -u | tr '\n' ' ')" = "agent mine " ] \
  && grep -q 'layer/m2.txt' tmine/manifest.json && ok "--config replace = true: the file's agents only; paths relative to the file" \
  || bad "--config replace = true: the file's agents only; paths relative to the file" "$(cut -d, -f1 tmine/summary.csv | sort -u)"
agents_of() { "$soc" maze --print-config --config "$1" | grep '^\[agents\.' | grep -v regimes | tr '\n' ' '; }
paper_agents="[agents.'annealed-0.001'] [agents.'annealed-0.05'] [agents.'constant-0.1'] [agents.frustration] "
printf '[agents.const05]\ntemperature = "constant"\nvalue = 0.5\n' > layer/add.toml
[ "$(agents_of layer/add.toml)" = "[agents.'annealed-0.001'] [agents.'annealed-0.05'] [agents.const05] [agents.'constant-0.1'] [agents.frustration] " ] \
  && ok "--config: a new agent is added beside the paper's" || bad "--config: a new agent is added beside the paper's" "$(agents_of layer/add.toml)"
# One key of one agent: --print-config differs from the default's in that line alone.
printf '[agents.frustration]\nleak = 0.5\n' > layer/leak.toml
changed=$(diff <("$soc" maze --print-config) <("$soc" maze --print-config --config layer/leak.toml) | grep '^[<>]')
[ "$changed" = "$(printf '< leak = 1.0\n> leak = 0.5')" ] && [ "$(agents_of layer/leak.toml)" = "$paper_agents" ] \
  && ok "--config: [agents.frustration] leak = 0.5 changes that key alone" \
  || bad "--config: [agents.frustration] leak = 0.5 changes that key alone" "$changed"
expect "--config: one key of one agent runs" 0 "wrote" -- maze --config layer/leak.toml --runs 2 --quiet --out tleak
grep -q '"leak": 0.5' tleak/manifest.json && ok "--config: the run used leak 0.5" || bad "--config: the run used leak 0.5"
# An entry of another kind (another temperature) under an existing name replaces it whole.
printf '[agents.frustration]\ntemperature = "constant"\nvalue = 0.2\n' > layer/kind.toml
section=$("$soc" maze --print-config --config layer/kind.toml | sed -n '/^\[agents.frustration\]/,/^$/p')
grep -q "temperature = 'constant'" <<<"$section" && ! grep -q '^leak' <<<"$section" \
  && ok "--config: another temperature under an existing name is a new agent" \
  || bad "--config: another temperature under an existing name is a new agent" "$section"
printf '[agents]\nreplace = "yes"\n' > layer/badreplace.toml
expect "--config: replace must be a boolean" 2 "layer/badreplace.toml:2: agents.replace: must be true" \
  -- maze --config layer/badreplace.toml --runs 2 --quiet --out tbadreplace
# The same for the other named tables: a compare maze, an infants group, a helplessness response.
printf '[mazes.blocking]\nepochs = 100\n' > layer/maze.toml
"$soc" compare --print-config --config layer/maze.toml > layer/maze.out
grep -q '^\[mazes.shortcut\]' layer/maze.out && sed -n '/^\[mazes.blocking\]/,/^$/p' layer/maze.out | grep -q '^epochs = 100' \
  && sed -n '/^\[mazes.blocking\]/,/^$/p' layer/maze.out | grep -q '^switch_after' \
  && ok "--config: [mazes.blocking] epochs = 100 keeps its layouts and the other mazes" \
  || bad "--config: [mazes.blocking] epochs = 100 keeps its layouts and the other mazes" "$(head -40 layer/maze.out)"
printf '[groups.walkers]\nlabel = "walking"\n' > layer/group.toml
"$soc" infants --print-config --config layer/group.toml > layer/group.out
[ "$(grep -c '^\[groups\.[a-z_]*\]$' layer/group.out)" -eq 4 ] && grep -q "^label = 'walking'" layer/group.out \
  && ok "--config: one key of one infant group" || bad "--config: one key of one infant group" "$(grep -A3 groups layer/group.out)"
printf '[maze]\ncapp = 3\n' > layer/typo.toml
expect "--config layered: a typo names its file and line" 2 "layer/typo.toml:2: unknown key maze.capp" \
  -- maze --config layer/typo.toml --runs 2 --quiet --out ttypo
# Traces: every step of the first runs, the same runs as steps.csv, and the Fig. 3-style figure.
expect "output.trace_runs writes trace.csv" 0 "wrote" -- maze --runs 3 --quiet --out ttrace --set output.trace_runs=1 \
  --agents frustration,constant-0.1
[ "$(head -1 ttrace/trace.csv)" = "agent,run,epoch,step,state,action,outcome,frustration,temperature,regime" ] \
  && [ -s ttrace/trace.svg ] && [ -s ttrace/trace.png ] && ok "trace.csv and the trace figure" \
  || bad "trace.csv and the trace figure" "$(ls ttrace; head -2 ttrace/trace.csv)"
setup "maze --out tnotrace" -- maze --runs 3 --quiet --out tnotrace --agents frustration,constant-0.1
cmp -s ttrace/steps.csv tnotrace/steps.csv && ok "tracing changes no run" || bad "tracing changes no run"
# Each traced run's steps per epoch, counted from trace.csv, are steps.csv's (capped epochs: cap + 1).
awk -F, 'NR > 1 { n[$1 "," $3]++ } END { for (k in n) print k "," n[k] }' ttrace/trace.csv | sort > trace_counts
awk -F, 'NR > 1 && $2 == 0 { print $1 "," $3 "," ($5 ? $4 : $4 - 1) }' ttrace/steps.csv | sort > steps_counts
cmp -s trace_counts steps_counts && ok "trace.csv has every step of the traced runs" \
  || bad "trace.csv has every step of the traced runs" "$(diff trace_counts steps_counts | head -5)"
expect "trace_runs past the runs" 2 "output.trace_runs: traces 5 runs" -- maze --runs 3 --quiet --out ttrace2 \
  --set output.trace_runs=5
rm ttrace/trace.svg
expect "plot redraws the trace figure" 0 "redrew" -- plot ttrace
[ -s ttrace/trace.svg ] && ok "plot redrew trace.svg" || bad "plot redrew trace.svg"
expect "the annealing clock is steps or epochs" 2 'clock: "epoch" is not one of: steps, epochs' \
  -- maze --runs 2 --quiet --out tclock --set 'agents."annealed-0.05".clock="epoch"'
expect "the per-epoch annealing clock runs" 0 "M4 " -- maze --runs 2 --quiet --out tclock \
  --set 'agents."annealed-0.05".clock="epochs"'
grep -q '"clock": "epochs"' tclock/manifest.json && ok "the clock in the manifest" || bad "the clock in the manifest"
# A generated changing maze instead of the layout files (envs/maze_family.hpp).
expect "a generated maze family runs" 0 "M5 " -- maze --runs 2 --quiet --out tfam --set 'maze.family="two-wall"' \
  --set maze.maze_seed=4 --set maze.rows=9 --set maze.cols=11
[ "$(sed -n 2p tfam/layouts.csv | cut -d, -f5,6)" = "9,11" ] && [ -s tfam/layout1.txt ] && [ -s tfam/layout2.txt ] \
  && ok "the generated layouts are written" || bad "the generated layouts are written" "$(ls tfam; cat tfam/layouts.csv)"
"$soc" maze --runs 2 --quiet --out tfam2 --set 'maze.family="two-wall"' --set maze.maze_seed=4 --set maze.rows=9 \
  --set maze.cols=11 >/dev/null 2>&1
cmp -s tfam/layout1.txt tfam2/layout1.txt && cmp -s tfam/steps.csv tfam2/steps.csv \
  && ok "the same maze seed, the same maze and runs" || bad "the same maze seed, the same maze and runs"
"$soc" maze --runs 1 --quiet --out tfam3 --set 'maze.layouts=["tfam/layout1.txt", "tfam/layout2.txt"]' --set maze.epochs=5 \
  --set 'maze.switch_after=[2]' >/dev/null 2>&1 && ok "a generated layout is a maze file" || bad "a generated layout is a maze file"
expect "an unknown family" 2 'maze.family: "spiral" is not one of: , blocking, shortcut, two-wall' \
  -- maze --runs 2 --quiet --out tfam4 --set 'maze.family="spiral"'
expect "a generated maze too small" 2 "maze.rows: a generated maze's side is 0" \
  -- maze --runs 2 --quiet --out tfam4 --set 'maze.family="blocking"' --set maze.rows=4
expect "--runs names what it wants" 2 'expected an integer from 1 to 10000000, got "abc"' -- maze --runs abc
expect "--runs past the range" 2 'expected an integer from 1 to 10000000, got "1e99"' -- maze --runs 1e99
"$soc" maze --runs 2 --quiet --out t4 --set agents.frustration.leak=0.5 >t4.log 2>&1
code=$?
[ "$code" -eq 0 ] && grep -q "wrote t4" t4.log && ok "--set reaches the agents" \
  || bad "--set reaches the agents" "exit $code: $(cat t4.log)"
grep -q '"leak": 0.5' t4/manifest.json && ok "--set value in the manifest" || bad "--set value in the manifest"
expect "rerun replaces its own output" 0 "wrote" -- maze --runs 2 --quiet --out t4
rm t1/fig5.svg t1/fig5.png
expect "plot redraws" 0 "redrew" -- plot t1
[ -s t1/fig5.svg ] && [ -s t1/fig5.png ] && ok "plot wrote fig5" || bad "plot wrote fig5"
expect "plot of a non-output" 2 "manifest" -- plot foreign
cat > one_agent.toml <<TOML
[maze]
layouts = ["$src/data/mazes/m1.txt", "$src/data/mazes/m2.txt"]
[agents]
replace = true
[agents.frustration]
temperature = "frustration"
TOML
expect "missing agents: the paper's claims are skipped, not lost" 0 "M2 +SKIP" \
  -- maze --config one_agent.toml --runs 2 --quiet --out t5
grep -q '^M2,.*skipped' t5/claims.csv && ok "skipped claim in claims.csv" || bad "skipped claim in claims.csv" "$(cat t5/claims.csv)"

# --- the reaching robot
expect "reaching run" 0 "R3b" -- reaching --runs 20 --threads 1 --quiet --out r1
for f in trials.csv sessions.csv summary.csv probe.csv claims.csv manifest.json fig6.svg fig6.png fig7.svg fig7.png; do
  [ -s "r1/$f" ] && ok "r1/$f written" || bad "r1/$f written"
done
head -1 r1/trials.csv | grep -qx 'run,session,trial,distance_cm,reached_for,success,prediction,frustration,regime' \
  && ok "trials.csv header" || bad "trials.csv header" "$(head -1 r1/trials.csv)"
setup "reaching --out r2" -- reaching --runs 20 --threads 2 --quiet --out r2
cmp -s r1/trials.csv r2/trials.csv && cmp -s r1/summary.csv r2/summary.csv && ok "reaching: identical bytes on 1 and 2 threads" \
  || bad "reaching: identical bytes on 1 and 2 threads"

# --- soc replicate, small: every file, every header, every link of the report
expect "replicate" 0 "the paper's results: [0-9]+ of [0-9]+ tested claims reproduced.*hold by construction; report: rep/report.md" \
  -- replicate --runs 30 --quiet --out rep
for f in maze/steps.csv maze/summary.csv maze/claims.csv maze/manifest.json maze/fig5.svg maze/fig5.png \
         reaching/trials.csv reaching/sessions.csv reaching/summary.csv reaching/probe.csv reaching/claims.csv \
         reaching/manifest.json reaching/fig6.svg reaching/fig6.png reaching/fig7.svg reaching/fig7.png \
         infants/trials.csv infants/infants.csv infants/summary.csv infants/claims.csv infants/manifest.json \
         infants/fig2.svg infants/fig2.png helplessness/epochs.csv helplessness/summary.csv helplessness/agents.csv \
         helplessness/entropy.csv helplessness/claims.csv helplessness/manifest.json helplessness/helplessness_successes.svg \
         helplessness/helplessness_successes.png helplessness/helplessness_regimes.svg \
         helplessness/helplessness_regimes.png helplessness/helplessness_entropy.svg \
         helplessness/helplessness_entropy.png manifest.json report.md; do
  [ -s "rep/$f" ] && ok "rep/$f" || bad "rep/$f"
done
header_is() { [ "$(head -1 "rep/$1")" = "$2" ] && ok "header of $1" || bad "header of $1" "$(head -1 "rep/$1")"; }
header_is maze/steps.csv "agent,run,epoch,steps,reached,frustration_mean,regime"
header_is maze/summary.csv "agent,epoch,mean,ci_low,ci_high,median,capped_fraction"
header_is reaching/trials.csv "run,session,trial,distance_cm,reached_for,success,prediction,frustration,regime"
header_is reaching/sessions.csv "run,session,stage,mean_frustration,failures_to_give_up,censored"
header_is reaching/summary.csv "session,trial,global_trial,stage,frustration_mean,ci_low,ci_high,reach_rate"
header_is reaching/probe.csv "stage,presentation,prediction_mean,ci_low,ci_high,samples"
header_is infants/trials.csv "cohort,group,infant,sequence,trial,distance_cm,reached"
header_is infants/infants.csv "cohort,group,infant,far_interest,frustration"
header_is infants/summary.csv "group,label,walking,distance_cm,time,percent_reach,ci_low,ci_high,cohort_low,cohort_high"
header_is helplessness/epochs.csv "agent,run,epoch,goal_cm,successes,reaches,mean_frustration,control,frustrated,helpless,elation"
header_is helplessness/summary.csv "agent,epoch,successes_mean,ci_low,ci_high,goal_cm_mean,control,frustrated,helpless,elation"
header_is helplessness/agents.csv "agent,measure,mean,ci_low,ci_high"
header_is helplessness/entropy.csv "agent,frustration_low,frustration_high,entropy_mean,attempts"
rm rep/maze/fig5.png
expect "plot redraws a replicate folder" 0 "redrew" -- plot rep
[ -s rep/maze/fig5.png ] && ok "plot rep: fig5 back" || bad "plot rep: fig5 back"
expect "replicate replaces its own earlier output" 0 "tested claims reproduced" -- replicate --runs 10 --quiet --out rep
grep -q '^## Beyond the paper' rep/report.md && ok "report.md: beyond the paper" || bad "report.md: beyond the paper"
for f in rep/*/claims.csv; do
  header_is "${f#rep/}" "id,description,value,comparison,threshold,pass,kind,threshold_high,paper,why,value_low,value_high,verdict,difference_low,difference_high"
done
# Every claim says its kind, and every by-construction claim why.
awk -F, 'FNR > 1 && $0 !~ /,test,/ && $0 !~ /,by-construction,/ { bad = 1 } END { exit bad }' rep/*/claims.csv \
  && ok "every claim has its kind" || bad "every claim has its kind"
grep -q '^"\?R3b.*,by-construction,.*onset_level' rep/reaching/claims.csv && grep -q 'by-construction' rep/infants/claims.csv \
  && ok "R3b and I1 hold by construction, with why" || bad "R3b and I1 hold by construction, with why" "$(cat rep/reaching/claims.csv)"
grep -q "tested claims reproduced" rep/report.md \
  && grep -q "| reproduced | not reproduced | undecided | by construction |" rep/report.md \
  && grep -q "| claim | measured | interval |" rep/report.md \
  && ! grep -q "claims pass" rep/report.md && ok "report.md counts reproduced, not reproduced, undecided, by construction" \
  || bad "report.md counts reproduced, not reproduced, undecided, by construction" "$(head -5 rep/report.md)"
# Every CSV parses: each row has as many cells as its header (quoted cells may hold commas).
for f in rep/*/*.csv; do
  if python3 - "$f" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
sys.exit(0 if len(rows) > 1 and all(len(r) == len(rows[0]) for r in rows) else 1)
PY
  then ok "parses: $f"; else bad "parses: $f"; fi
done
links=$(grep -oE '\]\([^)]+\)' rep/report.md | sed -E 's/^\]\((.*)\)$/\1/')
[ -n "$links" ] && ok "report.md has links" || bad "report.md has links"
missing=""
for l in $links; do [ -e "rep/$l" ] || missing="$missing $l"; done
[ -z "$missing" ] && ok "report.md links only to files that exist" || bad "report.md links only to files that exist" "$missing"
grep -q '| M4 |' rep/report.md && grep -q '| R2 |' rep/report.md && grep -q 'I2\[walkers,3\]' rep/report.md \
  && ok "report.md has the claims" || bad "report.md has the claims"

# --- soc compare, small, and its sweep
expect "compare" 0 "claims: none" -- compare --runs 4 --quiet --out cmp
for f in curves.csv metrics.csv ranking.csv claims.csv manifest.json compare_blocking.svg compare_shortcut.png \
         compare_detour.svg compare_large.png compare_recovery.svg compare_recovery.png; do
  [ -s "cmp/$f" ] && ok "cmp/$f" || bad "cmp/$f"
done
[ "$(head -1 cmp/metrics.csv)" = "maze,agent,metric,mean,ci_low,ci_high,runs,never" ] && ok "metrics.csv header" || bad "metrics.csv header"
# The metrics: one row per maze, agent and metric; intervals around their means; counts in range;
# and the ordering no reading of the results can do without (at 4 runs, far from any margin).
if python3 - cmp/metrics.csv <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
problems = []
if len(rows) != 4 * 7 * 5:
    problems.append(f"{len(rows)} rows, expected {4 * 7 * 5}")
for r in rows:
    if "nan" in (r["mean"], r["ci_low"], r["ci_high"]):
        problems.append(f"nan written (a value with none is an empty field): {r}")
    if r["mean"] == "":  # no run recovered: no value, and no interval either
        if r["ci_low"] != "" or r["ci_high"] != "":
            problems.append(f"an interval without a mean: {r}")
        continue
    m, lo, hi = (float(r[k]) for k in ("mean", "ci_low", "ci_high"))
    if not lo <= m <= hi:
        problems.append(f"interval [{lo}, {hi}] misses mean {m}: {r}")
    if not 0 <= int(r["never"]) <= 4 or not 0 <= int(r["runs"]) <= 4:
        problems.append(f"counts out of range: {r}")
capped = {r["agent"]: float(r["mean"]) for r in rows
          if r["maze"] == "blocking" and r["metric"] == "capped_fraction_after"}
if not capped["dyna-q+"] < capped["frustration"] < capped["annealed-0.05"]:
    problems.append(f"blocking, capped fraction after the change: {capped}")
print("\n".join(problems))
sys.exit(1 if problems else 0)
PY
then ok "metrics.csv: rows, intervals, counts, ordering"; else bad "metrics.csv: rows, intervals, counts, ordering"; fi
[ "$(grep -c '^all (mean rank),' cmp/ranking.csv)" -eq 7 ] && ok "ranking.csv: a mean rank per agent" || bad "ranking.csv: a mean rank per agent"
expect "compare --sweep" 0 "wrote" -- compare --sweep --quiet --out cmps --set sweep.runs=2
[ "$(wc -l < cmps/sweep.csv)" -eq $((1 + 4 + 5 + 5 + 5 + 5 + 4 + 5)) ] && ok "sweep.csv: a row per agent and value" || bad "sweep.csv rows" "$(wc -l < cmps/sweep.csv)"
[ -s cmps/compare_sweep.png ] && ok "sweep figure" || bad "sweep figure"
sweep_runs_of() { python3 -c 'import json, sys; m = json.load(open(sys.argv[1])); print(m["runs"], m["config"]["sweep"]["runs"])' "$1"; }
expect "compare --sweep --runs" 0 "wrote" -- compare --sweep --runs 1 --quiet --out cmps1
[ "$(sweep_runs_of cmps1/manifest.json)" = "1 1" ] && ok "--runs is the sweep's runs, in the manifest" \
  || bad "--runs is the sweep's runs, in the manifest" "$(sweep_runs_of cmps1/manifest.json)"
expect "compare --sweep --runs, --set sweep.runs wins" 0 "wrote" -- compare --sweep --runs 1 --set sweep.runs=2 --quiet --out cmps2
[ "$(sweep_runs_of cmps2/manifest.json)" = "2 2" ] && ok "--set sweep.runs wins over --runs" \
  || bad "--set sweep.runs wins over --runs" "$(sweep_runs_of cmps2/manifest.json)"
expect "--sweep is a compare option only" 2 "sweep" -- maze --sweep

# soc continuing: Sutton & Barto's blocking maze by default, the shortcut maze from its config.
expect "continuing" 0 "C1 " -- continuing --runs 4 --quiet --out cont
for f in layouts.csv episodes.csv runs.csv cumulative.csv versus.csv claims.csv manifest.json cumulative.svg cumulative.png; do
  [ -s "cont/$f" ] && ok "cont/$f" || bad "cont/$f"
done
[ "$(head -1 cont/cumulative.csv)" = "agent,step,mean,ci_low,ci_high" ] && ok "cumulative.csv header" \
  || bad "cumulative.csv header" "$(head -1 cont/cumulative.csv)"
# A row every 25 steps from 0 to 3000 for each of the nine agents; each run's goals within its steps.
[ "$(($(wc -l < cont/cumulative.csv) - 1))" -eq $((9 * 121)) ] && ok "cumulative.csv: a row every 25 steps per agent" \
  || bad "cumulative.csv rows" "$(wc -l < cont/cumulative.csv)"
if python3 - cont <<'PY'
import csv, sys
d = sys.argv[1]
last = {}
for r in csv.DictReader(open(f"{d}/episodes.csv")):
    key = (r["agent"], r["run"])
    end, prev = int(r["end_step"]), last.get(key, 0)
    if not prev < end <= 3000 or end - prev != int(r["steps"]):
        sys.exit(f"episode out of order or past the run: {r}")
    last[key] = end
for r in csv.DictReader(open(f"{d}/cumulative.csv")):
    if not float(r["ci_low"]) <= float(r["mean"]) <= float(r["ci_high"]):
        sys.exit(f"interval misses the mean: {r}")
PY
then ok "episodes.csv: epochs end in order within the run; cumulative intervals hold their means"
else bad "episodes.csv / cumulative.csv consistency"; fi
"$soc" continuing --runs 4 --quiet --threads 1 --out cont1 >/dev/null 2>&1
for f in episodes.csv runs.csv cumulative.csv versus.csv claims.csv; do
  cmp -s "cont/$f" "cont1/$f" && ok "continuing: $f the same on 1 and 2 threads" || bad "continuing: $f differs by threads"
done
expect "continuing: the shortcut maze" 0 "6000 steps" -- continuing --config "$SOC_SOURCE/configs/sutton_barto_shortcut.toml" \
  --runs 2 --quiet --out conts
expect "continuing: a switch past the run's steps is refused, naming the key" 2 "switch_after_steps" -- \
  continuing --runs 2 --quiet --out contbad --set 'maze.switch_after_steps=[5000]'
[ ! -e contbad ] && ok "continuing: nothing written for a bad configuration" || bad "continuing: a bad configuration wrote contbad"

finish

#!/usr/bin/env bash
# The command line against hostile input: every reproducer of the hardening work
# (docs/robustness.md) with the behaviour it must have now. Strings from a config, a
# --set, a manifest or a CSV never run a command; a user's files are never deleted or
# written through; inputs that would hang, overflow or exhaust memory are refused up
# front with exit 2 and a message naming the key or file. Run by ctest like cli_test.sh.
source "$(dirname "$0")/lib.sh"
cd "$work"
mazes="$src/data/mazes"
# No test here may hang: every soc call is bounded.
soc_t() { timeout 60 "$soc" "$@"; }
nothing_left() {  # nothing_left NAME: no output folder, no staging folder, no pwned file
  if ls -a | grep -qE '^(out|\.out\.tmp-.*)$' || ls /tmp/soc-pwned-$$* >/dev/null 2>&1 || ls pwned* >/dev/null 2>&1; then
    bad "$1: left something behind" "$(ls -a)"
  else
    ok "$1: nothing written, no command ran"
  fi
}

# --- names and strings are data, never code
expect "a colour with a newline and a gnuplot command" 2 'groups.walkers.colour "#fff\\x0asystem.*is not allowed: a colour is' \
  -- infants --runs 2 --quiet --out out --set "groups.walkers.colour=\"#fff\nsystem \\\"touch pwned1\\\"\""
nothing_left "colour injection"
expect "a label with a newline" 2 'groups.walkers.label "x\\x0asystem.*a label has' \
  -- infants --runs 2 --quiet --out out --set "groups.walkers.label=\"x\nsystem 'touch pwned2'\""
nothing_left "label injection"
expect "a maze name with a quote" 2 "the name \"x'y\" is not allowed" \
  -- compare --runs 1 --quiet --out out --set "mazes.\"x'y\".layouts=[\"$mazes/m1.txt\", \"$mazes/m2.txt\"]"
expect "a maze name that is a path" 2 'the name "/../../x" is not allowed' \
  -- compare --runs 1 --quiet --out out --set "mazes.\"/../../x\".layouts=[\"$mazes/m1.txt\", \"$mazes/m2.txt\"]"
expect "an agent name with a newline" 2 'the name "a\\x0ab" is not allowed' \
  -- maze --runs 2 --quiet --out out --set 'agents."a\nb".temperature="constant"'
nothing_left "name injection"

# soc plot reads only what soc writes, and checks it again.
setup "infants --out inf" -- infants --runs 2 --quiet --out inf
python3 - inf/manifest.json <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
m["config"]["groups"]["walkers"]["colour"] = "#fff'\nsystem 'touch pwned3'\n'"
json.dump(m, open(sys.argv[1], "w"))
PY
expect "soc plot: a colour injected into the manifest" 2 "colour .* is not allowed" -- plot inf
[ -e inf/pwned3 ] || [ -e pwned3 ] && bad "soc plot ran a command" || ok "soc plot ran no command"
setup "maze --out mz" -- maze --runs 2 --quiet --out mz
python3 - mz/summary.csv <<'PY'
import sys
lines = open(sys.argv[1]).read().split("\n")
lines[1] = '"x\' . system(""touch pwned4"") . \'"' + lines[1][lines[1].index(","):]
open(sys.argv[1], "w").write("\n".join(lines))
PY
expect "soc plot: an agent name injected into a CSV" 2 "summary.csv: column agent: .* is not allowed" -- plot mz
[ -e mz/pwned4 ] || [ -e pwned4 ] && bad "soc plot ran a command (CSV)" || ok "soc plot ran no command (CSV)"
# The trace figure reads trace.csv a line at a time, with the same checks.
setup "maze --out mzt" -- maze --runs 1 --quiet --out mzt --agents frustration --set output.trace_runs=1 --set maze.epochs=3 \
  --set 'maze.switch_after=[1]'
sed -i '2s/^frustration,/x'"'"' . system("touch pwned5") . '"'"',/' mzt/trace.csv
expect "soc plot: an agent name injected into trace.csv" 2 "trace.csv:2: the agent .* is not allowed" -- plot mzt
[ -e mzt/pwned5 ] || [ -e pwned5 ] && bad "soc plot ran a command (trace)" || ok "soc plot ran no command (trace)"
setup "maze --out mzt" -- maze --runs 1 --quiet --out mzt --agents frustration --set output.trace_runs=1 --set maze.epochs=3 \
  --set 'maze.switch_after=[1]'
sed -i '3s/,control$/,calm/' mzt/trace.csv
expect "soc plot: a malformed trace line names its line" 2 "trace.csv:3: not a step of a soc trace" -- plot mzt

# soc plot never writes through a symlink or outside its folder.
setup "maze --out mz2" -- maze --runs 2 --quiet --out mz2
echo precious > victim.txt
rm mz2/fig5.svg mz2/fig5.dat && ln -s ../victim.txt mz2/fig5.svg && ln -s ../victim.txt mz2/fig5.dat
expect "soc plot beside symlinks" 0 "redrew" -- plot mz2
[ "$(cat victim.txt)" = precious ] && ok "the symlinks' target is untouched" || bad "the symlinks' target was written"
[ -f mz2/fig5.svg ] && [ ! -L mz2/fig5.svg ] && [ ! -L mz2/fig5.dat ] && ok "the figure replaced the symlinks" \
  || bad "the figure replaced the symlinks" "$(ls -l mz2)"
setup "replicate --out rep" -- replicate --runs 2 --quiet --out rep
python3 - rep/manifest.json "$work/elsewhere" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
for part in m["experiments"]:
    part["folder"] = sys.argv[2] if part["experiment"] == "maze" else "../../x"
json.dump(m, open(sys.argv[1], "w"))
PY
mkdir elsewhere
expect "soc plot of a replicate folder whose manifest names other folders" 0 "redrew" -- plot rep
[ -z "$(ls -A elsewhere)" ] && [ ! -e ../x ] && ok "nothing written outside the folder" \
  || bad "soc plot wrote outside the folder" "$(ls -A elsewhere)"
[ -f rep/maze/fig5.svg ] && ok "the replicate figures redrawn in their own folders" || bad "replicate figures"

# --- a folder is soc's only if soc can prove it
mkdir foreign && echo precious > foreign/thesis.tex
echo '{"experiment": "maze", "version": "0.1.0", "files": ["thesis.tex"]}' > foreign/manifest.json
expect "a foreign manifest with soc's fields" 2 "not a soc output; it holds manifest.json, thesis.tex" \
  -- maze --runs 2 --quiet --out foreign
[ "$(cat foreign/thesis.tex)" = precious ] && ok "the foreign folder is untouched" || bad "the foreign folder was changed"
setup "maze --out mine" -- maze --runs 2 --quiet --out mine
echo "my analysis" > mine/notes.md
expect "a soc output with a file the user added" 2 "files soc did not write; it holds notes.md.*--force" \
  -- maze --runs 2 --quiet --out mine
[ "$(cat mine/notes.md)" = "my analysis" ] && ok "the user's file is kept" || bad "the user's file was deleted"
expect "--force replaces it" 0 "wrote" -- maze --runs 2 --quiet --out mine --force
[ ! -e mine/notes.md ] && [ -s mine/steps.csv ] && ok "--force replaced the folder" || bad "--force"
"$soc" maze --runs 2 --quiet --out mine >/dev/null 2>&1 && ok "soc's own output is replaced without --force" \
  || bad "soc's own output is replaced without --force"

# --- agent tables must say what they are
expect "a misspelt agent" 2 'no agent named "frustraton"; agents are: annealed-0.001, annealed-0.05, constant-0.1, frustration; did you mean "frustration"\?' \
  -- maze --runs 2 --quiet --out out --set agents.frustraton.floor=0.1
expect "an unquoted dotted agent name" 2 "did you mean \"annealed-0.05\"\\?.*quoted: --set 'agents.\"annealed-0.05\".KEY=VALUE'" \
  -- maze --runs 2 --quiet --out out --set agents.annealed-0.05.floor=0.1
expect "a misspelt group" 2 'no group named "walkres".*did you mean "walkers"' \
  -- infants --runs 2 --quiet --out out --set groups.walkres.frustration=2
expect "a new agent that gives its temperature is fine" 0 "wrote" \
  -- maze --runs 2 --quiet --out out --set agents.greedy.temperature='"constant"' --set agents.greedy.value=0.01
rm -rf out

# --- inputs that hang, overflow or exhaust memory are refused up front
expect "a huge forearm" 2 "body.forearm = 2000000 is out of range: must be in \\(0, 1000\\]" \
  -- infants --runs 2 --quiet --out out --set body.forearm=2e6
expect "/dev/zero as the configuration" 2 "/dev/zero: the configuration file is not a regular file" \
  -- maze --config /dev/zero --out out
expect "/dev/zero as a maze layout" 2 "/dev/zero: the maze file is not a regular file" \
  -- maze --runs 2 --out out --set 'maze.layouts=["/dev/zero"]' --set maze.switch_after=[]
mkfifo fifo.toml
expect "a FIFO as the configuration" 2 "fifo.toml: the configuration file is not a regular file" -- maze --config fifo.toml --out out
head -c 17000000 /dev/zero | tr '\0' '#' > big.toml
expect "a configuration of 17 MB" 2 "big.toml: the configuration file has 17000000 bytes; soc reads at most 16 MiB" \
  -- maze --config big.toml --out out
python3 -c "print('S' + '.' * 300 + 'G')" > wide.txt
expect "a maze wider than 256" 2 "wide.txt: the maze is 1 rows x 302 columns; at most 256 x 256" \
  -- maze --runs 2 --out out --set 'maze.layouts=["wide.txt"]' --set maze.switch_after=[]
expect "reaching: sessions x repeats past int" 2 "sessions.count x sessions.repeats x distances = 50000000000 trials per run; at most 100000000" \
  -- reaching --runs 2 --quiet --out out --set sessions.count=100000 --set sessions.repeats=100000 --set sessions.onset=100001
expect "helplessness: epochs x attempts past int" 2 "task.epochs x task.attempts = 10000000000 attempts per run; at most 100000000" \
  -- helplessness --runs 2 --quiet --out out --set task.epochs=100000 --set task.attempts=100000
expect "10^7 runs need --yes" 2 "this run would take up to 2.8e\\+13 agent steps.*pass --yes" -- maze --runs 10000000 --out out
expect "--runs 0 names its range" 2 "--runs: expected an integer from 1 to 10000000, got \"0\"" -- maze --runs 0
nothing_left "refused inputs"

# --- every number written is finite; a value that would not be is refused
expect "outcomes of 1e308 (reaching)" 2 "frustration.outcomes.failure = 1e\\+308 is out of range" \
  -- reaching --runs 2 --quiet --out out --set frustration.outcomes.failure=1e308
expect "outcomes of 1.7e308 (infants)" 2 "model.outcomes.no_reach = 1.7e\\+308 is out of range" \
  -- infants --runs 2 --quiet --out out --set model.outcomes.no_reach=1.7e308
expect "a log-normal spread of 1000" 2 "frustration_log_sd = 1000 is out of range: must be in \\[0, 5\\]" \
  -- infants --runs 2 --quiet --out out --set model.variability.frustration_log_sd=1000
expect "maze rewards of 1e308" 2 "maze.rewards.goal = 1e\\+308 is out of range" \
  -- maze --runs 2 --quiet --out out --set maze.rewards.goal=1e308
expect "an Euler integrator that diverges" 2 "euler scheme needs leak \\* dt <= 2" \
  -- maze --runs 2 --quiet --out out --set agents.frustration.scheme='"euler"' --set agents.frustration.leak=3
nothing_left "refused numbers"
# A metric with no value (no run recovers within the epochs) is an empty field, never "nan".
setup "compare --out cmp" -- compare --runs 2 --quiet --out cmp --set agents.frustration.floor=0.000001 --set mazes.blocking.epochs=30 \
  --set mazes.blocking.switch_after=20 --set mazes.shortcut.epochs=30 --set mazes.shortcut.switch_after=20 \
  --set mazes.detour.epochs=30 --set mazes.detour.switch_after=20 --set mazes.large.epochs=30 \
  --set mazes.large.switch_after=20
if grep -qi 'nan\|inf' cmp/metrics.csv cmp/curves.csv; then bad "no nan or inf in compare's CSV files" "$(grep -i 'nan\|inf' cmp/metrics.csv | head -3)"
elif grep -q ',,' cmp/metrics.csv; then ok "a metric with no value is an empty field"
else bad "expected an empty field in metrics.csv (a run that never recovers)" "$(head -5 cmp/metrics.csv)"; fi

finish

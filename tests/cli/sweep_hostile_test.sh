#!/usr/bin/env bash
# soc sweep and its store against hostile input: every reproducer of the store's hardening
# (docs/robustness.md, "The sweep store") with the behaviour it must have now. A store is opened
# only when soc can prove it is its own; readers never change it; a second writer is refused at
# once; every run limit holds per cell; two spellings of a key are one key; malformed stores and
# sweep files are exit 2 naming the file, with nothing half-written left behind. Run by ctest
# with SOC_BIN and SOC_SOURCE set.
source "$(dirname "$0")/lib.sh"
cd "$work"
export TMPDIR="$work/tmp"
mkdir -p "$TMPDIR"
# No test here may hang.
soc_t() { timeout 600 "$soc" "$@"; }
# must NAME COMMAND...: a set-up step that has to work; a failure says so, not a later test.
must() {
  local name=$1 out
  shift
  if ! out=$("$@" 2>&1); then bad "set-up failed: $name" "$out"; finish; exit 1; fi
}
same_bytes() {  # same_bytes NAME FILE SHA256
  [ "$(sha256sum "$2" | cut -d' ' -f1)" = "$3" ] && ok "$1" || bad "$1"
}
no_leftovers() {  # no_leftovers NAME: no staging folder, scratch folder or temporary folder left
  local left
  left=$(ls -a | grep -E '^\.(.*\.tmp-[0-9]+|.*\.scratch|.*\.new-[0-9]+)$'; ls -A "$TMPDIR")
  [ -z "$left" ] && ok "$1: nothing left behind" || bad "$1: left behind" "$left"
}

cat > s.toml <<'TOML'
experiment = "maze"
runs = 3
agents = ["frustration", "constant-0.1"]
[set]
"maze.epochs" = 20
"maze.switch_after" = [10]
"maze.cap" = 300
[[axis]]
key = "agents.frustration.leak"
values = [0.5, 1.0]
TOML
must "a store" "$soc" sweep s.toml --store good.sqlite --quiet
[ "$(sqlite3 good.sqlite 'PRAGMA application_id')" = 1936679729 ] && ok "a new store carries soc's application id" \
  || bad "a new store carries soc's application id" "$(sqlite3 good.sqlite 'PRAGMA application_id')"
no_leftovers "a finished sweep"

# --- 1. the report of a store whose runs hold rows of a cell that is not done, or not in cells
cp good.sqlite notdone.sqlite
sqlite3 notdone.sqlite 'UPDATE cells SET done = 0 WHERE cell = 1'
expect "report: runs of a cell not done are left out" 0 "1 cells done" -- sweep --report notdone.sqlite --out r1
[ "$(tail -n +2 r1/metric.csv | cut -d, -f1 | sort -u | tr '\n' ' ')" = "0 " ] \
  && ok "report: metric.csv has the done cell only" || bad "report: metric.csv has the done cell only" "$(cat r1/metric.csv)"
cp good.sqlite orphan.sqlite
sqlite3 orphan.sqlite 'PRAGMA foreign_keys = OFF; INSERT INTO runs SELECT 7, row, agent, run, post_mean_steps, total_steps FROM runs WHERE cell = 0' 2>/dev/null \
  || sqlite3 orphan.sqlite "DELETE FROM cells WHERE cell = 1"
expect "report: runs of a cell not in cells" 0 "sweep report: wrote" -- sweep --report orphan.sqlite --out r1b
[ "$(tail -n +2 r1b/metric.csv | cut -d, -f1 | sort -u | tr '\n' ' ')" = "0 " ] \
  && ok "report: metric.csv has the cell in cells only" || bad "report: metric.csv has the cell in cells only" "$(cat r1b/metric.csv)"
no_leftovers "the reports"

# --- 2. a manifest nested 200 000 deep
must "an output" "$soc" maze --runs 2 --quiet --out deep
python3 - deep/manifest.json <<'PY'
import sys
text = open(sys.argv[1]).read().rstrip()
open(sys.argv[1], "w").write(text[:-1] + ', "deep": ' + "[" * 200000 + "]" * 200000 + "}\n")
PY
expect "soc plot: a manifest nested 200 000 deep" 2 "" -- plot deep
[ -z "$(ls -a deep | grep soc-plot)" ] && ok "soc plot: no private folder left" || bad "soc plot: a private folder left"
python3 -c "print('a = ' + '[' * 300 + ']' * 300)" > deep1.toml
expect "a configuration nested 300 deep" 2 "deep1.toml: nests deeper than 64 levels" -- maze --config deep1.toml --runs 2 --out x
python3 -c "print('[' + '.'.join(['a'] * 100000) + ']'); print('x = 1')" > deep2.toml
expect "a table header of 10^5 dotted parts" 2 "deep2.toml: nests deeper than 64 levels" -- maze --config deep2.toml --runs 2 --out x
python3 -c "print('x = ' + '{a=' * 100 + '1' + '}' * 100)" > deep3.toml
expect "inline tables 100 deep" 2 "deep3.toml: nests deeper than 64 levels" -- maze --config deep3.toml --runs 2 --out x
# A multi-line string may end in two more quotes; what follows it is still read.
python3 -c "print('a = \"\"\"x\"\"\"\"'); print('[' + '.'.join(['b'] * 100000) + ']'); print('c = \"y\"')" > deep5.toml
expect "a deep header after a string ending in four quotes" 2 "deep5.toml: nests deeper than 64 levels" -- maze --config deep5.toml --runs 2 --out x
python3 -c "print(\"a = '''x''''\"); print('[' + '.'.join(['b'] * 100000) + ']')" > deep6.toml
expect "a deep header after a literal string ending in four quotes" 2 "deep6.toml: nests deeper than 64 levels" -- maze --config deep6.toml --runs 2 --out x
# Inline tables under long dotted keys: 255 levels of 63 parts each is 16 000 tables deep.
python3 -c "k = '.'.join(['a'] * 63); print('x = ' + ('{' + k + ' = ') * 255 + '1' + '}' * 255)" > deep7.toml
expect "inline tables under dotted keys" 2 "deep7.toml: nests deeper than 64 levels" -- maze --config deep7.toml --runs 2 --out x
# A number past a double's range in JSON is not JSON soc reads (it was exit 3).
must "an output to redraw" "$soc" maze --runs 2 --quiet --out big
sed -i 's/"runs": 2/"runs": 1e400/' big/manifest.json
expect "soc plot: a manifest with 1e400" 2 "" -- plot big
{ cat s.toml; python3 -c "print('[[axis]]'); print('key = \"maze.maze_seed\"'); print('values = [' + '[' * 100 + ']' * 100 + ']')"; } > deep4.toml
expect "a sweep file's value nested 100 deep" 2 "deep4.toml: nests deeper than 64" -- sweep deep4.toml --store x.sqlite

# --- 3. --store is soc's own or refused; nothing of a user's is changed
sqlite3 app.db 'CREATE TABLE users (name TEXT); INSERT INTO users VALUES ("ada")'
app=$(sha256sum app.db | cut -d' ' -f1)
expect "--store: a user's own database" 2 "app.db: not a soc sweep store \(no meta and cells tables\)" -- sweep s.toml --store app.db
same_bytes "--store: the user's database is unchanged" app.db "$app"
[ ! -e app.db-wal ] && [ ! -e app.db-shm ] && ok "--store: no WAL files beside it" || bad "--store: WAL files beside it"
sqlite3 other.db 'PRAGMA application_id = 42; CREATE TABLE meta (key, value); CREATE TABLE cells (cell)'
expect "--store: another application's database" 2 "another application: application id 0x2a" -- sweep s.toml --store other.db
: > empty.db
expect "--store: an empty file" 2 "empty.db: not a soc sweep store \(an empty file" -- sweep s.toml --store empty.db
[ ! -s empty.db ] && ok "--store: the empty file stays empty" || bad "--store: the empty file was written"
ln -s good.sqlite link.sqlite
good=$(sha256sum good.sqlite | cut -d' ' -f1)
expect "--store: a symbolic link to a store" 2 "link.sqlite: is a symbolic link" -- sweep s.toml --store link.sqlite
ln -s nowhere.sqlite dangling.sqlite
expect "--store: a dangling symbolic link" 2 "dangling.sqlite: is a symbolic link" -- sweep s.toml --store dangling.sqlite
[ ! -e nowhere.sqlite ] && ok "--store: the link's target is not created" || bad "--store: the link's target was created"
mkdir dir.sqlite
expect "--store: a folder" 2 "dir.sqlite: not a soc sweep store \(not a regular file\)" -- sweep s.toml --store dir.sqlite
# This SQLite reads a name that starts with "file:" as a URI: soc opens a store by its absolute path.
mkdir -p "file:dir"
expect "--store named file:..." 0 "ran 2 of 2 cells" -- sweep s.toml --store "file:dir/u.sqlite?nolock=1" --quiet
[ -e "file:dir/u.sqlite?nolock=1" ] && [ ! -e u.sqlite ] && [ ! -e dir ] && ok "--store file:...: the store is the file so named" \
  || bad "--store file:...: the store is the file so named" "$(ls -a; ls -a file:dir)"
# A user's WAL database with transactions not yet checkpointed: refused, and neither it nor its -wal changes.
python3 - <<'PY'
import os, sqlite3
db = sqlite3.connect("walapp.db")
db.execute("PRAGMA journal_mode = WAL")
db.execute("PRAGMA wal_autocheckpoint = 0")
db.execute("CREATE TABLE users (name TEXT)")
db.executemany("INSERT INTO users VALUES (?)", [("u%d" % i,) for i in range(100)])
db.commit()
os._exit(0)  # no close: the -wal keeps its transactions, as a running or crashed program leaves them
PY
walsum=$(cat walapp.db walapp.db-wal | sha256sum | cut -d' ' -f1)
expect "--store: a user's WAL database" 2 "walapp.db: not a soc sweep store" -- sweep s.toml --store walapp.db
[ -s walapp.db-wal ] && [ "$(cat walapp.db walapp.db-wal | sha256sum | cut -d' ' -f1)" = "$walsum" ] \
  && ok "--store: the WAL database and its -wal are unchanged" || bad "--store: the WAL database or its -wal changed"
cp good.sqlite trigger.sqlite
sqlite3 trigger.sqlite "CREATE TRIGGER t AFTER UPDATE ON cells BEGIN UPDATE cells SET done = 1; END"
expect "--store: a store with a trigger" 2 "trigger.sqlite: not a soc sweep store \(it holds the trigger t" -- sweep s.toml --store trigger.sqlite
cp good.sqlite extra.sqlite; sqlite3 extra.sqlite "CREATE TABLE notes (x)"
expect "report: a store with a table soc never makes" 2 "extra.sqlite: not a soc sweep store \(it holds the table notes" -- sweep --report extra.sqlite --out r3
printf 'SQLite format 3\0garbage' > fake.sqlite
expect "--store: not SQLite past its header" 2 "fake.sqlite: not a readable soc sweep store" -- sweep s.toml --store fake.sqlite

# --- 4. every guard per cell: the run limits, bytes included
printf 'experiment = "maze"\nruns = 10000000\nagents = ["frustration"]\n' > big.toml
expect "a sweep cell past the run limits needs --yes" 2 "big.toml: cell 0 .*this cell would take up to 7e\+12 agent steps.*83.4 GiB" -- sweep big.toml --store big.sqlite
[ ! -e big.sqlite ] && ok "a refused sweep makes no store" || bad "a refused sweep made a store"
expect "a cell's bootstrap counts" 2 "units of bootstrap work" -- maze --runs 1000 --set run.bootstrap=1000000 --out x
expect "a trace past 1 GiB needs --yes" 2 "a trace of about .* GiB" -- maze --runs 100 --agents frustration --set output.trace_runs=100 --set maze.cap=300000 --out x

# --- 5. two spellings of one key are one key; repeated values and configurations are refused
cat > spell.toml <<'TOML'
experiment = "maze"
runs = 2
[[axis]]
key = "agents.frustration.leak"
values = [0.5, 4.0]
[[axis]]
key = 'agents."frustration".leak'
values = [1.0]
TOML
expect "two spellings of one key" 2 "spell.toml:6: axis agents.frustration.leak is already an axis \(line 3\)" -- sweep spell.toml --store x.sqlite
printf 'experiment = "maze"\nruns = 2\n[set]\n"agents.frustration.leak" = 0.5\n[[axis]]\nkey = '"'"'agents."frustration".leak'"'"'\nvalues = [1.0, 2.0]\n' > setaxis.toml
expect "a key both fixed and swept" 2 "setaxis.toml:5: axis agents.frustration.leak is also set in \[set\] \(line 4\)" -- sweep setaxis.toml --store x.sqlite
printf 'experiment = "maze"\nruns = 2\n[[axis]]\nkey = "agents.frustration.leak"\nvalues = [0.5, 0.5]\n' > dup.toml
expect "a value given twice" 2 "dup.toml:3: axis agents.frustration.leak: the value 0.5 is given twice" -- sweep dup.toml --store x.sqlite
printf 'experiment = "maze"\nruns = 2\n[[axis]]\nkey = "agents.frustration.leak"\nvalues = [1, 1.0]\n' > dup2.toml
expect "1 and 1.0 are one value" 2 "dup2.toml:3: .* is given twice" -- sweep dup2.toml --store x.sqlite
printf 'experiment = "maze"\nruns = 2\nagents = ["constant-0.1"]\n[[axis]]\nkey = "agents.frustration.leak"\nvalues = [1.0, 2.0]\n' > same.toml
expect "two cells of one configuration" 2 "same.toml: cells 0 .* and 1 .* are one configuration.*agents.frustration.leak \(line 4\)" -- sweep same.toml --store x.sqlite
[ ! -e x.sqlite ] && ok "refused sweep files make no store" || bad "a refused sweep file made a store"

# --- 6. non-finite and out-of-range numbers in a store
cp good.sqlite huge.sqlite; sqlite3 huge.sqlite 'UPDATE runs SET post_mean_steps = 1e308'
expect "report: 1e308 in runs" 2 "huge.sqlite: runs row 0 of cell 0: post_mean_steps = 1e\+308 is not a value a soc run writes" -- sweep --report huge.sqlite --out r6
cp good.sqlite inf.sqlite; sqlite3 inf.sqlite 'UPDATE cells SET "agents.frustration.leak" = 9e999 WHERE cell = 0'
expect "report: inf in cells" 2 "inf.sqlite: table cells, column agents.frustration.leak: inf is not a value soc writes" -- sweep --report inf.sqlite --out r6
[ ! -e r6 ] && no_leftovers "refused reports" || bad "a refused report wrote r6"

# --- 7. soc plot reads soc's own trace whatever its size
must "a traced run" "$soc" maze --runs 1 --quiet --out tr --agents frustration --set output.trace_runs=1 --set maze.epochs=4 --set 'maze.switch_after=[2]'
python3 - tr/trace.csv <<'PY'
import sys
# Repeat run 0's steps (as epochs 5, 6, ...) until the trace is past the 16 MiB input limit.
path = sys.argv[1]
lines = open(path).read().splitlines()
body = [l for l in lines[1:] if l.split(",")[1] == "0"]
out, epoch, size = [lines[0]], 0, 0
while size < 17 << 20:
    epoch += 1
    for l in body:
        c = l.split(","); c[2] = str(epoch); s = ",".join(c); out.append(s); size += len(s) + 1
open(path, "w").write("\n".join(out) + "\n")
PY
[ "$(stat -c %s tr/trace.csv)" -gt $((16 << 20)) ] && ok "the trace is past 16 MiB" || bad "the trace is past 16 MiB"
expect "soc plot: a trace past the input limit" 0 "redrew the figures" -- plot tr

# --- 8. a big grid says what it does; 9. errors that were exit 3 or raw
printf 'experiment = "maze"\nruns = 2\n[[axis]]\nkey = "maze.maze_seed"\nlinspace = [0, 9007199254740993, 3]\n' > l53.toml
expect "linspace past 2^53" 2 "l53.toml:5: linspace: 9007199254740993 is past 2\^53" -- sweep l53.toml --store x.sqlite
printf 'experiment = "maze"\nruns = 1\nagents = ["constant-0.1"]\n[set]\n"maze.epochs" = 2\n"maze.switch_after" = [1]\n"maze.cap" = 10\n[[axis]]\nkey = "run.seed"\nlinspace = [0, 1199, 1200]\n' > grid.toml
out=$(soc_t sweep grid.toml --store grid.sqlite --threads 2 2>&1)
grep -q "sweep: checking cells" <<<"$out" && grep -q "ran 1200 of 1200 cells" <<<"$out" \
  && ok "a grid of 1200 cells shows its check" || bad "a grid of 1200 cells shows its check" "$(tail -c 600 <<<"$out")"
expect "a store that is a folder (report)" 2 "dir.sqlite" -- sweep --report dir.sqlite --out r9
head -c 3000 good.sqlite > trunc.sqlite
expect "a truncated store" 2 "trunc.sqlite: not a readable soc sweep store" -- sweep --report trunc.sqlite --out r9
# Every page but the first (the header and the schema) overwritten.
cp good.sqlite corrupt.sqlite; size=$(stat -c %s good.sqlite)
head -c $((size - 4096)) /dev/zero | tr '\0' 'X' | dd of=corrupt.sqlite bs=4096 seek=1 conv=notrunc 2>/dev/null
expect "a corrupted store" 2 "corrupt.sqlite: (not a readable soc sweep store|the store is damaged)" -- sweep --report corrupt.sqlite --out r9
cp good.sqlite meta1.sqlite; sqlite3 meta1.sqlite "UPDATE meta SET value = '[[[' WHERE key = 'axes'"
expect "meta axes not JSON" 2 "meta1.sqlite: meta axes: not JSON" -- sweep --report meta1.sqlite --out r9
cp good.sqlite meta2.sqlite; sqlite3 meta2.sqlite "DELETE FROM meta WHERE key = 'experiment'"
expect "meta without experiment" 2 "meta2.sqlite: not a soc sweep store \(meta has no experiment\)" -- sweep --report meta2.sqlite --out r9
cp good.sqlite meta3.sqlite; sqlite3 meta3.sqlite "UPDATE meta SET value = x'00ff' WHERE key = 'axes'"
expect "meta axes not text" 2 "meta3.sqlite: meta axes: not JSON" -- sweep --report meta3.sqlite --out r9
cp good.sqlite cells1.sqlite; sqlite3 cells1.sqlite "UPDATE cells SET done = 'yes' WHERE cell = 0"
expect "cells of the wrong type" 2 "cells1.sqlite: not a soc sweep store \(a row of the cells table has values of the wrong type\)" -- sweep --report cells1.sqlite --out r9
cp good.sqlite meta4.sqlite; sqlite3 meta4.sqlite "UPDATE meta SET value = '2' WHERE key = 'format'"
expect "a store of a later format" 2 "meta4.sqlite: a store of format 2; this soc reads format 1" -- sweep --report meta4.sqlite --out r9
expect "resume: a store of a later format" 2 "meta4.sqlite: a store of format 2" -- sweep s.toml --store meta4.sqlite
[ ! -e r9 ] && ok "no report of a malformed store" || bad "a report of a malformed store"
# A second writer is refused at once, naming the first.
printf 'experiment = "maze"\nruns = 200\nagents = ["frustration"]\n[[axis]]\nkey = "agents.frustration.leak"\nvalues = [0.5, 1.0, 2.0]\n' > slow.toml
"$soc" sweep slow.toml --store busy.sqlite --quiet >/dev/null 2>&1 &
first=$!
for _ in $(seq 100); do [ -s busy.sqlite.lock ] && break; sleep 0.1; done
expect "a second writer" 2 "busy.sqlite: store in use by pid $first" -- sweep slow.toml --store busy.sqlite
expect "a reader beside the writer" 0 "sweep report: wrote" -- sweep --report busy.sqlite --out rbusy
kill "$first"; wait "$first" 2>/dev/null
[ ! -d .busy.sqlite.scratch ] && ok "SIGTERM: the writer's scratch folder is gone" || bad "SIGTERM: the scratch folder is left" "$(ls -a)"
expect "SIGTERM: the lock is free again" 2 "another configuration" -- sweep s.toml --store busy.sqlite --quiet
"$soc" sweep slow.toml --store busy2.sqlite --quiet >/dev/null 2>&1 &
first=$!
for _ in $(seq 100); do [ -s busy2.sqlite.lock ] && [ -d .busy2.sqlite.scratch ] && break; sleep 0.1; done
kill -9 "$first"; wait "$first" 2>/dev/null
[ -d .busy2.sqlite.scratch ] && ok "kill -9 leaves the scratch folder beside the store" || bad "kill -9: no scratch folder to clean" "$(ls -a)"
printf 'experiment = "maze"\nruns = 2\nagents = ["frustration"]\n[[axis]]\nkey = "agents.frustration.leak"\nvalues = [0.5, 1.0, 2.0]\n' > slow2.toml
expect "kill -9: the next writer takes the lock (and refuses another sweep's cells)" 2 "another configuration" -- sweep slow2.toml --store busy2.sqlite
[ ! -d .busy2.sqlite.scratch ] && ok "the next writer removes what a killed one left" || bad "the scratch folder is still there"

# --- 10. reading changes nothing
cp good.sqlite delete.sqlite; sqlite3 delete.sqlite 'PRAGMA journal_mode = DELETE' >/dev/null
before=$(sha256sum delete.sqlite | cut -d' ' -f1)
expect "report of a DELETE-journal store" 0 "sweep report: wrote" -- sweep --report delete.sqlite --out r10
same_bytes "report: the store is unchanged" delete.sqlite "$before"
[ "$(sqlite3 delete.sqlite 'PRAGMA journal_mode')" = delete ] && ok "report: the journal mode is unchanged" || bad "report: the journal mode changed"
[ ! -e delete.sqlite-wal ] && [ ! -e delete.sqlite-shm ] && ok "report: no -wal or -shm made" || bad "report: -wal or -shm made"
mkdir ro && cp good.sqlite ro/s.sqlite && chmod a-w ro
if [ "$(id -u)" = 0 ]; then
  chown -R nobody ro; chmod 755 "$work"; mkdir nb; chown nobody nb
  out=$(su nobody -s /bin/sh -c "cd '$work' && '$soc' sweep --report ro/s.sqlite --out nb/rro --quiet; echo rc=\$?" 2>&1)
else
  out=$("$soc" sweep --report ro/s.sqlite --out rro --quiet 2>&1; echo rc=$?)
fi
grep -q "rc=0" <<<"$out" && [ -z "$(ls -A ro | grep -v '^s.sqlite$')" ] && ok "report: a store in a read-only folder" \
  || bad "report: a store in a read-only folder" "$out"

# --- 11. smaller
expect "--set with a newline sets nothing" 2 'holds a control character' -- maze --runs 2 --out x --set $'maze.cap=5\nrun.runs=3'
expect "--set of two keys in one" 2 'sets one key to one value' -- maze --runs 2 --out x --set 'maze.cap={a=1}'
printf 'experiment = "maze"\nruns = 2\n[[axis]]\nkey = "maze.cap = 7 #"\nvalues = [10]\n' > keyval.toml
expect "an axis key holding a value and a comment" 2 'keyval.toml:4: axis key "maze.cap = 7 #": not one key' -- sweep keyval.toml --store x.sqlite
printf 'experiment = "maze"\nruns = 2\n[set]\n"maze.cap\\nrun.runs" = 3\n' > nl.toml
expect "a [set] key with a newline" 2 'nl.toml:4: \[set\] key "maze.cap\\x0arun.runs": holds a control character' -- sweep nl.toml --store x.sqlite
cp good.sqlite label.sqlite; sqlite3 label.sqlite "UPDATE runs SET agent = 'a' || char(10) || 'plot' WHERE cell = 0"
expect "report: an agent name with a newline" 2 "label.sqlite: the runs table: .*is not allowed" -- sweep --report label.sqlite --out r11
# A cell that cannot write its tables (a file size limit, with SIGXFSZ ignored: writes fail with EFBIG).
sed 's/^runs = 3$/runs = 300/' s.toml > full.toml
out=$(trap '' XFSZ; ulimit -f 200; "$soc" sweep full.toml --store full.sqlite --quiet 2>&1); rc=$?
[ "$rc" != 0 ] && grep -q "cell 0 (agents.frustration.leak=0.5): " <<<"$out" && ! grep -q "scratch\|cell-" <<<"$out" \
  && ok "an error names the cell, not a scratch path" || bad "an error names the cell, not a scratch path" "rc=$rc $out"
no_leftovers "the failed sweeps"
finish

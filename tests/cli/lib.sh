# Shared by the command-line tests: counters, ok/bad, and expect. Sourced with SOC_BIN
# (the executable) and SOC_SOURCE (the source tree) set; works in a fresh temporary folder.
set -u
soc=${SOC_BIN:?SOC_BIN must name the soc executable}
src=${SOC_SOURCE:?SOC_SOURCE must name the source tree}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pass=0
fail=0

ok() { pass=$((pass + 1)); echo "ok   $1"; }
bad() { fail=$((fail + 1)); echo "FAIL $1"; if [ -n "${2:-}" ]; then sed 's/^/     | /' <<<"$2"; fi; return 0; }

# expect NAME CODE PATTERN -- ARGS...: soc exits with CODE and its output matches PATTERN.
expect() {
  local name=$1 code=$2 pattern=$3
  shift 4
  local out rc
  out=$("$soc" "$@" 2>&1)
  rc=$?
  if [ "$rc" -ne "$code" ]; then
    bad "$name: exit $rc, expected $code" "$out"
  elif ! grep -qE -- "$pattern" <<<"$out"; then
    bad "$name: output lacks /$pattern/" "$out"
  else
    ok "$name"
  fi
}

# setup NAME -- ARGS...: a soc command that later checks build on; it must exit 0. A failure is
# reported as the set-up's, with its output, rather than showing up as a confusing later failure.
setup() {
  local name=$1
  shift 2
  local out rc
  out=$("$soc" "$@" 2>&1)
  rc=$?
  if [ "$rc" -ne 0 ]; then
    bad "set-up: $name: exit $rc" "$out"
    return 1
  fi
  return 0
}

# The end of every test script: the counts, and the exit status.
finish() {
  echo "$pass passed, $fail failed"
  [ "$fail" -eq 0 ]
}

# Shared by the CLI test scripts: `source lib.sh "$@"` with the arguments PCSD_BINARY DATA_DIR.
# Sets PCSD, DATA, T (a scratch folder, removed on exit) and the failure count; `finish` ends the script.
# shellcheck shell=bash
set -u
PCSD=$1
DATA=$2
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
failures=0

finish() {
  if [ "$failures" -gt 0 ]; then
    echo "$failures $1 check(s) failed"
    exit 1
  fi
  echo "all $1 checks passed"
}

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# Rows of the bad-input matrix, appended to $MATRIX_TABLE when it is set (case | message | exit code).
row() { [ -n "${MATRIX_TABLE:-}" ] && printf '| %s | %s | %s |\n' "$1" "$2" "$3" >>"$MATRIX_TABLE"; return 0; }

# expect CODE PATTERN OUTPUT -- command...: exit code CODE within 5 minutes, exactly one stderr line
# containing PATTERN, and OUTPUT (if not "-") absent afterwards, nor any temporary file.
# CASE (if set) names the row of the matrix.
expect() {
  local code=$1 pattern=$2 output=$3
  shift 4
  timeout 300 "$@" >"$T/stdout" 2>"$T/stderr"
  local rc=$?
  local lines
  lines=$(wc -l <"$T/stderr")
  [ "$rc" = 124 ] && fail "[$*] did not finish within 5 minutes"
  [ "$rc" = "$code" ] || fail "[$*] exit $rc, expected $code; stderr: $(cat "$T/stderr")"
  [ "$lines" = 1 ] || fail "[$*] $lines stderr lines, expected 1: $(cat "$T/stderr")"
  grep -qF -- "$pattern" "$T/stderr" || fail "[$*] stderr lacks '$pattern': $(cat "$T/stderr")"
  if [ "$output" != - ] && [ -e "$output" ]; then fail "[$*] left an output file $output"; fi
  ls "$T" | grep -q '\.tmp\.' && fail "[$*] left a temporary file"
  [ -n "${CASE:-}" ] && row "$CASE" "\`$(sed "s|$T/||g; s/|/\\\\|/g" "$T/stderr")\`" "$rc"
  CASE=""
}

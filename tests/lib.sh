# lib.sh: helpers shared by the command-line test scripts (sourced).
# Each script counts its checks and ends with "N passed, N failed".
passed=0
failed=0
pass() { passed=$((passed + 1)); echo "ok   $*"; }
fail() { failed=$((failed + 1)); echo "FAIL $*"; }

# The absolute path of the program under test (scripts change folders).
absolute() { echo "$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"; }

# expect CODE PATTERN COMMAND...: the command exits with CODE and its stderr
# matches the extended regular expression PATTERN ("" for any).
expect() {
  local want=$1 pattern=$2
  shift 2
  "$@" >/dev/null 2>"$scratch/stderr"
  local got=$?
  if [ "$got" -eq "$want" ] && { [ -z "$pattern" ] || grep -Eq -- "$pattern" "$scratch/stderr"; }; then
    pass "$* -> $got"
  else
    fail "$* -> $got (expected $want): $(head -c 400 "$scratch/stderr")"
  fi
}

# wait_for_files DIR PATTERN COUNT: waits (at most 12 s) until COUNT
# entries of DIR match the extended regular expression PATTERN.
wait_for_files() {
  local tries=0
  while [ "$(ls "$1" 2>/dev/null | grep -Ec -- "$2")" -lt "$3" ] && [ "$tries" -lt 600 ]; do
    sleep 0.02
    tries=$((tries + 1))
  done
}

report() {
  echo "$passed passed, $failed failed"
  [ "$failed" -eq 0 ]
}

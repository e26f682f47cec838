# Shared by the command-line tests (sourced): a failure counter and the one-line-error checker.
fails=0
bad() { echo "FAIL $1"; fails=$((fails+1)); }
ok() { echo "ok   $1"; }
run() {  # name expected_rc expected_stderr (exact line for rc != 0, "" to only check rc 0, else a part of it) -- command...
    local name=$1 want=$2 text=$3; shift 4
    local err rc lines
    err=$("$@" 2>&1 >/dev/null); rc=$?
    # Every line counts, a blank one too (printf '%s\n' adds the newline command substitution ate).
    lines=$( [[ -z $err ]] && echo 0 || printf '%s\n' "$err" | wc -l)
    if [[ $rc -ne $want ]]; then bad "$name: exit $rc, wanted $want ($err)"; return; fi
    if [[ $want -ne 0 ]]; then
        if [[ $lines -ne 1 ]]; then bad "$name: $lines lines on stderr: $err"; return; fi
        if [[ $err != "$text" ]]; then bad "$name: stderr '$err', wanted '$text'"; return; fi
    elif [[ -n $text && $err != *"$text"* ]]; then bad "$name: stderr '$err' lacks '$text'"; return; fi
    ok "$name"
}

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
# An X server (Xvfb) of our own for the editor's tests: -displayfd picks a free display; sets
# DISPLAY and kills the server when the test exits. Usage: start_xvfb OUT_DIR
start_xvfb() {
    local out=$1
    Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp 3>"$out/display" 2>"$out/xvfb.log" &
    xvfb_pid=$!
    trap 'kill $xvfb_pid 2>/dev/null' EXIT
    for _ in $(seq 1 100); do [[ -s $out/display ]] && break; sleep 0.05; done
    [[ -s $out/display ]] || { echo "FAIL Xvfb did not start: $(cat "$out/xvfb.log")"; exit 1; }
    export DISPLAY=:$(head -1 "$out/display")
}

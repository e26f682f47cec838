#!/usr/bin/env python3
"""Feeds every corpus scene through scree-render and checks the contract for bad input: exit code 2,
exactly one line on stderr (a blank line counts) that starts with "error: ", names the culprit file
and says what is wrong (each case's phrase, which must be more than the file's name); no signal;
under 10 s; under 2 GB of memory.

Usage: run_corpus.py SCREE_RENDER CORPUS_DIR
"""
import json, os, re, resource, subprocess, sys, time

render, corpus = sys.argv[1], sys.argv[2]
manifest = json.load(open(os.path.join(corpus, "manifest.json")))
ok, failed = 0, []
for case in manifest:
    scene = os.path.join(corpus, case["scene"])
    start = time.monotonic()
    proc = subprocess.Popen([render, scene, "-o", os.path.join(corpus, "out.png"), "--size", "32x32"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        _, err = proc.communicate(timeout=10)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        failed.append((case["scene"], "over 10 s"))
        continue
    elapsed = time.monotonic() - start
    # RUSAGE_CHILDREN's ru_maxrss is the largest peak of any reaped child so far: it only grows
    # past 2 GB when this run does.
    peak_mb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    text = err.decode(errors="replace")
    # Every line counts, a blank one after the message too: only the final newline is dropped.
    body = text[:-1] if text.endswith("\n") else text
    lines = body.split("\n") if body else []
    why = None
    # A case must say what is wrong, not only which file: its phrase is not just the culprit's name.
    if (os.path.basename(case["expect"]) in (case["culprit"], os.path.basename(case["culprit"])) or len(case["expect"]) < 6
            or re.fullmatch(r"\$[\w.\[\]]*", case["expect"])):  # a bare JSON path says where, not what
        why = f"the case's expected phrase '{case['expect']}' names the file, not what is wrong"
    if why: pass
    elif proc.returncode < 0: why = f"killed by signal {-proc.returncode}"
    elif proc.returncode != 2: why = f"exit {proc.returncode}"
    elif len(lines) != 1: why = f"{len(lines)} lines on stderr"
    elif not lines[0].startswith("error: "): why = "message does not start with 'error: '"
    elif case["culprit"] not in lines[0]: why = f"message does not name {case['culprit']}"
    elif case["expect"] not in lines[0]: why = f"message lacks '{case['expect']}'"
    elif peak_mb > 2048: why = f"peak memory {peak_mb:.0f} MB"
    if why:
        failed.append((case["scene"], why + ": " + text.strip()[:300]))
    else:
        ok += 1
    print(f"{'ok  ' if not why else 'FAIL'} {case['scene']:<40} {elapsed:5.2f} s  {lines[0][:110] if lines else ''}")
for name, why in failed:
    print(f"FAIL {name}: {why}")
peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
print(f"corpus: {ok}/{len(manifest)} files handled with exit 2 and a clear one-line message; peak memory of any run {peak:.0f} MB")
print(f"{ok} passed, {len(failed)} failed")
sys.exit(0 if not failed else 1)

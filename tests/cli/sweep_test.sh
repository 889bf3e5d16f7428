#!/usr/bin/env bash
# Balance sweeps from the command line: shards merged = one unsharded run byte for byte; any --jobs gives
# the same file; a GNU parallel fan-out (local jobs, --sshlogin :) merges to the same result too.
set -euo pipefail
deixis=$1
out=$2
level=$3
rm -rf "$out"
mkdir -p "$out"
cd "$out"
fail() { echo "sweep test: FAILED: $*" >&2; exit 1; }

# The check: 32 runs unsharded, then shards 0/2 and 1/2 merged.
"$deixis" sweep "$level" --runs 32 --jobs 2 --out a > a.log 2>&1 || fail "unsharded sweep: $(tail -3 a.log)"
"$deixis" sweep "$level" --runs 32 --shard 0/2 --out s0 > s0.log 2>&1 || fail "shard 0/2"
"$deixis" sweep "$level" --runs 32 --shard 1/2 --out s1 > s1.log 2>&1 || fail "shard 1/2"
"$deixis" sweep merge s0 s1 --out m > m.log 2>&1 || fail "merge: $(tail -3 m.log)"
cmp a/runs.jsonl m/runs.jsonl || fail "merged runs.jsonl differs from the unsharded one"
cmp a/summary.json m/summary.json || fail "merged summary.json differs"
cmp a/summary.csv m/summary.csv || fail "merged summary.csv differs"
[ "$(wc -l < a/runs.jsonl)" -eq 32 ] || fail "expected 32 run lines"
for f in a/*-damage.png a/*-outcomes.png; do [ -s "$f" ] || fail "missing picture $f"; done

# The number of workers changes nothing.
"$deixis" sweep "$level" --runs 32 --jobs 1 --out j1 > j1.log 2>&1 || fail "--jobs 1"
cmp a/runs.jsonl j1/runs.jsonl || fail "--jobs 1 and --jobs 2 differ"

# Fan-out with GNU parallel, as over ssh hosts but on this machine (--sshlogin : is the local host).
parallel --will-cite --sshlogin : --jobs 2 \
  "'$deixis' sweep '$level' --runs 32 --shard {}/4 --out p{} > p{}.log 2>&1" ::: 0 1 2 3 || fail "parallel fan-out"
"$deixis" sweep merge p0 p1 p2 p3 --out pm > pm.log 2>&1 || fail "merge of the parallel shards"
cmp a/runs.jsonl pm/runs.jsonl || fail "parallel fan-out merged differs from the unsharded run"

# Refusals: a shard missing, a bad shard spec.
if "$deixis" sweep merge s0 --out x > x.log 2>&1; then fail "merging one shard of two succeeded"; fi
grep -q "shard 1/2 is missing" x.log || fail "no message for the missing shard: $(cat x.log)"
set +e
"$deixis" sweep "$level" --runs 4 --shard 2/2 --out y > y.log 2>&1
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "--shard 2/2 should exit 2, got $rc"
echo "sweep test: ok"

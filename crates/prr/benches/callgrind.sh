#!/bin/sh
# Instructions per dynamics evaluation and per RK4 substep, baseline and new, counted by
# callgrind (deterministic: independent of the load on the machine), and the ratios
# new / baseline. Collection is on only inside the loop over the bench's 512 states
# (`counted_loop` in benches/dynamics.rs).
# Usage (from the workspace root): sh crates/prr/benches/callgrind.sh
set -eu
command -v valgrind >/dev/null || { echo "callgrind.sh: valgrind not found (apt-get install valgrind)" >&2; exit 1; }
bin=$(cargo bench -p prr --bench dynamics --no-run 2>&1 | sed -n 's/.*Executable .*(\(.*\)).*/\1/p' | tail -1)
[ -x "$bin" ] || { echo "callgrind.sh: bench binary not found (cargo bench -p prr --bench dynamics --no-run)" >&2; exit 1; }
out=$(mktemp -d)
for case in eval-baseline eval-new substep-baseline substep-new; do
    PRR_CALLGRIND=$case valgrind --tool=callgrind --callgrind-out-file="$out/$case" \
        --toggle-collect='*counted_loop*' "$bin" >/dev/null 2>&1
    sed -n 's/^totals: *\([0-9]*\).*/\1/p' "$out/$case" > "$out/$case.ir"
done
awk -v d="$out" 'BEGIN {
    split("eval substep", what, " ")
    for (k = 1; k <= 2; k++) {
        getline b < (d "/" what[k] "-baseline.ir"); getline n < (d "/" what[k] "-new.ir")
        printf "%-8s instructions per state: baseline %d, new %d, new/baseline = %.3f\n", what[k], b / 512, n / 512, n / b
    }
}'
rm -r "$out"

#!/usr/bin/env bash
# The outputs of `tt simulate` at 10^6 samples: the time of a run writing CSV
# against the same run writing JSON, and how long a run takes to exit after
# SIGINT or SIGTERM once it has computed 10^6 samples (CSV: the stop alone;
# JSON: the stop plus writing the document of what it has). Run from the
# workspace: `bash benches/outputs.sh` (docs/benchmarks.md has the figures).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q -p tt
tt=target/release/tt
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

seconds() { date +%s.%N; }

echo "10^6 samples (--t-end 10000, dt 0.01):"
for format in csv json; do
    best=
    for _ in 1 2 3; do
        start=$(seconds)
        "$tt" simulate --t-end 10000 --output "$dir/run.$format" >/dev/null
        took=$(echo "$(seconds) - $start" | bc)
        if [ -z "$best" ] || [ "$(echo "$took < $best" | bc)" = 1 ]; then best=$took; fi
    done
    printf '  %-4s %6.2f s (best of 3), %s bytes\n' "$format" "$best" "$(stat -c %s "$dir/run.$format")"
done

# bytes the process has written (its samples: a CSV row, or a spilled
# JSON column's 8 bytes per value) from /proc/PID/io
written() { awk '/^wchar:/ {print $2}' "/proc/$1/io" 2>/dev/null || echo 0; }

echo "exit after a signal, at 10^6 samples computed:"
for format in csv json; do
    for signal in INT TERM; do
        "$tt" simulate --t-end 1e5 --output "$dir/long.$format" >/dev/null &
        pid=$!
        # 10^6 samples: the size of the complete 10^6-sample file written above
        # (CSV), or 8 bytes for each of its columns' values (JSON)
        if [ "$format" = csv ]; then need=$(stat -c %s "$dir/run.csv"); else need=$((8 * 1000001 * $(head -1 "$dir/run.csv" | tr ',' '\n' | wc -l))); fi
        while [ "$(written $pid)" -lt "$need" ]; do sleep 0.01; done
        start=$(seconds)
        kill -"$signal" $pid
        wait $pid || true
        took=$(echo "$(seconds) - $start" | bc)
        samples=$(if [ "$format" = csv ]; then echo $(( $(wc -l < "$dir/long.csv") - 1 )); else python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['samples']['t']))" "$dir/long.json"; fi)
        printf '  %-4s SIG%-4s exited %.3f s after the signal, %s samples written\n' "$format" "$signal" "$took" "$samples"
    done
done

#!/usr/bin/env bash
# How the cost of `tt` grows: a run against its end time and against its
# number of samples (instructions, steps, peak memory), a sweep against its
# number of runs and threads (wall time, peak memory), and the derivation of
# a body file against the size of its description (instructions, the
# engine's units of work, peak memory). Instructions are counted by callgrind, so they do
# not depend on the load of the machine; wall times do. Run from the
# workspace: `bash benches/scaling.sh` (docs/benchmarks.md, "How cost grows",
# has the figures). Needs valgrind (callgrind and callgrind_annotate); peak
# memory needs /usr/bin/time (Debian's `time` package).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q -p tt
tt=${CARGO_TARGET_DIR:-target}/release/tt
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

if ! command -v valgrind >/dev/null; then
    echo "valgrind is missing (apt-get install valgrind): the instruction counts need it" >&2
    exit 1
fi
if [ -x /usr/bin/time ]; then
    have_time=1
else
    have_time=
    echo "/usr/bin/time is missing (apt-get install time): peak memory is shown as -"
fi

seconds() { date +%s.%N; }

# run CMD...: runs it, keeping its status (tt simulate exits 3 or 4 for a
# run that stopped early or whose monitors disagree; the cost is the same)
run() { local rc=0; "$@" || rc=$?; if [ $rc != 0 ]; then echo "  (exit status $rc: $*)" >&2; fi; }

# instructions CMD...: the instructions the command executes (callgrind's
# "Collected" line); its standard output goes to $dir/out
instructions() {
    run valgrind --tool=callgrind --callgrind-out-file=/dev/null --log-file="$dir/vg.log" "$@" >"$dir/out"
    awk '/Collected :/ {print $NF}' "$dir/vg.log"
}

# peak CMD...: the command's peak resident memory in kB (or -); its standard
# output goes to $dir/out
peak() {
    if [ -n "$have_time" ]; then
        run /usr/bin/time -f %M -o "$dir/rss" "$@" >"$dir/out"
        tail -1 "$dir/rss"
    else
        run "$@" >"$dir/out"
        echo -
    fi
}

# from the summary of tt simulate in $dir/out
accepted() { sed -n 's/^steps: [0-9]* (\([0-9]*\) accepted.*/\1/p' "$dir/out"; }
rejected() { sed -n 's/^steps: .* \([0-9]*\) rejected.*/\1/p' "$dir/out"; }
rhs() { sed -n 's/.*rhs evaluations: \([0-9]*\).*/\1/p' "$dir/out"; }
theta_final() { sed -n 's/^final .*theta = \([0-9.]*\) rad.*/\1/p' "$dir/out"; }

bytes() { stat -c %s "$1"; }

# The sweeps first: their wall times are the only figures the load of the
# machine changes, and the script is best started when it is quiet.
echo "== tt sweep --grid alpha=0.1:0.5:N --grid gamma=0.8:1.3:N --rtol 1e-8 --t-end 8 =="
echo "  before: $(uptime)"
specs=(2:1 4:1 8:1 16:1 16:2)
declare -A wall rate most
for spec in "${specs[@]}"; do
    n=${spec%:*}; threads=${spec#*:}
    runs=$((n * n))
    best=; high=0
    for _ in 1 2 3; do
        start=$(seconds)
        m=$(peak "$tt" sweep --grid alpha=0.1:0.5:$n --grid gamma=0.8:1.3:$n --rtol 1e-8 --t-end 8 \
            --threads $threads --output "$dir/sweep$threads.csv")
        took=$(echo "$(seconds) - $start" | bc)
        if [ -z "$best" ] || [ "$(echo "$took < $best" | bc)" = 1 ]; then best=$took; fi
        if [ "$m" != - ] && [ "$m" -gt "$high" ]; then high=$m; fi
    done
    [ -n "$have_time" ] || high=-
    wall[$spec]=$(printf '%.3f' "$best")
    rate[$spec]=$(printf '%.0f' "$(echo "$runs / $best" | bc -l)")
    most[$spec]=$high
done
echo "  after:  $(uptime)"
if cmp -s "$dir/sweep1.csv" "$dir/sweep2.csv"; then
    echo "  256 runs: the CSV of 2 threads is byte for byte that of 1"
else
    echo "  256 runs: the CSV of 2 threads DIFFERS from that of 1"
fi
printf '  %5s %7s %14s %14s %12s %10s %10s\n' runs threads instructions instr/run 'wall (best)' runs/s peak_kB
for spec in "${specs[@]}"; do
    n=${spec%:*}; threads=${spec#*:}
    runs=$((n * n))
    if [ $threads = 1 ]; then
        ins=$(instructions "$tt" sweep --grid alpha=0.1:0.5:$n --grid gamma=0.8:1.3:$n --rtol 1e-8 --t-end 8 \
            --threads 1 --output "$dir/sweep.csv")
        per=$((ins / runs))
    else
        ins=-; per=-
    fi
    printf '  %5s %7s %14s %14s %10s s %10s %10s\n' \
        $runs $threads "$ins" "$per" "${wall[$spec]}" "${rate[$spec]}" "${most[$spec]}"
done
echo

echo "== the default tippe top against --t-end (dt 0.01) =="
echo "  peak memory: the same run with --output to a CSV file"
printf '  %6s %14s %9s %9s %10s %10s %12s %10s %12s\n' t_end instructions accepted rejected rhs_evals instr/rhs theta_final peak_kB csv_bytes
for t_end in 3 6 12 24 48; do
    n=$(instructions "$tt" simulate --t-end $t_end)
    a=$(accepted); r=$(rejected); f=$(rhs); th=$(theta_final)
    m=$(peak "$tt" simulate --t-end $t_end --output "$dir/t.csv")
    printf '  %6s %14s %9s %9s %10s %10s %12s %10s %12s\n' \
        $t_end "$n" "$a" "$r" "$f" $((n / f)) "$th" "$m" "$(bytes "$dir/t.csv")"
done
echo

echo "== the default tippe top (12 s) against the number of samples (--dt, --output CSV) =="
base=$(instructions "$tt" simulate)
printf '  tt simulate alone (no output): %s instructions, %s rhs evaluations, peak %s kB\n' \
    "$base" "$(rhs)" "$(peak "$tt" simulate)"
printf '  %7s %8s %14s %18s %10s %10s %12s\n' dt samples instructions beyond/sample rhs_evals peak_kB csv_bytes
for dt in 0.1 0.01 0.001 0.0001; do
    n=$(instructions "$tt" simulate --dt $dt --output "$dir/s.csv")
    f=$(rhs)
    samples=$(($(wc -l <"$dir/s.csv") - 1))
    m=$(peak "$tt" simulate --dt $dt --output "$dir/s.csv")
    printf '  %7s %8s %14s %18s %10s %10s %12s\n' \
        $dt $samples "$n" $(((n - base) / samples)) "$f" "$m" "$(bytes "$dir/s.csv")"
done
echo

# body KIND K: a tippe top (a sphere's mass, inertia, friction and centre of
# mass) whose support function is R plus a polynomial in cos(theta) of
# degree K: one term c cos^K (KIND one) or K terms c1 cos + ... + cK cos^K,
# each with a coefficient of its own (KIND full). The budget only lifts the
# limit on the derivation's work (docs/body-files.md, "Limits").
body() {
    local kind=$1 k=$2 j params="" terms=""
    if [ "$kind" = full ]; then
        for ((j = 1; j <= k; j++)); do
            params+=" c$j = 0.0001 [m],"
            if [ $j = 1 ]; then terms+=" + c1*cos(theta)"; else terms+=" + c$j*cos(theta).powi($j)"; fi
        done
    elif [ "$k" -gt 0 ]; then
        params=" c = 0.0001 [m]"
        if [ "$k" = 1 ]; then terms=" + c*cos(theta)"; else terms=" + c*cos(theta).powi($k)"; fi
    fi
    cat <<BODY
parameters = (
    m = 0.02 [kg], g = 9.81 [m/s^2], R = 0.02 [m], alpha = 0.3 [1]
    I1 = 3.008e-6 [kg m^2], I3 = 3.2e-6 [kg m^2], mu = 0.3 [s/m]
   $params
)
shape = support(R$terms)
centre_of_mass = -alpha * R * e3
inertia = axisymmetric(I1, I3)
friction = viscous(mu)
budget = 1000000000000
BODY
}

# tokens FILE: names, numbers, and each other character that is not space
tokens() {
    grep -oE '[A-Za-z_][A-Za-z0-9_]*|[0-9]+(\.[0-9]+)?([eE][-+]?[0-9]+)?|[^[:space:]]' "$1" | wc -l
}

# inclusive FUNCTION: the instructions executed inside FUNCTION (and what
# it calls) in the profile $dir/cg.out, or - if it is not there
inclusive() {
    callgrind_annotate --inclusive=yes --threshold=100 "$dir/cg.out" |
        awk -v f=":$1 [" '!found && index($0, f) { gsub(",", "", $1); print $1; found = 1 } END { if (!found) print "-" }'
}

echo "== derivation: tt describe --body-file FILE, support(R + polynomial in cos(theta)) =="
echo "  derivation: the instructions inside tt_description::derive::derive_counted;"
echo "  programs: inside tt_model::interpreted::InterpretedBody::with_evaluation (the body's"
echo "  programs and their machine code); beyond_support_R: the whole process less that of support(R)"
echo "  (a size whose command takes more than 60 s is stopped; callgrind only where it takes under 5 s)"
printf '  %5s %6s %6s %6s %14s %14s %14s %14s %16s %8s %8s\n' kind degree chars tokens units_of_work instructions \
    derivation programs beyond_support_R wall peak_kB
smallest=
for spec in one:0 one:1 one:2 one:4 one:8 one:16 full:2 full:4 full:8 full:16; do
    kind=${spec%:*}; k=${spec#*:}
    file="$dir/$kind$k.body"
    body "$kind" "$k" >"$file"
    start=$(seconds)
    rc=0
    timeout -k 5 60 "$tt" describe --body-file "$file" >"$dir/out" || rc=$?
    took=$(echo "$(seconds) - $start" | bc)
    if [ $rc = 124 ] || [ $rc = 137 ]; then
        printf '  %5s %6s %6s %6s   stopped after 60 s\n' "$kind" "$k" "$(bytes "$file")" "$(tokens "$file")"
        continue
    elif [ $rc != 0 ]; then
        printf '  %5s %6s %6s %6s   failed (exit status %s)\n' "$kind" "$k" "$(bytes "$file")" "$(tokens "$file")" $rc
        continue
    fi
    units=$(sed -n 's/^derivation: \([0-9]*\) units.*/\1/p' "$dir/out")
    if [ "$(echo "$took < 5" | bc)" = 1 ]; then
        run valgrind --tool=callgrind --callgrind-out-file="$dir/cg.out" --log-file="$dir/vg.log" \
            "$tt" describe --body-file "$file" >/dev/null
        n=$(awk '/Collected :/ {print $NF}' "$dir/vg.log")
        derivation=$(inclusive tt_description::derive::derive_counted)
        programs=$(inclusive tt_model::interpreted::InterpretedBody::with_evaluation)
        smallest=${smallest:-$n}
        beyond=$((n - smallest))
    else
        n=-; derivation=-; programs=-; beyond=-
    fi
    m=$(peak "$tt" describe --body-file "$file")
    printf '  %5s %6s %6s %6s %14s %14s %14s %14s %16s %6.2f s %8s\n' "$kind" "$k" "$(bytes "$file")" \
        "$(tokens "$file")" "$units" "$n" "$derivation" "$programs" "$beyond" "$took" "$m"
done

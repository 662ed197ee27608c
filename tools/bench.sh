#!/usr/bin/env bash
# Measures the engine against its linear-algebra floor and the sweep runner's throughput and
# memory, and prints one table with each figure beside its target (docs/performance.md).
#
#   tools/bench.sh [--no-sweep | --no-engine] [--sweep-repeats N] [STRINGBED_BENCH_FLAGS...]
#
# Configures and builds the `bench` preset (build/bench: STRINGBED_BENCHMARKS=ON, no tests), runs
# stringbed_bench (Google Benchmark; flags after the script's own are passed to it, e.g.
# --benchmark_repetitions=15), then runs a throwaway sweep with the stringbed executable under GNU
# time at 1 and 2 jobs and at 1,000 and 100,000 points, and as two 1-job runs at once (the
# machine's own speed-up for two processes; --no-engine: the sweep part only, a minute or two, to
# be run when the machine is least loaded). The raw benchmark output is kept in
# build/bench/bench-engine.log.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build/bench"
sweep=1
engine=1
sweep_repeats=5
bench_flags=()
while (($#)); do
    case "$1" in
        --no-sweep) sweep=0 ;;
        --no-engine) engine=0 ;;
        --sweep-repeats)
            [[ ${2:-} =~ ^[1-9][0-9]*$ ]] || { echo "bench.sh: --sweep-repeats takes a count of 1 or more" >&2; exit 2; }
            sweep_repeats=$2; shift ;;
        -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
        *) bench_flags+=("$1") ;;
    esac
    shift
done

work=$(mktemp -d "${TMPDIR:-/tmp}/stringbed-bench.XXXXXX")
trap 'rm -rf "$work"' EXIT

say() { printf 'bench.sh: %s\n' "$*" >&2; }

cd "$root"
say "configuring and building the bench preset in $build"
cmake --preset bench >"$work/configure.log" 2>&1 || { cat "$work/configure.log" >&2; exit 1; }
targets=$(ninja -C "$build" -t targets all 2>/dev/null | sed -n 's/^\([A-Za-z0-9_.-]*\): .*/\1/p')
has_target() { grep -qx "$1" <<<"$targets"; }
build_targets=()
if ((engine)); then
    if ! has_target stringbed_bench; then
        say "no stringbed_bench target: tools/CMakeLists.txt must add_subdirectory(bench) when STRINGBED_BENCHMARKS is ON"
        exit 1
    fi
    build_targets+=(stringbed_bench)
fi
if ((sweep)); then
    if has_target stringbed; then build_targets+=(stringbed); else say "no stringbed target: the sweep part is skipped"; sweep=0; fi
fi
if ((${#build_targets[@]})); then
    cmake --build --preset bench --target "${build_targets[@]}" -j2 >"$work/build.log" 2>&1 ||
        { tail -40 "$work/build.log" >&2; exit 1; }
fi

load_average() { cut -d' ' -f1 /proc/loadavg; }

# ---- Engine: points against LA units, in one Google Benchmark run.
load_engine=$(load_average)
if ((engine)); then
    say "running stringbed_bench (a few minutes; output in $build/bench-engine.log)"
    "$build/tools/bench/stringbed_bench" --table-tsv="$work/table.tsv" --benchmark_color=false \
        "${bench_flags[@]}" >"$build/bench-engine.log" 2>&1 ||
        { tail -20 "$build/bench-engine.log" >&2; exit 1; }
else
    load_engine="(not run)"
    : >"$work/table.tsv"
fi

# ---- Sweeps: throughput at 1 and 2 jobs, peak memory at 1,000 and 100,000 points.
# A normal load on a 16x19 rectangle (the preset's spacing rounded), swept over the mains' tension:
# every point is a z-linear solve, so the runner's own per-point cost and memory show.
write_config() {  # POINTS FILE
    cat >"$2" <<EOF
{
  "name": "bench-sweep",
  "scene": {
    "bed":     { "shape": "rectangle", "mains": 16, "crosses": 19,
                 "main_spacing_mm": 12.2, "cross_spacing_mm": 13.5 },
    "mains":   { "tension_N": 250.0 },
    "crosses": { "tension_N": 230.0 },
    "load":    { "force_N": 100.0, "angle_deg": 0.0, "at": { "main": 8, "cross": 10 } },
    "solver":  { "method": "paper", "increments": 100 }
  },
  "sweep": { "grid": [ { "path": "scene.mains.tension_N", "from": 150, "to": 300, "count": $1 } ] }
}
EOF
}

# run_sweep POINTS JOBS TAG: prints "wall_s cpu_s max_rss_kib balance". While it runs, the CPU
# time of each of its threads is sampled from /proc; balance = total / busiest thread is the
# speed-up an idle machine could give at most (the wall-clock speed-up also depends on how the
# kernel shares the cores with other work).
run_sweep() {
    local cfg="$work/sweep-$1.json" out="$work/out-$3" tv="$work/time-$3.txt" threads="$work/threads-$3"
    [[ -f $cfg ]] || write_config "$1" "$cfg"
    rm -rf "$out"
    : >"$threads"
    /usr/bin/time -v -o "$tv" "$build/tools/stringbed/stringbed" run "$cfg" --out "$out" --jobs "$2" \
        --max-points 200000 --allow-large >"$work/run-$3.log" 2>&1 &
    local timer=$! child="" snapshot
    while kill -0 "$timer" 2>/dev/null; do
        [[ -n $child ]] || child=$(pgrep -P "$timer" || true)
        if [[ -n $child ]]; then
            snapshot=$(cat /proc/"$child"/task/*/stat 2>/dev/null | awk '{ print $1, $14 + $15 }' || true)
            [[ -z $snapshot ]] || echo "$snapshot" >"$threads"
        fi
        sleep 0.2
    done
    if ! wait "$timer"; then
        say "stringbed run failed ($1 points, $2 jobs):"; tail -5 "$work/run-$3.log" >&2; return 1
    fi
    rm -rf "$out"  # measured: its results are not needed, and repeats would pile them up
    local balance
    balance=$(awk '{ sum += $2; if ($2 > max) max = $2 } END { print (max > 0) ? sum / max : 1 }' "$threads")
    awk -v balance="$balance" '
        /User time \(seconds\)/ { user = $NF }
        /System time \(seconds\)/ { sys = $NF }
        /Maximum resident set size/ { rss = $NF }
        /Elapsed \(wall clock\)/ { n = split($NF, t, ":"); wall = 0; for (i = 1; i <= n; ++i) wall = wall * 60 + t[i] }
        END { printf "%.3f %.3f %d %.3f\n", wall, user + sys, rss, balance }' "$tv"
}

# run_pair POINTS TAG: two 1-job sweeps at once, as separate processes; prints the later one's wall
# time. 2 x (1-job wall) / this is the speed-up this machine gives two independent processes
# right now, the bound for what two threads of one process can reach.
run_pair() {
    local cfg="$work/sweep-$1.json" a b side failed=0 pids=()
    [[ -f $cfg ]] || write_config "$1" "$cfg"
    rm -rf "$work/out-$2-a" "$work/out-$2-b"
    for side in a b; do
        /usr/bin/time -f '%e' -o "$work/time-$2-$side.txt" "$build/tools/stringbed/stringbed" run "$cfg" \
            --out "$work/out-$2-$side" --jobs 1 --max-points 200000 --allow-large >"$work/run-$2-$side.log" 2>&1 &
        pids+=($!)
    done
    wait "${pids[0]}" || failed=1
    wait "${pids[1]}" || failed=1
    if ((failed)); then
        say "stringbed run failed ($1 points, a pair of 1-job runs):"
        tail -5 "$work/run-$2-a.log" "$work/run-$2-b.log" >&2; return 1
    fi
    rm -rf "$work/out-$2-a" "$work/out-$2-b"
    a=$(tail -1 "$work/time-$2-a.txt"); b=$(tail -1 "$work/time-$2-b.txt")
    awk -v a="$a" -v b="$b" 'BEGIN { print (a > b) ? a : b }'
}
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

row() { printf '%s\t%s\t%s\t%s\n' "$@" >>"$work/table.tsv"; }

load_sweep=$(load_average)
if ((sweep)); then
    say "running sweeps with stringbed (1,000 and 100,000 points at 1 and 2 jobs, $sweep_repeats repeats)"
    big=100000 small=1000
    : >"$work/walls-1" ; : >"$work/walls-2" ; : >"$work/cpus-1" ; : >"$work/cpus-2"
    : >"$work/rss-big-1" ; : >"$work/rss-big-2" ; : >"$work/balance-2" ; : >"$work/walls-pair"
    for ((r = 1; r <= sweep_repeats; ++r)); do
        for jobs in 1 2; do  # alternating, so that both see the same machine
            res=$(run_sweep $big $jobs "big-$jobs-$r") || exit 1
            read -r wall cpu rss balance <<<"$res"
            echo "$wall" >>"$work/walls-$jobs"; echo "$cpu" >>"$work/cpus-$jobs"; echo "$rss" >>"$work/rss-big-$jobs"
            echo "$balance" >>"$work/balance-$jobs"
        done
        run_pair $big "pair-$r" >>"$work/walls-pair" || exit 1
    done
    res=$(run_sweep $small 1 "small-1") || exit 1
    read -r _ _ rss_small_1 <<<"$res"
    res=$(run_sweep $small 2 "small-2") || exit 1
    read -r _ _ rss_small_2 <<<"$res"
    wall1=$(median <"$work/walls-1"); wall2=$(median <"$work/walls-2")
    cpu1=$(median <"$work/cpus-1"); cpu2=$(median <"$work/cpus-2")
    balance2=$(median <"$work/balance-2")
    wall_pair=$(median <"$work/walls-pair")
    rss_big_1=$(sort -n "$work/rss-big-1" | tail -1); rss_big_2=$(sort -n "$work/rss-big-2" | tail -1)

    row "[sweep: stringbed run, 16x19 rectangle, normal load, medians of $sweep_repeats runs]" "" "" ""
    awk -v p=$big -v w1="$wall1" -v w2="$wall2" -v c1="$cpu1" -v c2="$cpu2" -v b2="$balance2" -v wp="$wall_pair" \
        -v rb1="$rss_big_1" -v rb2="$rss_big_2" -v rs1="$rss_small_1" -v rs2="$rss_small_2" '
        function verdict(ok) { return ok ? "PASS" : "FAIL" }
        BEGIN {
            OFS = "\t"
            s = w1 / w2
            print "throughput, 1 job (100,000 points)", sprintf("%.0f points/s (%.2f s)", p / w1, w1), "", ""
            print "throughput, 2 jobs (100,000 points)", sprintf("%.0f points/s (%.2f s)", p / w2, w2), "", ""
            print "speed-up 2 jobs / 1 job (wall clock)", sprintf("%.2f", s), ">= 1.8", verdict(s >= 1.8)
            print "the machine: two independent 1-job runs at once, 2 x 1 job / their wall", sprintf("%.2f", 2 * w1 / wp), "", ""
            print "2-job speed-up over the machine speed-up above", sprintf("%.2f", s / (2 * w1 / wp)), "", ""
            print "CPU time per point, 1 job / 2 jobs", sprintf("%.1f us / %.1f us", c1 / p * 1e6, c2 / p * 1e6), "", ""
            print "2 jobs: total CPU / busiest thread (idle-machine bound)", sprintf("%.2f", b2), "", ""
            print "max RSS, 1 job: 1,000 / 100,000 points", sprintf("%.1f / %.1f MiB", rs1 / 1024, rb1 / 1024), "", ""
            print "max RSS, 2 jobs: 1,000 / 100,000 points", sprintf("%.1f / %.1f MiB", rs2 / 1024, rb2 / 1024), "", ""
            g1 = rb1 / rs1; g2 = rb2 / rs2
            print "max RSS growth 1k -> 100k (1 job, 2 jobs)", sprintf("%+.1f%%, %+.1f%%", (g1 - 1) * 100, (g2 - 1) * 100),
                  "<= +10%", verdict(g1 <= 1.1 && g2 <= 1.1)
            m = (rb1 > rb2 ? rb1 : rb2) / 1024
            print "max RSS of the 100,000-point sweep", sprintf("%.1f MiB", m), "< 64 MiB", verdict(m < 64)
        }' >>"$work/table.tsv"
else
    row "[sweep]" "" "" ""
    row "sweep throughput and memory" "not measured (no stringbed executable or --no-sweep)" "" "n/a"
fi

row "[machine]" "" "" ""
row "load average (1 min) before engine, before sweeps, at end" "$load_engine, $load_sweep, $(load_average)" \
    "< $(nproc) for clean wall times" ""

# ---- The table.
printf '\nstringbed benchmarks, %s, %s cores (%s)\n\n' "$(date -u +%Y-%m-%dT%H:%MZ)" "$(nproc)" \
    "$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)"
awk -F'\t' '
    { q[NR] = $1; v[NR] = $2; t[NR] = $3; d[NR] = $4
      if ($1 !~ /^\[/) { if (length($1) > wq) wq = length($1); if (length($2) > wv) wv = length($2); if (length($3) > wt) wt = length($3) } }
    END {
        printf "%-" wq "s  %-" wv "s  %-" wt "s  %s\n", "quantity", "value", "target", "verdict"
        for (i = 1; i <= NR; ++i) {
            if (q[i] ~ /^\[/) { printf "-- %s\n", substr(q[i], 2, length(q[i]) - 2); continue }
            printf "%-" wq "s  %-" wv "s  %-" wt "s  %s\n", q[i], v[i], t[i], d[i]
        }
    }' "$work/table.tsv"

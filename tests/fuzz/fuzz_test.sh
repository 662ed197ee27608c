#!/usr/bin/env bash
# Builds the config fuzzer in its own clang tree and fuzzes for a bounded time.
# Usage: fuzz_test.sh SOURCE_DIR BUILD_DIR [SECONDS]
# Seeds: the shipped configs and the bad-input catalogue, copied, so the fuzzer's additions to
# the corpus stay in BUILD_DIR. Exits 1 when the fuzzer finds a crash (the reproducer's path is
# printed), 77 (skipped) when clang++ is not installed.
set -euo pipefail

src=$(realpath "$1")
build=$2
seconds=${3:-60}
here=$src/tests/fuzz

clang=$(command -v clang++ || true)
[[ -n $clang ]] || { echo "clang++ not found: fuzz test skipped"; exit 77; }

t0=$(date +%s)
# Coverage instrumentation (fuzzer-no-link) and ASan+UBSan on everything the target links:
# engine, sweeps and the target itself. -O1 with line tables, asserts on, as libFuzzer advises.
if [[ ! -f $build/CMakeCache.txt ]]; then
    cmake -S "$src" -B "$build" -G Ninja \
        -DCMAKE_CXX_COMPILER="$clang" \
        -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_CXX_FLAGS_RELEASE="-O1 -gline-tables-only" \
        -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link" \
        "-DSTRINGBED_SANITIZE=address;undefined" \
        -DSTRINGBED_FUZZ=ON -DSTRINGBED_TESTS=ON -DCMAKE_UNITY_BUILD=ON >"$build.configure.log" 2>&1 ||
        { cat "$build.configure.log"; exit 1; }
fi
cmake --build "$build" --target config_fuzz -j2
t1=$(date +%s)
echo "build: $((t1 - t0)) s"

corpus=$build/corpus
artifacts=$build/artifacts
rm -rf "$corpus" "$artifacts"
mkdir -p "$corpus" "$artifacts"
find "$src/configs" -name '*.json' -exec cp {} "$corpus/" \;
for f in "$src"/tests/bad_inputs/cases/*.json "$src"/tests/bad_inputs/cases/*.bin; do
    cp "$f" "$corpus/"
done

/usr/bin/python3 "$here/make_dict.py" "$src/configs/schema/stringbed.schema.json" "$build/config.dict"

code=0
# Two fuzzing processes (libFuzzer's fork mode), one per core, sharing the corpus; a timeout or
# an out-of-memory input stops the run as a crash does (fork mode ignores them by default).
"$build/tests/fuzz/config_fuzz" "$corpus" \
    -fork=2 -ignore_timeouts=0 -ignore_ooms=0 -dict="$build/config.dict" \
    -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 \
    -artifact_prefix="$artifacts/" -print_final_stats=1 >"$build/fuzz.log" 2>&1 || code=$?
t2=$(date +%s)
echo "fuzz: $((t2 - t1)) s, exit $code"
grep -E '^(#[0-9]+.*(DONE|pulse)|stat::number_of_executed_units|stat::peak_rss_mb)' "$build/fuzz.log" | tail -4 || true

found=$(find "$artifacts" -type f | sort)
if [[ $code != 0 || -n $found ]]; then
    grep -E 'ERROR|SUMMARY|Test unit written|terminate|what\(\)' "$build/fuzz.log" | head -20 || true
    for f in $found; do echo "reproducer: $f"; done
    echo "full log: $build/fuzz.log"
    echo "reproduce: $build/tests/fuzz/config_fuzz REPRODUCER"
    exit 1
fi

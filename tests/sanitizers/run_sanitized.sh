#!/usr/bin/env bash
# Builds a sanitized tree and runs tests in it; any sanitizer report fails. See docs/reliability.md.
# Usage: run_sanitized.sh asan_ubsan|tsan SOURCE_DIR BUILD_DIR
#
#   asan_ubsan  address + undefined (GCC), the whole suite except the nested sanitizer, fuzz and
#               Slurm tests and those that run no C++ code (labels plot, schema, layout): each
#               doctest program whole, then the tests that scripts run (every one has a label)
#   tsan        thread (clang, for the full function names tsan.supp matches): tsan_probe, the
#               runner's unit tests and the cli tests
#
# Every sanitizer writes its reports to BUILD_DIR/sanitizer-logs/ (log_path), so a report from a
# child process whose exit code a test does not look at still fails this test.
set -euo pipefail

kind=$1
source_dir=$(realpath "$2")
build_dir=$(realpath -m "$3")
here=$(cd "$(dirname "$0")" && pwd)
logs=$build_dir/sanitizer-logs

fail() { echo "FAIL [sanitizers.$kind]: $*" >&2; exit 1; }
now() { date +%s.%N; }
seconds_since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.0f", b - a }'; }

# A unity build: the sources of each target compiled in batches, which parse the heavy headers
# (Eigen, nlohmann/json, doctest) once a batch. The ordinary tree compiles each file alone, so a
# missing include still shows there. Measured for asan_ubsan on 2 cores: 250 s against 322 s.
configure=(-G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSTRINGBED_TESTS=ON -DSTRINGBED_WERROR=OFF
           -DSTRINGBED_BENCHMARKS=OFF -DSTRINGBED_FUZZ=OFF -DCMAKE_UNITY_BUILD=ON)
case $kind in
asan_ubsan)
    # -O1 and line tables halve the compile time of -O2 -g (measured on sweeps/run/runner.cpp:
    # 6.4 s against 12.6 s of CPU; 3.9 s for the Release build) and keep file:line in reports.
    # The test code at -O0 (the libraries keep -O1): test_sweeps_run's unity batch compiles in 25 s
    # of CPU against 47 s.
    # UBSan's null and alignment checks, at every access through a pointer or reference, take
    # 40% of the compile time (a sweeps batch: 28 s of CPU without them against 46 s). ASan still
    # reports a null pointer that is dereferenced (SEGV), though not a null reference bound or a
    # member function called on null without a dereference; the code reinterprets no memory.
    configure+=("-DSTRINGBED_SANITIZE=address;undefined" "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG"
                -DSTRINGBED_TEST_OPTIMIZATION=-O0 "-DSTRINGBED_SANITIZE_OMIT=null;alignment")
    targets=(all)
    ;;
tsan)
    clang=$(command -v clang++) || fail "needs clang++ (tools/setup.sh installs it)"
    symbolizer=$(command -v llvm-symbolizer || command -v llvm-symbolizer-14 ||
                 ls /usr/lib/llvm-14/bin/llvm-symbolizer 2>/dev/null) ||
        fail "needs llvm-symbolizer (Debian package llvm): tsan.supp matches full function names"
    # The symbolizer's own complaints (a module it cannot open) would land on the stderr of the
    # program under test, which the CLI tests check line by line: a wrapper drops them.
    mkdir -p "$build_dir/symbolizer"
    printf '#!/bin/sh\nexec %s "$@" 2>/dev/null\n' "$symbolizer" >"$build_dir/symbolizer/llvm-symbolizer"
    chmod +x "$build_dir/symbolizer/llvm-symbolizer"
    symbolizer=$build_dir/symbolizer/llvm-symbolizer
    # -O1 and line tables: 11% less compile time than -O2 -g (the largest batch, 23.5 s of CPU
    # against 26.5 s), and still the full names of the frames that are not inlined, which is
    # where the suppressions' TBB filters are (tsan_probe checks that they still match).
    configure+=(-DSTRINGBED_SANITIZE=thread "-DCMAKE_CXX_COMPILER=$clang"
                "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG")
    targets=(stringbed test_sweeps_run tsan_probe)
    ;;
*)
    fail "unknown kind"
    ;;
esac

mkdir -p "$build_dir"
start=$(now)
cmake -S "$source_dir" -B "$build_dir" "${configure[@]}" >"$build_dir.configure.log" 2>&1 ||
    { cat "$build_dir.configure.log" >&2; fail "configure failed"; }
cmake --build "$build_dir" --target "${targets[@]}" -j2 >"$build_dir.build.log" 2>&1 ||
    { tail -50 "$build_dir.build.log" >&2; fail "build failed"; }
echo "sanitizers.$kind: configured and built ${targets[*]} in $(seconds_since "$start") s"

rm -rf "$logs" && mkdir -p "$logs"
# One runtime's options only: clang's TSan runtime also reads UBSAN_OPTIONS (its log_path too).
tsan_options() {  # tsan_options LOG_DIR
    echo "log_path=$1/tsan:suppressions=$here/tsan.supp:external_symbolizer_path=${symbolizer:-}:second_deadlock_stack=1"
}
case $kind in
asan_ubsan)
    export ASAN_OPTIONS="log_path=$logs/asan:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1"
    export UBSAN_OPTIONS="log_path=$logs/ubsan:print_stacktrace=1:halt_on_error=1"
    ;;
tsan)
    TSAN_OPTIONS=$(tsan_options "$logs")
    export TSAN_OPTIONS
    ;;
esac
# Fewer kills than in the ordinary tree: each run is several times slower here.
export STRINGBED_FAULT_KILLS=10

# Prints each report in the logs; true when there is one.
reports_in() {
    local found=1
    for file in "$1"/*; do
        [[ -e $file ]] || continue
        if grep -qE 'WARNING: ThreadSanitizer|ERROR: (Address|Leak)Sanitizer|runtime error:|^SUMMARY: ' "$file"; then
            echo "---- $file" >&2
            head -80 "$file" >&2
            found=0
        fi
    done
    return $found
}

start=$(now)
status=0
case $kind in
asan_ubsan)
    # The doctest programs whole, two at a time, each in its folder as under ctest: one process a
    # program rather than one a test case (34 s against 55 s on two cores, the sanitizers' start-up
    # being paid once a process). A sanitizer error stops the program's remaining test cases.
    programs=$build_dir/tests/doctest-programs.txt
    xargs -d '\n' -P2 -I{} bash -c 'cd "$(dirname "$1")" && timeout 300 "$1" >"$1.sanitized.log" 2>&1 ||
        { code=$?; tail -30 "$1.sanitized.log"; echo "FAIL: $1 (exit $code; log: $1.sanitized.log)"; exit 1; }' _ {} \
        <"$programs" >&2 || status=1
    # Then the tests that scripts run, every one of which has a label; a test with none that is not
    # a doctest case would be left out here, so it fails this test instead.
    unlabeled=$(ctest --test-dir "$build_dir" --show-only=json-v1 -LE . | python3 -c '
import json, sys
programs = set(open(sys.argv[1]).read().splitlines())
for test in json.load(sys.stdin)["tests"]:
    if test.get("command", [""])[0] not in programs:
        print(test["name"])' "$programs") || fail "could not list the tests"
    [[ -z $unlabeled ]] || { echo "tests without a label, not run under the sanitizer: $unlabeled" >&2; status=1; }
    ctest --test-dir "$build_dir" -j2 --timeout 300 --output-on-failure \
          -L . -LE '^(sanitizers|fuzz|slurm|plot|schema|layout)$' || status=$?
    ;;
tsan)
    # The suppressions must leave a real race reported and hide the TBB hand-offs.
    probe=$build_dir/tests/sanitizers/tsan_probe
    probe_logs=$build_dir/probe-logs
    for mode in clean racy; do
        rm -rf "$probe_logs" && mkdir -p "$probe_logs"
        TSAN_OPTIONS=$(tsan_options "$probe_logs") "$probe" "$mode" >"$probe_logs.out" 2>&1 || true
        grep -q ' 2 threads' "$probe_logs.out" || { cat "$probe_logs.out" >&2; fail "tsan_probe $mode did not run on two threads"; }
        if [[ $mode == clean ]]; then
            ! reports_in "$probe_logs" || fail "tsan.supp leaves the TBB hand-offs of a race-free pipeline reported"
        else
            grep -q 'SUMMARY: ThreadSanitizer: data race .*tsan_probe.cpp:.* in .*compute' "$probe_logs"/* 2>/dev/null ||
                fail "tsan.supp hides the deliberate race of tsan_probe racy"
        fi
    done
    echo "sanitizers.tsan: tsan_probe: race-free pipeline clean, deliberate race reported"
    "$build_dir/tests/unit/sweeps/run/test_sweeps_run" >"$build_dir.unit.log" 2>&1 ||
        { tail -30 "$build_dir.unit.log" >&2; status=1; }
    tail -3 "$build_dir.unit.log"
    ctest --test-dir "$build_dir" -j2 --timeout 300 --output-on-failure -R '^cli\.' || status=$?
    ;;
esac
echo "sanitizers.$kind: tests ran in $(seconds_since "$start") s"

if reports_in "$logs"; then
    fail "sanitizer reports (above)"
fi
[[ $status == 0 ]] || fail "tests failed under the sanitizer (above)"
echo "ok [sanitizers.$kind]: no sanitizer report"

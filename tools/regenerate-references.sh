#!/usr/bin/env bash
# Rebuilds the committed reference results, results/reference/NAME/, from
# configs/reference/NAME.json, and results/reference/paper/NAME/ from configs/paper/NAME.json (named
# paper/NAME here), with a built stringbed. Run it when a change is meant to move the
# numbers, then review `git diff results/reference` before committing.
#
#   tools/regenerate-references.sh [--force] [STRINGBED [NAME...]]
#
# STRINGBED defaults to build/release/tools/stringbed/stringbed; NAME defaults to every config in
# configs/reference/ and configs/paper/. A directory is rewritten only when `stringbed compare` finds a difference
# (or with --force), so regenerating without a change in the numbers leaves the files, timings
# included, as they are. Only the *.csv files of a run are kept (manifest.json holds dates).
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
force=0
if [[ ${1:-} == --force ]]; then
    force=1
    shift
fi
binary=${1:-$root/build/release/tools/stringbed/stringbed}
shift || true
if [[ ! -x $binary ]]; then
    echo "regenerate-references: no stringbed binary at $binary (build it, or pass its path)" >&2
    exit 2
fi

names=("$@")
if (( ${#names[@]} == 0 )); then
    for config in "$root"/configs/reference/*.json; do
        names+=("$(basename "$config" .json)")
    done
    for config in "$root"/configs/paper/*.json; do
        names+=("paper/$(basename "$config" .json)")
    done
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

for name in "${names[@]}"; do
    if [[ $name == paper/* ]]; then
        config=$root/configs/paper/${name#paper/}.json
    else
        config=$root/configs/reference/$name.json
    fi
    target=$root/results/reference/$name
    if [[ ! -d $target && -d $target.old ]]; then  # an earlier run stopped between its two renames
        mv "$target.old" "$target"
    fi
    rm -rf "$target.new" "$target.old"  # what an earlier run stopped before it had swapped in
    if [[ ! -f $config ]]; then
        echo "regenerate-references: no config $config" >&2
        exit 2
    fi
    # Exit code 1 means some points failed, which a reference may show on purpose.
    status=0
    mkdir -p "$(dirname "$work/$name")"
    "$binary" run "$config" --out "$work/$name" --jobs 2 >/dev/null || status=$?
    if (( status > 1 )); then
        echo "regenerate-references: stringbed run $config failed with exit code $status" >&2
        exit 1
    fi
    if [[ -d $target ]] && (( force == 0 )) &&
        "$binary" compare "$target" "$work/$name" >"$work/$name.compare"; then
        echo "$name: unchanged"
        continue
    fi
    if [[ -d $target ]]; then
        echo "$name: updated; what moved:"
        "$binary" compare "$target" "$work/$name" | sed 's/^/    /' || true
    else
        echo "$name: created"
    fi
    # The new folder is made beside the old one, then swapped in by renames: stopped at any
    # moment, the reference is the old one, the new one, or the old one as NAME.old beside NAME.new
    # (put back as NAME at the start of the next run, before anything else).
    rm -rf "$target.new" "$target.old"
    mkdir -p "$target.new"
    cp "$work/$name"/*.csv "$target.new"/
    if [[ -d $target ]]; then
        mv "$target" "$target.old"
    fi
    mv "$target.new" "$target"
    rm -rf "$target.old"
done

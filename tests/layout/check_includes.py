#!/usr/bin/env python3
"""Checks the source tree's layering from its #include lines.

- engine/ is the numerical core: it includes only itself, the standard library and Eigen (no
  JSON, no files, no threads of its own). Project headers count however they are included
  ("..." or <...>).
- sweeps/ is split into folders that include only from the folders before them
  (sweeps/CMakeLists.txt lists them in that order and says what each holds); converge needs io
  alone.

Usage: check_includes.py SOURCE_DIR. Prints one line per violation and exits 1 if there is any.
"""
import pathlib
import re
import sys

# What each sweeps/ folder may include from the others, in the order sweeps/CMakeLists.txt adds them.
SWEEPS_ORDER = ["io", "config", "table", "run", "converge"]
SWEEPS_ALLOWED = {
    "io": set(),
    "config": {"io"},
    "table": {"io", "config"},
    "run": {"io", "config", "table"},
    "converge": {"io"},
}
# The headers of the C++20 standard library the engine may include: all but files, streams to the
# terminal, threads and synchronisation (a point runs on one thread; the sweeps run the threads).
ENGINE_STANDARD = set("""
    algorithm any array bit bitset cassert cctype cerrno cfloat charconv chrono cinttypes climits
    cmath compare complex concepts cstddef cstdint cstdlib cstring deque exception execution
    format forward_list functional initializer_list iomanip ios iosfwd istream iterator limits
    list locale map memory memory_resource new numbers numeric optional ostream queue random
    ranges ratio regex set source_location span sstream stack stdexcept string string_view
    system_error tuple type_traits typeindex typeinfo unordered_map unordered_set utility
    valarray variant vector version
""".split())

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def includes(path):
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        m = INCLUDE.match(line)
        if m:
            yield number, m.group(1) == '"', m.group(2)


def main():
    root = pathlib.Path(sys.argv[1]).resolve()
    problems = []

    def report(path, number, text):
        problems.append(f"{path.relative_to(root)}:{number}: {text}")

    listed = re.search(r"foreach\(part ([a-z ]+)\)", (root / "sweeps/CMakeLists.txt").read_text())
    if not listed or listed.group(1).split() != SWEEPS_ORDER:
        problems.append(f"sweeps/CMakeLists.txt: expected foreach(part {' '.join(SWEEPS_ORDER)})")
    folders = sorted(p.name for p in (root / "sweeps").iterdir() if p.is_dir())
    if folders != sorted(SWEEPS_ORDER):
        problems.append(f"sweeps/: folders {folders}, expected {sorted(SWEEPS_ORDER)}")

    sources = [p for d in ("engine", "sweeps") for p in sorted((root / d).rglob("*"))
               if p.suffix in (".hpp", ".cpp")]
    for path in sources:
        top = path.relative_to(root).parts[0]
        for number, quoted, name in includes(path):
            project = name.startswith(("engine/", "sweeps/", "tools/", "tests/"))
            if not quoted and not project:
                if top == "engine" and not (name.startswith("Eigen/") or name in ENGINE_STANDARD):
                    report(path, number, f"the engine includes <{name}>: only the standard library "
                                         "(no files, threads or terminal) and Eigen")
                continue
            target = (root / name) if project else (path.parent / name)
            target = target.resolve()
            if not target.is_file():
                report(path, number, f'"{name}" does not exist')
                continue
            where = target.relative_to(root).parts
            if top == "engine":
                if where[0] != "engine":
                    report(path, number, f'the engine includes "{name}" from outside engine/')
                continue
            if where[0] == "engine":
                continue
            if where[0] != "sweeps":
                report(path, number, f'"{name}" is outside engine/ and sweeps/')
                continue
            part, other = path.relative_to(root).parts[1], where[1]
            if other != part and other not in SWEEPS_ALLOWED.get(part, set()):
                allowed = ", ".join(sorted(SWEEPS_ALLOWED.get(part, set()))) or "no other sweeps folder"
                report(path, number, f'sweeps/{part} includes "{name}" from sweeps/{other}; '
                                     f"it may include from {allowed} only")
    for line in problems:
        print(line)
    print(f"checked {len(sources)} files: {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

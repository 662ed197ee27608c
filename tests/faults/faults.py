#!/usr/bin/env python3
"""Fault tests of `stringbed run`: killed, interrupted, unwritable and full output directories.

Usage: faults.py CASE STRINGBED SWEEP_JSON

Each case works in a fresh temporary directory and exits non-zero on the first failed check.
Every case compares its final results with an uninterrupted run of the same config: points.csv,
field.csv and curve.csv must be the same bytes once the *_ms columns are dropped, with the point
column exactly 0..N-1. The cases that mount file systems need root; without it they exit 77
(skipped). Whatever they mount is unmounted on the way out, also on failure.

Environment: STRINGBED_FAULT_SEED (default 20181212) seeds the random kill delays,
STRINGBED_FAULT_KILLS (default 30) is the number of SIGKILLs of kill.resume_identical.
"""

import csv
import hashlib
import io
import json
import os
import random
import re
import shlex
import shutil
import signal
import subprocess
import sys
import tempfile
import time

FINAL_NAMES = ("points.csv", "field.csv", "curve.csv")
SKIP = 77


class Failure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


FIELD = re.compile(r'("(?:[^"]|"")*"|[^,"\n]*)(,|\n)')


def without_timings(path):
    """The bytes of CSV file `path` without its *_ms columns: every other field is kept exactly
    as written (quotes included), so a change of quoting or number format is a difference."""
    with open(path, newline="") as f:
        text = f.read()
    header = next(csv.reader([text.split("\n", 1)[0]]), [])
    drop = {i for i, name in enumerate(header) if name.endswith("_ms")}
    if not drop:
        return text
    out = []
    column = 0
    pos = 0
    while pos < len(text):
        match = FIELD.match(text, pos)
        if match is None or match.end() == pos:
            raise Failure(f"{path}: not CSV at byte {pos}")
        if column not in drop:
            out.append(match.group(1))
            out.append(",")
        column += 1
        if match.group(2) == "\n":
            if out and out[-1] == ",":
                out[-1] = "\n"
            else:
                out.append("\n")
            column = 0
        pos = match.end()
    return "".join(out)


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


class Sweep:
    """The stringbed binary, the config and the reference results of an uninterrupted run."""

    def __init__(self, binary, config, work):
        self.binary = binary
        self.config = config
        self.work = work
        self.reference = os.path.join(work, "reference")
        start = time.monotonic()
        result = self.run(self.reference)
        self.seconds = time.monotonic() - start
        check(result.returncode == 0, f"the uninterrupted run exited {result.returncode}: {result.stderr}")
        self.points = len(self.rows(os.path.join(self.reference, "points.csv")))
        check(self.points >= 100, f"the fault sweep has only {self.points} points")
        self.expected = {name: without_timings(os.path.join(self.reference, name))
                         for name in FINAL_NAMES if os.path.exists(os.path.join(self.reference, name))}
        self.tables = sorted(name for name in os.listdir(self.reference)
                             if name.endswith(".csv") and name not in FINAL_NAMES)
        print(f"uninterrupted run: {self.points} points in {self.seconds:.2f} s, "
              f"files {sorted(self.expected)} and tables {self.tables}")

    def command(self, out, *extra, jobs=2, binary=None, config=None):
        return [binary or self.binary, "run", config or self.config, "--out", out, "--jobs", str(jobs), *extra]

    def run(self, out, *extra, jobs=2, user=None, timeout=300):
        if user is None:
            command = self.command(out, *extra, jobs=jobs)
        else:
            # Another user runs copies of the binary and the config kept in the work directory:
            # the source and build trees may lie where only their owner can look (a clone under
            # `mktemp -d`), and what is tested is the output directory's permission.
            shared = os.path.join(self.work, "shared")
            if not os.path.isdir(shared):
                os.makedirs(shared)
                shutil.copy2(self.binary, shared)
                shutil.copy2(self.config, shared)
                os.chmod(shared, 0o755)
            command = ["setpriv", f"--reuid={user}", f"--regid={user}", "--clear-groups",
                       *self.command(out, *extra, jobs=jobs,
                                     binary=os.path.join(shared, os.path.basename(self.binary)),
                                     config=os.path.join(shared, os.path.basename(self.config)))]
        return subprocess.run(command, capture_output=True, text=True, timeout=timeout)

    def start(self, out, *extra):
        return subprocess.Popen(self.command(out, *extra), stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True)

    @staticmethod
    def rows(path):
        with open(path, newline="") as f:
            return list(csv.DictReader(f))

    def check_final_files(self, out):
        """Files under their final names are whole: each is the reference's (timings aside)."""
        for name in FINAL_NAMES:
            path = os.path.join(out, name)
            if os.path.exists(path):
                check(name in self.expected, f"{path}: not written by the uninterrupted run")
                check(without_timings(path) == self.expected[name],
                      f"{path}: under its final name but not the whole file")
        manifest = os.path.join(out, "manifest.json")
        if os.path.exists(manifest):
            with open(manifest) as f:
                document = json.load(f)  # a torn manifest does not parse
            check(document["points"] == self.points, f"{manifest}: points {document['points']}")
            for name in self.expected:
                check(os.path.exists(os.path.join(out, name)), f"{manifest} written before {name}")
        for name in self.tables:
            path = os.path.join(out, name)
            if os.path.exists(path):
                check(without_timings(path) == without_timings(os.path.join(self.reference, name)),
                      f"{path}: a table under its final name but not the whole table")

    def check_complete(self, out):
        """A finished directory: the reference's results, each point once, no partial file left."""
        for name, text in self.expected.items():
            path = os.path.join(out, name)
            check(os.path.exists(path), f"{path}: missing after the run finished")
            check(without_timings(path) == text, f"{path}: differs from the uninterrupted run (timings aside)")
        points = [row["point"] for row in self.rows(os.path.join(out, "points.csv"))]
        check(points == [str(i) for i in range(self.points)],
              f"{out}/points.csv: the point column is not 0..{self.points - 1} once each")
        check(os.path.exists(os.path.join(out, "manifest.json")), f"{out}: no manifest.json")
        for name in self.tables:
            check(os.path.exists(os.path.join(out, name)), f"{out}/{name}: missing")
        self.check_final_files(out)
        leftovers = [name for name in os.listdir(out) if name.endswith(".partial")]
        check(not leftovers, f"{out}: partial files left after a finished run: {leftovers}")


def partial_prefix(path):
    """The point indices of a partial points.csv, checking that it holds complete rows only."""
    with open(path, "rb") as f:
        data = f.read()
    check(data.endswith(b"\n"), f"{path}: ends with a torn row")
    with open(path, newline="") as f:
        return [int(row["point"]) for row in csv.DictReader(f)]


class Mounts:
    """tmpfs mounts made by a case, unmounted whatever happens."""

    def __init__(self):
        self.points = []

    def mount(self, where, options):
        os.makedirs(where, exist_ok=True)
        subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", where], check=True)
        self.points.append(where)

    @staticmethod
    def remount(where, options):
        subprocess.run(["mount", "-o", f"remount,{options}", where], check=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        for where in reversed(self.points):
            if subprocess.run(["umount", where]).returncode != 0:
                subprocess.run(["umount", "-l", where])
        return False


def need_root():
    if os.geteuid() != 0:
        print("skipped: needs root to mount file systems")
        sys.exit(SKIP)


def one_line_error(result, *texts):
    lines = result.stderr.strip().splitlines()
    check(len(lines) == 1, f"expected a one-line message, got: {result.stderr!r}")
    for text in texts:
        check(text in lines[0], f"the message does not name {text!r}: {lines[0]}")
    return lines[0]


# --- cases -----------------------------------------------------------------------------------

def kill_resume_identical(sweep, work):
    """SIGKILL at random moments, then --resume (killed again at random), until the run finishes."""
    seed = int(os.environ.get("STRINGBED_FAULT_SEED", "20181212"))
    kills_wanted = int(os.environ.get("STRINGBED_FAULT_KILLS", "30"))
    rng = random.Random(seed)
    print(f"seed {seed}, {kills_wanted} kills")
    span = sweep.seconds * 1.1
    kills = 0
    cycle = 0
    deadline = time.monotonic() + 150
    while kills < kills_wanted:
        check(time.monotonic() < deadline, f"only {kills} kills landed in 150 s")
        out = os.path.join(work, f"cycle-{cycle}")
        resume = ()
        attempts = 0
        while True:
            attempts += 1
            check(attempts < 50, f"{out}: not finished after 50 runs")
            process = sweep.start(out, *resume)
            # Every first run is killed, 60% of the resumes; a quarter of the kills fall near the
            # end of a run, in the renames, the manifest and the tables.
            delay = rng.uniform(0, span) if rng.random() < 0.75 else rng.uniform(0.8, 1.05) * sweep.seconds
            kill_this = kills < kills_wanted and (attempts == 1 or rng.random() < 0.6)
            if kill_this:
                time.sleep(delay)
            if kill_this and process.poll() is None:
                process.kill()
                process.communicate()
                kills += 1
                print(f"cycle {cycle} run {attempts}: SIGKILL after {delay * 1000:.0f} ms")
                sweep.check_final_files(out)
            else:
                _, stderr = process.communicate(timeout=300)
                check(process.returncode == 0,
                      f"{out}: run {attempts} exited {process.returncode}: {stderr}")
                print(f"cycle {cycle} run {attempts}: finished")
                break
            resume = ("--resume",) if os.path.isdir(out) else ()
        sweep.check_complete(out)
        shutil.rmtree(out)
        cycle += 1
    print(f"{kills} kills in {cycle} cycles: every finished run identical to the uninterrupted one")


def interrupt_sigint_keeps_rows(sweep, work):
    """SIGINT (and SIGTERM) mid-run: exit 130 naming --resume, complete rows only, resume identical."""
    for number, name in ((signal.SIGINT, "SIGINT"), (signal.SIGTERM, "SIGTERM")):
        out = os.path.join(work, name)
        partial = os.path.join(out, ".points.csv.partial")
        process = sweep.start(out)
        deadline = time.monotonic() + 60
        while not (os.path.exists(partial) and os.path.getsize(partial) > 0 and
                   len(open(partial).read().splitlines()) > 30):
            check(time.monotonic() < deadline and process.poll() is None, "no rows written in 60 s")
            time.sleep(0.01)
        process.send_signal(number)
        _, stderr = process.communicate(timeout=120)
        check(process.returncode == 130, f"{name}: exited {process.returncode}, expected 130: {stderr}")
        check("--resume" in stderr, f"{name}: the message does not name --resume: {stderr}")
        for final in FINAL_NAMES + ("manifest.json",):
            check(not os.path.exists(os.path.join(out, final)), f"{name}: {final} written by an interrupted run")
        kept = partial_prefix(partial)
        check(kept == list(range(len(kept))), f"{name}: the partial rows are not the prefix 0..k-1")
        check(0 < len(kept) < sweep.points, f"{name}: {len(kept)} rows kept of {sweep.points}")
        print(f"{name}: exit 130 after {len(kept)} complete rows")
        # The command the message suggests is the one that finishes the run.
        hint = [line for line in stderr.splitlines() if "--resume" in line][-1]
        command = shlex.split(hint[hint.index(sweep.binary):] if sweep.binary in hint else hint.split(": ", 2)[-1])
        check(command[0] == sweep.binary and "--resume" in command, f"{name}: not a resume command: {hint}")
        result = subprocess.run(command, capture_output=True, text=True, timeout=300)
        check(result.returncode == 0, f"{name}: '{hint}' exited {result.returncode}: {result.stderr}")
        check(f"({len(kept)} kept from the interrupted run)" in result.stdout,
              f"{name}: the resume did not keep the {len(kept)} rows: {result.stdout}")
        sweep.check_complete(out)

    # A second signal ends the process at once; what it leaves is still resumable.
    out = os.path.join(work, "twice")
    partial = os.path.join(out, ".points.csv.partial")
    process = sweep.start(out)
    deadline = time.monotonic() + 60
    while not (os.path.exists(partial) and os.path.getsize(partial) > 1000):
        check(time.monotonic() < deadline and process.poll() is None, "no rows written in 60 s")
        time.sleep(0.01)
    process.send_signal(signal.SIGINT)
    process.send_signal(signal.SIGINT)
    process.communicate(timeout=120)
    check(process.returncode in (130, -signal.SIGINT),
          f"twice: exited {process.returncode}, expected 130 or death by SIGINT")
    sweep.check_final_files(out)
    result = sweep.run(out, "--resume")
    check(result.returncode == 0, f"twice: resume exited {result.returncode}: {result.stderr}")
    sweep.check_complete(out)
    print(f"two SIGINTs: exit {process.returncode}, resumed identically")


def output_unwritable(sweep, work):
    """Read-only file systems and a directory its user cannot write: exit 3, one line, nothing torn."""
    need_root()
    with Mounts() as mounts:
        # A read-only file system: the output directory cannot be created.
        ro = os.path.join(work, "ro")
        mounts.mount(ro, "ro,size=1m")
        out = os.path.join(ro, "out")
        result = sweep.run(out)
        check(result.returncode == 3, f"read-only: exited {result.returncode}, expected 3: {result.stderr}")
        print("read-only file system:", one_line_error(result, out, "Read-only file system"))
        check(not os.listdir(ro), f"{ro}: a failed run left {os.listdir(ro)}")

        # An existing directory its user may not write (root ignores permissions: run as nobody).
        locked = os.path.join(work, "locked")
        os.makedirs(locked)
        os.chmod(work, 0o755)
        os.chmod(locked, 0o555)
        result = sweep.run(os.path.join(locked, "out"), user=65534)
        check(result.returncode == 3, f"no permission: exited {result.returncode}, expected 3: {result.stderr}")
        print("no write permission:", one_line_error(result, "locked/out", "Permission denied"))
        check(not os.listdir(locked), f"{locked}: a failed run left {os.listdir(locked)}")

        # An interrupted run whose file system has become read-only: --resume fails and changes nothing.
        rw = os.path.join(work, "rw")
        mounts.mount(rw, "size=64m")
        out = os.path.join(rw, "out")
        process = sweep.start(out)
        partial = os.path.join(out, ".points.csv.partial")
        deadline = time.monotonic() + 60
        while not (os.path.exists(partial) and os.path.getsize(partial) > 1000):
            check(time.monotonic() < deadline and process.poll() is None, "no rows written in 60 s")
            time.sleep(0.01)
        process.send_signal(signal.SIGINT)
        process.communicate(timeout=120)
        check(process.returncode == 130, f"interrupted run exited {process.returncode}")
        before = {name: digest(os.path.join(out, name)) for name in sorted(os.listdir(out))}
        mounts.remount(rw, "ro")
        result = sweep.run(out, "--resume")
        check(result.returncode == 3, f"read-only resume: exited {result.returncode}, expected 3: {result.stderr}")
        print("read-only on resume:", one_line_error(result, out, "Read-only file system"))
        after = {name: digest(os.path.join(out, name)) for name in sorted(os.listdir(out))}
        check(before == after, f"a failed resume changed the directory: {before} -> {after}")
        mounts.remount(rw, "rw")
        result = sweep.run(out, "--resume")
        check(result.returncode == 0, f"resume once writable: exited {result.returncode}: {result.stderr}")
        sweep.check_complete(out)


def output_full_disk(sweep, work):
    """A file system too small for the results, at many sizes: exit 3, no torn final file, resume."""
    need_root()
    page = 4096
    files = [os.path.getsize(os.path.join(sweep.reference, name)) for name in os.listdir(sweep.reference)]
    pages = sum((size + page - 1) // page for size in files)  # tmpfs gives each file whole pages
    # Sizes that fill up early, in the middle, and in the last pages: the last of points.csv,
    # manifest.json (synced before the renames) and the tables.
    sizes = sorted({1, 2, 3, pages // 8, pages // 4, pages // 2, (3 * pages) // 4,
                    pages - 5, pages - 4, pages - 3, pages - 2, pages - 1})
    sizes = [s for s in sizes if 0 < s < pages]
    print(f"results: {sum(files)} bytes in {len(files)} files ({pages} pages); tmpfs sizes in pages: {sizes}")
    failures = 0
    with Mounts() as mounts:
        for n, size in enumerate(sizes):
            where = os.path.join(work, f"disk-{n}")
            mounts.mount(where, f"size={size * page}")
            out = os.path.join(where, "out")
            result = sweep.run(out)
            if result.returncode == 0:  # tmpfs may fit them after all: still a complete run
                print(f"{size} pages: fits")
                sweep.check_complete(out)
                continue
            failures += 1
            check(result.returncode == 3, f"{size} pages: exited {result.returncode}, expected 3: {result.stderr}")
            line = one_line_error(result, "No space left on device")
            check(out in line, f"{size} pages: the message does not name a file in {out}: {line}")
            print(f"{size} pages: {line}")
            if os.path.isdir(out):
                sweep.check_final_files(out)
                # Every file is synced before any is renamed: without a manifest, no result file
                # is under its final name (a full disk cannot stop a rename).
                names = set(os.listdir(out))
                if "manifest.json" not in names:
                    early = sorted(names & {"points.csv", "field.csv", "curve.csv"})
                    check(not early, f"{size} pages: {early} under final names without manifest.json")
            mounts.remount(where, f"size={(pages + 64) * page}")
            resume = sweep.run(out, "--resume")
            check(resume.returncode == 0, f"{size} pages: resume exited {resume.returncode}: {resume.stderr}")
            sweep.check_complete(out)
    check(failures >= len(sizes) // 2, f"only {failures} of {len(sizes)} sizes ran out of space")


def output_full_disk_aside(sweep, work):
    """bed and converge on a full disk: exit 3, an earlier file unchanged, no partial file left."""
    need_root()
    page = 4096
    scene = {"bed": {"shape": "rectangle", "mains": 400, "crosses": 400,
                     "main_spacing_mm": 1.0, "cross_spacing_mm": 1.0},
             "load": {"at": {"main": 4, "cross": 4}, "angle_deg": 30.0}, "friction": {"mu": 0.2}}
    big = os.path.join(work, "big.json")
    with open(big, "w") as f:
        json.dump({"name": "big", "scene": scene}, f)
    small = os.path.join(work, "small.json")
    scene["bed"].update(mains=8, crosses=8, main_spacing_mm=12.0, cross_spacing_mm=12.0)
    with open(small, "w") as f:
        json.dump({"name": "small", "scene": scene}, f)
    with Mounts() as mounts:
        # bed: 400 mains and 400 crosses are about 15 KiB of CSV, on 2 pages of which an
        # earlier bed.csv holds one.
        where = os.path.join(work, "bed-disk")
        mounts.mount(where, f"size={2 * page}")
        target = os.path.join(where, "bed.csv")
        with open(target, "w") as f:
            f.write("earlier\n")
        result = subprocess.run([sweep.binary, "bed", big, "--out", target], capture_output=True, text=True)
        check(result.returncode == 3, f"bed: exited {result.returncode}, expected 3: {result.stderr}")
        one_line_error(result, "No space left on device")
        with open(target) as f:
            check(f.read() == "earlier\n", "bed: the earlier bed.csv was changed")
        check(sorted(os.listdir(where)) == ["bed.csv"], f"bed: left {sorted(os.listdir(where))}")
        # converge: its table (under 2 KiB) fits on one page, its plot (4 KiB) not beside it.
        where = os.path.join(work, "converge-disk")
        mounts.mount(where, f"size={page}")
        out = os.path.join(where, "study")
        result = subprocess.run([sweep.binary, "converge", small, "--out", out], capture_output=True, text=True)
        check(result.returncode == 3, f"converge: exited {result.returncode}, expected 3: {result.stderr}")
        one_line_error(result, "No space left on device")
        left = sorted(os.listdir(out)) if os.path.isdir(out) else []
        check(left == [], f"converge: left {left} (neither file, nor a partial one, should be there)")


CASES = {
    "kill.resume_identical": kill_resume_identical,
    "interrupt.sigint_keeps_rows": interrupt_sigint_keeps_rows,
    "output.unwritable": output_unwritable,
    "output.full_disk": output_full_disk,
    "output.full_disk_aside": output_full_disk_aside,
}


def main():
    case, binary, config = sys.argv[1], os.path.realpath(sys.argv[2]), os.path.realpath(sys.argv[3])
    check(case in CASES, f"unknown case {case}")
    work = tempfile.mkdtemp(prefix="stringbed-faults.")
    try:
        sweep = Sweep(binary, config, work)
        CASES[case](sweep, work)
    except Failure as failure:
        print(f"FAIL [{case}]: {failure}", file=sys.stderr)
        return 1
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print(f"ok [{case}]")
    return 0


if __name__ == "__main__":
    sys.exit(main())

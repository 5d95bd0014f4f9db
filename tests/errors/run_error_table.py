#!/usr/bin/env python3
"""Runs every row of the bad-input table in docs/errors.md against the built tuner.

Each row runs in a fresh folder holding the fixture files its command names (the table
"Fixture files" in the same document, plus the generated ones below) and an earlier run's
outputs (tuner-report.json, tuner-trajectory.csv, tuner-summary.json). A row passes when tuner
ends with the row's exit status (not a signal), writes exactly one line on stderr, that line
contains the row's expected text, and the folder is byte for byte as it was before.

Rows whose bad input is a permission (an unreadable file, a read-only folder) mean nothing to root,
whom permission bits do not stop: run as root, the runner runs them as the user nobody (setpriv),
their folder given to that user. With --no-skips, or CI=true in the environment (as .ci/run sets
it), a row that cannot run fails the table instead of being skipped; only the rows of the other
build ("(MPI build)", "(build without MPI)") are left out, since the other CI build runs them.

Usage: run_error_table.py --tuner BUILD/bin/tuner --table docs/errors.md --build BUILD [--no-skips]
"""

import argparse
import concurrent.futures
import hashlib
import json
import os
import pwd
import re
import shlex
import shutil
import stat
import subprocess
import sys
import tempfile

# Outputs of an earlier run: a refused run must leave them as they are.
EARLIER_OUTPUTS = ("tuner-report.json", "tuner-trajectory.csv", "tuner-summary.json")
HUGE_CONFIG_BYTES = 50 * 1024 * 1024
# One byte above the limit of every reader of reports (engine/report_file.hpp).
HUGE_REPORT_BYTES = (1 << 30) + 1
ROW_TIMEOUT_S = 120
# The repository holding the table (its tools/plot runs the rows that start with tools/plot).
REPOSITORY = None


def cells(line):
    """The cells of a Markdown table row, with the code spans' backticks removed."""
    parts = [c.strip() for c in line.strip().strip("|").split("|")]
    return [p[1:-1] if len(p) >= 2 and p[0] == "`" and p[-1] == "`" else p for p in parts]


def tables(text):
    """Every Markdown table in text: a list of (header cells, rows of cells)."""
    found, current = [], None
    for line in text.splitlines():
        if line.startswith("|"):
            if current is None:
                current = (cells(line), [])
                found.append(current)
            elif not re.fullmatch(r"\|[\s:|-]+\|?", line.strip()):
                current[1].append(cells(line))
        else:
            current = None
    return found


def table_with(all_tables, first_header):
    for header, rows in all_tables:
        if header and header[0] == first_header:
            return header, rows
    sys.exit(f"no table whose first column is '{first_header}' in the errors document")


class Fixtures:
    """Makes the fixture files a command names, in the row's folder."""

    def __init__(self, listed, build, scratch):
        self.listed = listed  # name -> content, from the document
        self.build = build
        self.scratch = scratch
        self.huge = None
        self.huge_report_file = None

    def huge_config(self):
        # Written once, outside the row folders, and linked in: 50 MB of valid JSON (one long
        # string) that tuner must refuse by size without reading it whole.
        if self.huge is None:
            self.huge = os.path.join(self.scratch, "huge.json")
            with open(self.huge, "w") as f:
                f.write('{"iterations": 3, "note": "')
                f.write("x" * (HUGE_CONFIG_BYTES - 40))
                f.write('"}')
        return self.huge

    def huge_report(self):
        # A sparse file above the report limit, linked in like huge.json: refused by its size,
        # so neither tuner nor the folder snapshot reads its GiB.
        if self.huge_report_file is None:
            self.huge_report_file = os.path.join(self.scratch, "huge-report.json")
            with open(self.huge_report_file, "w") as f:
                f.write('{"command": "tune"}')
                f.truncate(HUGE_REPORT_BYTES)
        return self.huge_report_file

    def generated(self, name, path):
        if name == "huge.json":
            os.symlink(self.huge_config(), path)
        elif name == "huge-report.json":
            os.symlink(self.huge_report(), path)
        elif name == "nul.json":
            with open(path, "wb") as f:
                f.write(b'{"iterations": 3}\0{"iterations": "many"}')
        elif name == "unreadable.json":
            with open(path, "w") as f:
                f.write('{"iterations": 3}')
            os.chmod(path, 0)
        elif name == "readonly":
            os.mkdir(path)
            os.chmod(path, 0o555)
        elif name == "dir.json":
            os.mkdir(path)
        elif name == "fifo.json":
            os.mkfifo(path)
        elif name == "locked-report.json":
            with open(path, "w") as f:
                f.write("a report its owner made read-only\n")
            os.chmod(path, 0o444)
        elif name == "link.json":
            with open(os.path.join(os.path.dirname(path), "link-target.json"), "w") as f:
                f.write('{"iterations": 3}')
            os.symlink("link-target.json", path)
        elif name == "no-entry/tuner-core.so":
            # An ELF shared object that is no plugin: the engine's own library.
            shutil.copy(os.path.join(self.build, "lib", "libtuner-core.so"), path)
        elif name == "no-linearization/tuner-echo.so":
            # A controller that offers no linearization (ControllerFactory::linearization).
            shutil.copy(os.path.join(self.build, "tests", "core", "folder_a", "tuner-echo.so"),
                        path)
        elif name == "an-executable/tuner-exe.so":
            shutil.copy(sys.executable, path)
        elif name in TEST_FMUS:
            # Built from C by tests/fmu/CMakeLists.txt: the good and the broken FMUs.
            shutil.copy(os.path.join(self.build, "tests", "fmu", name), path)
        elif name == "checkpoint-format-1.json":
            # A journal line ends in a newline (one without is a torn line, ignored).
            with open(path, "w") as f:
                f.write('{"checkpoint_format": 1, "tool_version": "0", "api_version": 3, '
                        '"run": {}}\n')
        else:
            return False
        return True

    def make(self, command, folder):
        for name in sorted(set(self.listed) | GENERATED):
            if not re.search(r"(^|[\s=/])" + re.escape(name.split("/")[0]) + r"($|[\s/])",
                             command):
                continue
            path = os.path.join(folder, name)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            if name in self.listed:
                with open(path, "w") as f:
                    f.write(self.listed[name])
            else:
                self.generated(name, path)


TEST_FMUS = {"msd-me.fmu", "msd-cs.fmu", "msd-no-xml.fmu", "msd-no-binary.fmu", "msd-fmi3.fmu",
             "msd-refuses.fmu"}
GENERATED = TEST_FMUS | {"huge.json", "huge-report.json", "nul.json", "unreadable.json", "readonly", "dir.json", "fifo.json",
             "locked-report.json", "link.json", "no-entry/tuner-core.so",
             "an-executable/tuner-exe.so", "checkpoint-format-1.json",
             "no-linearization/tuner-echo.so"}


def snapshot(folder):
    """Every path under folder with its type and content digest."""
    state = {}
    for root, dirs, files in os.walk(folder):
        for d in dirs:
            state[os.path.relpath(os.path.join(root, d), folder)] = "dir"
        for f in files:
            p = os.path.join(root, f)
            rel = os.path.relpath(p, folder)
            if os.path.islink(p):
                state[rel] = "link:" + os.readlink(p)
            elif stat.S_ISFIFO(os.lstat(p).st_mode):
                state[rel] = "fifo"  # not opened: that would wait for a writer
            elif stat.S_ISCHR(os.lstat(p).st_mode):
                state[rel] = "device:%d" % os.lstat(p).st_rdev
            elif not os.access(p, os.R_OK):
                state[rel] = "unreadable:%d" % os.stat(p).st_size
            else:
                with open(p, "rb") as fh:
                    state[rel] = hashlib.sha256(fh.read()).hexdigest()
    return state


WRITTEN = re.compile(r"(?<![\w/.-])(written-[\w.-]+)")
ASSIGNMENT = re.compile(r"[A-Z_][A-Z0-9_]*=.*")
INTERRUPT_STATUSES = (130, 143)


def written_problems(folder, command):
    """What is wrong with the files a row is meant to write (names starting with written-)."""
    problems = []
    for name in sorted(set(WRITTEN.findall(command))):
        path = os.path.join(folder, name)
        if not os.path.isfile(path) or os.path.getsize(path) == 0:
            problems.append(f"{name} was not written")
            continue
        if not name.endswith(".json"):
            continue
        with open(path) as f:
            doc = json.load(f)
        status = doc.get("status", doc.get("episode", {}).get("status"))
        if status != "failed":
            problems.append(f"{name} says status {status!r}, expected 'failed'")
    return problems


def ended_by_signal(returncode):
    return returncode < 0 or (returncode >= 128 and returncode not in INTERRUPT_STATUSES)


# Whether the tuner under test was built with the MPI evaluator (--mpi-built): a row whose bad
# input says "(MPI build)" or "(build without MPI)" holds only for that build.
MPI_BUILT = True


# Whether a row that cannot run fails the table (--no-skips, or CI=true) instead of being skipped.
NO_SKIPS = False


def other_build(what):
    """Why the row is for the other build (the other CI job runs it), or None."""
    if "(MPI build)" in what and not MPI_BUILT:
        return "this tuner was built without MPI"
    if "(build without MPI)" in what and MPI_BUILT:
        return "this tuner was built with MPI"
    return None


def needs_permission_bits(command):
    return "unreadable.json" in command or "readonly" in command


def unprivileged_prefix():
    """The command prefix that runs a row as the user nobody, for root (whom permission bits do
    not stop), with that user's ids; None if this machine cannot."""
    setpriv = shutil.which("setpriv")
    try:
        nobody = pwd.getpwnam("nobody")
    except KeyError:
        return None
    if setpriv is None:
        return None
    ids = (nobody.pw_uid, nobody.pw_gid)
    return [setpriv, f"--reuid={ids[0]}", f"--regid={ids[1]}", "--clear-groups", "--"], ids


def give_to(folder, ids):
    """Makes folder and everything in it belong to the user and group ids (modes unchanged)."""
    os.chown(folder, *ids)
    for root, dirs, files in os.walk(folder):
        for name in dirs + files:
            os.chown(os.path.join(root, name), *ids, follow_symlinks=False)


def device_path(folder):
    """What {device} stands for: a device node of the row's own (a copy of /dev/null's), so that
    a tuner that wrongly renamed a file over it would not replace the machine's /dev/null, as root
    could. Without root no node can be made, and /dev/null is safe: its folder is not writable."""
    if os.geteuid() != 0:
        return "/dev/null"
    path = os.path.join(folder, "device")
    try:
        os.mknod(path, 0o666 | stat.S_IFCHR, os.makedev(1, 3))
    except OSError:
        return None
    return "device"


def cannot_run(number, reason):
    """A row that cannot run here: skipped, or failed under --no-skips."""
    if NO_SKIPS:
        return number, False, f"cannot run ({reason}), and skipped rows fail under --no-skips"
    return number, None, f"skipped: {reason}"


def run_row(row, tuner, build, fixtures, scratch):
    number, what, command, expected_exit, expected_text = row
    command = command.replace("{build}", build)
    expected_text = expected_text.replace("{build}", build)
    reason = other_build(what)
    if reason:
        return number, "other build", f"for the other build: {reason}"
    unprivileged = None
    if os.geteuid() == 0 and needs_permission_bits(command):
        unprivileged = unprivileged_prefix()
        if unprivileged is None:
            return cannot_run(number, "running as root, where permission bits do not stop "
                                      "reading or writing, and no setpriv or user nobody here")
    folder = tempfile.mkdtemp(prefix=f"row{number}-", dir=scratch)
    if "{device}" in command:
        device = device_path(folder)
        if device is None:
            return cannot_run(number, "no device node can be made here")
        command = command.replace("{device}", device)
        expected_text = expected_text.replace("{device}", device)
    for name in EARLIER_OUTPUTS:
        with open(os.path.join(folder, name), "w") as f:
            f.write("an earlier run's output\n")
    fixtures.make(command, folder)
    prefix = []
    if unprivileged:
        prefix, ids = unprivileged
        give_to(folder, ids)
    before = snapshot(folder)
    args = shlex.split(command)
    env = {k: v for k, v in os.environ.items()
           if k not in ("TUNER_PLUGIN_PATH", "TUNER_TEST_FAULT")}
    while args and ASSIGNMENT.fullmatch(args[0]):
        name, value = args.pop(0).split("=", 1)
        env[name] = value
    if not args or args[0] not in ("tuner", "tools/plot"):
        return number, False, f"the command must start with 'tuner' or 'tools/plot': {command}"
    # tools/plot is the repository's script (the table lies in the repository's docs/).
    program = tuner if args[0] == "tuner" else os.path.join(REPOSITORY, "tools", "plot")
    try:
        p = subprocess.run(prefix + [program] + args[1:], cwd=folder, env=env, stdin=subprocess.DEVNULL,
                           capture_output=True, timeout=ROW_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        return number, False, f"no answer within {ROW_TIMEOUT_S} s: {command}"
    err = p.stderr.decode(errors="replace")
    problems = []
    if ended_by_signal(p.returncode):
        signal_number = -p.returncode if p.returncode < 0 else p.returncode - 128
        problems.append(f"ended by signal {signal_number} (return code {p.returncode})")
    elif p.returncode != int(expected_exit):
        problems.append(f"exit status {p.returncode}, expected {expected_exit}")
    if err.count("\n") != 1 or not err.endswith("\n"):
        problems.append(f"{err.count(chr(10))} lines on stderr, expected exactly one")
    if expected_text not in err:
        problems.append(f"stderr does not contain '{expected_text}'")
    problems += written_problems(folder, command)
    after = snapshot(folder)
    written = set(WRITTEN.findall(command))
    if {k: v for k, v in after.items() if k not in written} != before:
        changed = sorted(k for k in set(before) | set(after)
                         if before.get(k) != after.get(k) and k not in written)
        problems.append(f"files created, changed or removed: {', '.join(changed)}")
    shutil.rmtree(folder, ignore_errors=True)
    if problems:
        return number, False, f"{command}\n    " + "\n    ".join(problems) + f"\n    stderr: {err!r}"
    return number, True, ""


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tuner", required=True)
    ap.add_argument("--table", required=True)
    ap.add_argument("--build", required=True)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--mpi-built", choices=["ON", "OFF"], default="ON")
    ap.add_argument("--no-skips", action="store_true",
                    help="a row that cannot run fails (the default when CI=true)")
    a = ap.parse_args()
    global MPI_BUILT, NO_SKIPS
    MPI_BUILT = a.mpi_built == "ON"
    NO_SKIPS = a.no_skips or os.environ.get("CI") == "true"
    tuner, build = os.path.abspath(a.tuner), os.path.abspath(a.build)
    global REPOSITORY
    REPOSITORY = os.path.dirname(os.path.dirname(os.path.abspath(a.table)))
    with open(a.table) as f:
        all_tables = tables(f.read())
    header, rows = table_with(all_tables, "#")
    if header != ["#", "Bad input", "Command", "Exit", "stderr contains"]:
        sys.exit(f"unexpected columns in the bad-input table: {header}")
    _, fixture_rows = table_with(all_tables, "File")
    listed = {r[0]: r[1] for r in fixture_rows if not r[1].startswith("*")}

    numbers = [r[0] for r in rows]
    if len(set(numbers)) != len(numbers):
        sys.exit("row numbers repeat in the bad-input table")
    commands = [r[2] for r in rows]
    if len(set(commands)) != len(commands):
        sys.exit("a command repeats in the bad-input table")

    scratch = tempfile.mkdtemp(prefix="tuner-error-table-")
    os.chmod(scratch, 0o711)  # the rows run as nobody reach their own folders in it
    fixtures = Fixtures(listed, build, scratch)
    fixtures.huge_config()  # before the workers start, so they do not race to write them
    fixtures.huge_report()
    failed = skipped = elsewhere = 0
    try:
        with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
            results = list(pool.map(lambda r: run_row(r, tuner, build, fixtures, scratch), rows))
        for number, ok, message in results:
            if ok == "other build":
                elsewhere += 1
            elif ok is None:
                skipped += 1
                print(f"row {number}: {message}")
            elif not ok:
                failed += 1
                print(f"row {number}: FAILED {message}")
    finally:
        for root, dirs, _ in os.walk(scratch):
            for d in dirs:
                os.chmod(os.path.join(root, d), 0o755)
        shutil.rmtree(scratch, ignore_errors=True)
    print(f"{len(rows)} bad inputs: {len(rows) - failed - skipped - elsewhere} refused as "
          f"documented, {failed} failed, {skipped} skipped, {elsewhere} for the other build")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

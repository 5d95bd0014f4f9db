#!/usr/bin/env python3
"""Fails if a file of the repository refers to the design notes the project grew from or to a
path outside the repository: the docs are the specification and must stand alone.

Usage: check_standalone.py REPOSITORY_ROOT
"""
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import check_report  # noqa: E402

# Spelled in two parts so that this file does not match itself.
FORBIDDEN = [
    ("the external design notes", re.compile(re.escape("DESIGN" + ".md"))),
    ("a path in the machine's work folders", re.compile(r"(?<![\w.])/" + "work" + "/")),
]


def tracked_files(root):
    try:
        out = subprocess.run(["git", "-C", root, "ls-files", "-z"], check=True,
                             capture_output=True).stdout
        return [f for f in out.decode().split("\0") if f]
    except (OSError, subprocess.CalledProcessError):  # a source tree without git
        found = []
        for top, dirs, files in os.walk(root):
            dirs[:] = [d for d in dirs if not d.startswith((".", "build"))]
            found += [os.path.relpath(os.path.join(top, f), root) for f in files]
        return found


def main():
    root = sys.argv[1]
    problems = []
    for rel in tracked_files(root):
        try:
            with open(os.path.join(root, rel), encoding="utf-8") as f:
                lines = f.read().splitlines()
        except (UnicodeDecodeError, OSError):
            continue  # binary files (figures) hold no references
        for number, line in enumerate(lines, 1):
            for what, pattern in FORBIDDEN:
                if pattern.search(line):
                    problems.append(f"{rel}:{number}: refers to {what}: {line.strip()}")
    return check_report.finish(problems, "references outside the repository")


if __name__ == "__main__":
    sys.exit(main())

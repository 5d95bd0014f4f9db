#!/usr/bin/env python3
"""Fails when README.md or a docs/*.md page names a function the source no longer has (a
`name()` in a code span, such as a renamed plugin entry point), cites a source file of the
repository that is not there (core/src/x.cpp after a move; `*` as a glob), or when a blank line
cuts a Markdown table in two (the second part then renders as text).

Usage: check_doc_names.py REPOSITORY_ROOT
"""
import glob
import os
import re
import sys

CALL = re.compile(r"`([A-Za-z_][A-Za-z_0-9:]*)\(\)`")
SOURCE_FOLDERS = ("core", "swarm", "control", "fmu", "plugins", "examples", "tools", "python", "mpi",
                  "optimizers")
SOURCE_ENDINGS = (".hpp", ".cpp", ".h", ".py", ".cmake", ".txt")
# A path into a source folder, ending in a file name with one of these endings (a folder, a
# build-tree file or a brace list such as cmaes.{hpp,cpp} is not checked).
PATH = re.compile(r"(?<![\w./-])((?:%s|tests|bench|cmake|docs)/[A-Za-z0-9_./*-]*[A-Za-z0-9_*])"
                  % "|".join(SOURCE_FOLDERS))
PATH_ENDINGS = SOURCE_ENDINGS + (".sh", ".md", ".json", ".in")


def source_words(root):
    words = set()
    for folder in SOURCE_FOLDERS:
        for top, dirs, files in os.walk(os.path.join(root, folder)):
            for name in files:
                path = os.path.join(top, name)
                if name.endswith(SOURCE_ENDINGS) or "." not in name:
                    try:
                        with open(path, encoding="utf-8", errors="replace") as f:
                            words.update(re.findall(r"[A-Za-z_][A-Za-z_0-9]*", f.read()))
                    except OSError:
                        continue
    return words


def split_tables(text):
    """Line numbers of blank lines with a table row just above and a row that is no new
    table's header just below (a header is followed by its |---| line)."""
    lines = text.splitlines() + [""]
    separator = re.compile(r"\|[\s:|-]+\|?")
    return [i + 1 for i in range(1, len(lines) - 2)
            if not lines[i].strip() and lines[i - 1].startswith("|")
            and lines[i + 1].startswith("|") and not separator.fullmatch(lines[i + 2].strip())]


def main(root):
    words = source_words(root)
    pages = [os.path.join(root, "README.md")] + sorted(
        os.path.join(root, "docs", n) for n in os.listdir(os.path.join(root, "docs"))
        if n.endswith(".md"))
    problems, names, paths = [], 0, 0
    for page in pages:
        with open(page, encoding="utf-8") as f:
            text = f.read()
        where = os.path.relpath(page, root)
        for number, line in enumerate(text.splitlines(), 1):
            for name in CALL.findall(line):
                names += 1
                if name.split("::")[-1] not in words:
                    problems.append(f"{where}:{number}: `{name}()` is in no source file")
            for path in (p for p in PATH.findall(line) if p.endswith(PATH_ENDINGS)):
                paths += 1
                if not glob.glob(os.path.join(root, path)):
                    problems.append(f"{where}:{number}: {path} is not in the repository")
        problems += [f"{where}:{n}: a blank line cuts a table in two" for n in split_tables(text)]
    for p in problems:
        print(p)
    print(f"{names} function names and {paths} paths in {len(pages)} pages checked: "
          f"{len(problems)} problems")
    return 1 if problems or names == 0 or paths == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))

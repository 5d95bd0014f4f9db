#!/usr/bin/env python3
"""Runs the `>>>` examples of docs/python.md (and of the other pages given) as doctests against the build tree's module: each
fenced block holding `>>>` lines is one doctest (a shell line such as `$ PYTHONPATH=... python3`
is left out), so the page shows what the module prints.

Usage: doc_examples.py PAGE...   (with the module on PYTHONPATH)
"""
import doctest
import re
import sys


def blocks(text):
    """(line number, the block's text without its fences and shell lines) per example block."""
    found = []
    for match in re.finditer(r"^```[^\n]*\n(.*?)^```", text, re.S | re.M):
        body = match.group(1)
        if ">>>" not in body:
            continue
        kept = "\n".join(l for l in body.splitlines() if not l.startswith("$ "))
        found.append((text[:match.start()].count("\n") + 1, kept + "\n"))
    return found


def main(paths):
    parser, failed, tried = doctest.DocTestParser(), 0, 0
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    for path in paths:
        with open(path, encoding="utf-8") as f:
            text = f.read()
        for line, body in blocks(text):
            test = parser.get_doctest(body, {}, f"{path}:{line}", path, line)
            result = runner.run(test)
            failed += result.failed
            tried += result.attempted
    print(f"{tried} examples of {', '.join(paths)} run, {failed} failed")
    return 1 if failed or tried == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

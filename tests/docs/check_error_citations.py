#!/usr/bin/env python3
"""Fails when a document cites a row of the bad-input table (docs/errors.md) that does not exist
or is about something else: rows keep their numbers, but a citation written before rows were
renumbered would otherwise go on naming the wrong ones.

The rule (docs/errors.md, "Citing a row"): a citation is `row N`, `rows N-M`, `rows N to M`
(also lists such as `rows 187-190, 195-198`), a row range in an anchor (`#plugin-faults-rows-183-263`)
or a range in the first column of a table whose header is "Rows", in README.md or docs/*.md,
within a paragraph that names the error table (errors.md, "error table", "bad-input table";
errors.md itself always does). The citing sentence must share a subject word with every row it
cites: a word of at least four letters (not a common one) that occurs in the first cited row
and in at least half of them, in a row's text (what it is, the command and the
expected message). A row that moved or was renumbered is then
caught, since the rows now under its old number are about something else.

Usage: check_error_citations.py REPOSITORY_ROOT
"""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "errors"))
from run_error_table import table_with, tables  # noqa: E402

NAMES_THE_TABLE = re.compile(r"errors\.md|error table|bad-input table|error-table", re.I)
CITATION = re.compile(
    r"\brows?[ -](\d+(?:(?:-| to )\d+)?(?:(?:, | and |, and )\d+(?:(?:-| to )\d+)?)*)", re.I)
RANGE = re.compile(r"(\d+)(?:(?:-| to )(\d+))?")
WORD = re.compile(r"[A-Za-z_][A-Za-z_.]{3,}")
# Words too common in the table to say what a row is about.
COMMON = set("""tuner with that this from does none must than into each when what only their
there which under every them they have over also given below above rows value values name
names option options text line lines error errors table build tests test after before then
refused refuses exit while where more less like""".split())


def row_texts(errors_md):
    header, rows = table_with(tables(errors_md), "#")
    return {int(r[0]): " ".join(r[1:]).lower() for r in rows if r and r[0].isdigit()}


def cited_numbers(text):
    numbers = []
    for low, high in RANGE.findall(text):
        low = int(low)
        high = int(high) if high else low
        numbers.extend(range(low, high + 1) if high >= low else [low, high])
    return numbers


def paragraphs(text):
    """(first line number, paragraph text) outside code blocks; a table line is a paragraph of
    its own."""
    out, current, start, fenced = [], [], 0, False
    for number, line in enumerate(text.splitlines(), 1):
        if line.lstrip().startswith("```"):
            fenced = not fenced
            if current:
                out.append((start, "\n".join(current)))
            current = []
            continue
        if fenced:
            continue
        if not line.strip() or line.startswith("|") or line.startswith("#"):
            if current:
                out.append((start, "\n".join(current)))
            current = []
            if line.startswith(("|", "#")):
                out.append((number, line))
            continue
        if not current:
            start = number
        current.append(line)
    if current:
        out.append((start, "\n".join(current)))
    return out


def sentence_around(paragraph, position):
    """The sentence holding `position`, with the parenthesis or table row it sits in."""
    starts = [m.end() for m in re.finditer(r"\.\s", paragraph[:position])]
    end = re.search(r"\.\s|$", paragraph[position:])
    return paragraph[(starts[-1] if starts else 0):position + end.start()]


def citations(path, text, in_errors_md):
    """[(line, cited text, sentence, [row numbers])] of one document."""
    found = []
    for line, paragraph in paragraphs(text):
        if in_errors_md and re.match(r"\|\s*\d+\s*\|", paragraph):
            continue  # a row of the bad-input table itself
        if not in_errors_md and not NAMES_THE_TABLE.search(paragraph):
            continue
        if paragraph.startswith("|") and in_errors_md:
            first = paragraph.strip("|").split("|")[0].strip()
            if re.fullmatch(r"\d[\d, -]*", first):
                found.append((line, first, paragraph, cited_numbers(first)))
                continue
        for match in CITATION.finditer(paragraph):
            found.append((line, match.group(0), sentence_around(paragraph, match.start()),
                          cited_numbers(match.group(1))))
        for match in re.finditer(r"#[\w-]*rows-(\d+)-(\d+)", paragraph):
            found.append((line, match.group(0), sentence_around(paragraph, match.start()),
                          cited_numbers(f"{match.group(1)}-{match.group(2)}")))
    return found


def about(word, texts):
    """Whether the cited rows are about `word`: the first row of the citation and at least half
    of all of them hold it (a range may end in a few rows of a neighbouring kind)."""
    stem = word[:-1] if word.endswith("s") and len(word) > 4 else word  # "states": "state"
    holding = [stem in t for t in texts]
    return holding[0] and 2 * sum(holding) >= len(holding)


def problems_of(citation, rows):
    line, cited, sentence, numbers = citation
    missing = [n for n in numbers if n not in rows]
    if missing:
        return [f"line {line}: '{cited}' cites row {missing[0]}, which the table does not have"]
    words = {w.lower().strip(".") for w in WORD.findall(sentence.replace(cited, " "))}
    words = {w for w in words if w not in COMMON and len(w) >= 4}
    shared = [w for w in sorted(words) if about(w, [rows[n] for n in numbers])]
    if shared:
        return []
    return [f"line {line}: '{cited}': no word of the citing text is in the first and half of the cited rows (row "
            f"{numbers[0]}: '{rows[numbers[0]][:70]}'); has a row moved? Text: "
            f"'{' '.join(sentence.split())[:160]}'"]


def documents(root):
    docs = os.path.join(root, "docs")
    names = sorted(n for n in os.listdir(docs) if n.endswith(".md"))
    return [os.path.join(root, "README.md")] + [os.path.join(docs, n) for n in names]


def main(root):
    with open(os.path.join(root, "docs", "errors.md"), encoding="utf-8") as f:
        rows = row_texts(f.read())
    problems, count = [], 0
    for path in documents(root):
        with open(path, encoding="utf-8") as f:
            text = f.read()
        for citation in citations(path, text, path.endswith(os.path.join("docs", "errors.md"))):
            count += 1
            problems += [f"{os.path.relpath(path, root)}: {p}" for p in problems_of(citation, rows)]
    for p in problems:
        print(p)
    print(f"{count} citations of error rows checked against {len(rows)} rows: "
          f"{len(problems)} problems")
    return 1 if problems or count == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))

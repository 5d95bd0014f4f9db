#!/usr/bin/env python3
"""Fails when docs/design.md's architecture section ("### Architecture") no longer matches the
CMake files: a library, module, command or plugin target of the engine that the section does not
name, or a link between two of the project's targets that its entry does not show.

The targets are read from every CMakeLists.txt outside tests/, bench/, examples/ and build*/
(add_library, tuner_library, pybind11_add_module, add_executable, tuner_add_plugin), the links
from their target_link_libraries (aliases such as tuner::core resolved, third-party libraries
ignored). In the section's diagram an entry is a line indented by three spaces whose first word
is the target, with the more deeply indented lines under it; a plugin (or a target of plugins/
or optimizers/) need only be named, on a line that also names each project target it links
besides tuner_core, which every plugin links.

Usage: check_architecture.py REPOSITORY_ROOT
"""
import os
import re
import sys

SKIPPED = ("tests", "bench", "examples")
PLUGIN_FOLDERS = ("plugins", "optimizers")
DEFINE = re.compile(r"^\s*(add_library|tuner_library|pybind11_add_module|add_executable|"
                    r"tuner_add_plugin)\(\s*(?:NAME\s+)?([A-Za-z0-9_.:-]+)([^)]*)", re.M)
LINKS = re.compile(r"target_link_libraries\(\s*([A-Za-z0-9_.-]+)([^)]*)\)", re.S)


def cmake_files(root):
    for top, dirs, files in os.walk(root, followlinks=True):
        rel = os.path.relpath(top, root)
        first = rel.split(os.sep)[0]
        if rel != "." and (first in SKIPPED or first.startswith(("build", "."))):  # .git, builds
            dirs[:] = []
            continue
        if "CMakeLists.txt" in files:
            yield rel, os.path.join(top, "CMakeLists.txt")


def read_targets(root):
    """(targets, aliases, links): name -> folder, alias -> name, name -> set of linked words."""
    targets, aliases, links = {}, {}, {}
    for rel, path in cmake_files(root):
        with open(path, encoding="utf-8") as f:
            text = re.sub(r"#[^\n]*", "", f.read())
        for kind, name, rest in DEFINE.findall(text):
            if "ALIAS" in rest.split():
                aliases[name] = rest.split()[-1]
            elif not name.startswith("${"):
                targets[name] = rel
                if kind == "tuner_library":  # (target output export ...): alias tuner::export
                    aliases["tuner::" + rest.split()[1]] = name
        for name, rest in LINKS.findall(text):
            links.setdefault(name, set()).update(rest.split())
    project_links = {
        name: {aliases.get(word, word) for word in words} & set(targets) - {name}
        for name, words in links.items() if name in targets}
    return targets, project_links


def architecture_section(root):
    with open(os.path.join(root, "docs", "design.md"), encoding="utf-8") as f:
        text = f.read()
    start = text.find("### Architecture")
    if start < 0:
        return None
    end = text.find("\n#", start + 1)
    return text[start:end if end > 0 else len(text)]


def entries(section):
    """First word of each three-space-indented line -> the text of it and its deeper lines."""
    found, current = {}, None
    for line in section.splitlines():
        head = re.match(r"^   (\S+)", line)
        if head:
            current = head.group(1)
            found[current] = line
        elif current and re.match(r"^ {4,}\S", line):
            found[current] += "\n" + line
        else:
            current = None
    return found


def words(text):
    return set(re.findall(r"[A-Za-z0-9_.-]+", text))


def main(root):
    targets, links = read_targets(root)
    section = architecture_section(root)
    if section is None:
        print("docs/design.md has no '### Architecture' section")
        return 1
    diagram = entries(section)
    problems = []
    for name, folder in sorted(targets.items()):
        wanted = links.get(name, set()) - {"tuner_core"} \
            if folder.split(os.sep)[0] in PLUGIN_FOLDERS else links.get(name, set())
        if folder.split(os.sep)[0] in PLUGIN_FOLDERS:
            lines = [line for line in section.splitlines() if name in words(line)]
            if not lines:
                problems.append(f"{name} ({folder}) is not named")
            elif not any(wanted <= words(line) for line in lines):
                problems.append(f"{name} ({folder}) links {sorted(wanted)}: no line shows it")
            continue
        if name not in diagram:
            problems.append(f"{name} ({folder}) has no entry")
            continue
        missing = sorted(wanted - words(diagram[name]))
        if missing:
            problems.append(f"{name} ({folder}) links {missing}, its entry does not show it")
    for p in problems:
        print(f"docs/design.md, Architecture: {p}")
    print(f"{len(targets)} targets of the CMake files checked: {len(problems)} problems")
    return 1 if problems or not targets else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))

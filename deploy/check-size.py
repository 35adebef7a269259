#!/usr/bin/env python3
"""Checks the house rules on size: no function in core/, proto/, server/ or
client/ longer than 80 lines, no source file there or in tests/ longer than
600 lines. Lists each offender and exits 1 if there is one.

    python3 deploy/check-size.py

A function is counted from the line that opens its parameter list to its
closing brace (comments and blank lines included, as a reader sees them).
Braces are matched after string and character literals and // comments
are blanked out; lambdas and local classes count towards the function
that holds them.
"""
import re
import subprocess
import sys

MAX_FUNCTION_LINES = 80
MAX_FILE_LINES = 600
FUNCTION_DIRS = ["core", "proto", "server", "client"]
FILE_DIRS = FUNCTION_DIRS + ["tests"]

_LITERALS = re.compile(r'"(\\.|[^"\\])*"|\'(\\.|[^\'\\])*\'')
_SCOPE_OPENER = re.compile(r"\s*(namespace|extern|struct|class|enum|union)\b")
_CALL = re.compile(r"[\w>~\]]\s*\(")


def _code(line):
    return _LITERALS.sub('""', re.sub(r"//.*", "", line))


def long_functions(path):
    """Yields (lines, first line number, signature) of long functions."""
    lines = open(path, encoding="utf-8").read().split("\n")
    stack = []  # (kind, first line) per open brace
    statement = ""  # code since the last ';', '{' or '}'
    for number, raw in enumerate(lines):
        code = _code(raw)
        if code.lstrip().startswith("#"):
            continue
        for ch in code:
            if ch == "{":
                if any(kind == "function" for kind, _ in stack):
                    stack.append(("block", number))
                elif _SCOPE_OPENER.match(statement) or "(" not in statement:
                    stack.append(("scope", number))
                else:
                    first = number
                    while first > 0 and not _CALL.search(_code(lines[first])):
                        first -= 1
                    stack.append(("function", first))
                statement = ""
            elif ch == "}":
                statement = ""
                if not stack:
                    continue
                kind, first = stack.pop()
                length = number - first + 1
                if kind == "function" and length > MAX_FUNCTION_LINES:
                    yield length, first + 1, lines[first].strip()
            elif ch == ";":
                statement = ""
            else:
                statement += ch
        statement += " "


def tracked(dirs, suffixes):
    names = subprocess.check_output(["git", "ls-files", *dirs], text=True)
    return [n for n in names.split() if n.endswith(suffixes)]


def main():
    problems = []
    for path in tracked(FUNCTION_DIRS, (".cc",)):
        for length, line, signature in long_functions(path):
            problems.append(f"{path}:{line}: function of {length} lines "
                            f"(max {MAX_FUNCTION_LINES}): {signature}")
    for path in tracked(FILE_DIRS, (".cc", ".h")):
        count = sum(1 for _ in open(path, encoding="utf-8"))
        if count > MAX_FILE_LINES:
            problems.append(f"{path}: file of {count} lines "
                            f"(max {MAX_FILE_LINES})")
    for problem in problems:
        print(problem)
    if problems:
        print(f"check-size: {len(problems)} over the limits", file=sys.stderr)
        return 1
    print("check-size: every function and file within the limits")
    return 0


if __name__ == "__main__":
    sys.exit(main())

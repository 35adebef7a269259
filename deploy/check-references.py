#!/usr/bin/env python3
"""Checks that every document reference resolves inside the repository.

A clone must be able to follow what the repository says: every repository
path cited in a comment (C++, proto, Python, shell, CMake, YAML, the
Dockerfile) or anywhere in a Markdown file must exist, and nothing may point
outside the repository (a sibling checkout, a file that is not tracked) or
at an issue tracker the clone does not have (the word issue, or a hash
sign, followed by a number).

What counts as a path: a word of the form a/b[/c...] whose first part is a
top-level entry of the repository (core/detect.h, tests/data/fandisk.off,
deploy/run-tests.sh), a Markdown link's target, and any *.md name. A
path may carry a line suffix (core/detect.cc:42), braces
(core/stage_clock.{h,cc}) or a glob (tests/core/*_test.cc); it resolves
from the repository root or from the citing file's directory, and must
name a tracked file or a directory holding one (what a clone has). Build-tree
paths (build/...), system paths (/usr/...) and paths that .gitignore
names (places the reader is told to create) are not repository paths.

Usage: check-references.py [FILE...]   (default: every tracked text file)
Prints one line per broken reference (file:line: what) and exits 1 if there
is any, 0 if there is none. Standard library only; a second or two.
"""
import fnmatch
import io
import os
import re
import subprocess
import sys
import tokenize

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

C_LIKE = (".cc", ".h", ".proto")
HASH_COMMENTS = (".sh", ".txt", ".cmake", ".yaml", ".yml", ".toml")
HASH_NAMES = ("Dockerfile", "run", ".gitignore", ".dockerignore")

# Written in pieces so that this file does not cite what it forbids.
FORBIDDEN = [
    (re.compile(r"ALGORITHM" + r"\.md"),
     "cites the algorithm notes, which are not in the repository"),
    (re.compile(r"\.\./" + "shared"), "points outside the repository"),
    (re.compile(r"\b[Ii]ssues?\s+#?\d+\b"), "cites an issue number"),
    (re.compile(r"(?<![\w&#/])#\d+\b(?![\w-])"), "cites an issue number"),
]

PATH = re.compile(r"(?<![\w./~${}-])((?:\.\./)*[\w.*{},-]+(?:/[\w.*{},-]+)+/?)")
MD_LINK = re.compile(r"\]\(([^)\s]+)\)")
MD_NAME = re.compile(r"(?<![\w.:/-])([\w.-]+(?:/[\w.-]+)*\.md)\b")


def git_files():
    out = subprocess.run(["git", "-C", ROOT, "ls-files"], check=True,
                         capture_output=True, text=True).stdout
    return out.splitlines()


def checked_files():
    return [f for f in git_files() if not f.startswith("tests/data/")
            or f.endswith(".md")]


def repository_paths():
    """Every tracked file and every directory holding one: what a clone has."""
    paths = set()
    for f in git_files():
        parts = f.split("/")
        for k in range(1, len(parts) + 1):
            paths.add("/".join(parts[:k]))
    return paths


def c_comments(text):
    """(line, comment text) of every // and /* */ comment, strings skipped."""
    out, i, line, n = [], 0, 1, len(text)
    while i < n:
        c = text[i]
        if c == "\n":
            line += 1
        elif text.startswith("//", i):
            end = text.find("\n", i)
            end = n if end < 0 else end
            out.append((line, text[i + 2:end]))
            i = end
            continue
        elif text.startswith("/*", i):
            end = text.find("*/", i + 2)
            end = n if end < 0 else end
            out.append((line, text[i + 2:end]))
            line += text.count("\n", i, end)
            i = end + 2
            continue
        elif text.startswith('R"', i) and (i == 0 or not text[i - 1].isalnum()):
            open_paren = text.find("(", i)
            delim = text[i + 2:open_paren]
            end = text.find(")" + delim + '"', open_paren)
            end = n if end < 0 else end
            line += text.count("\n", i, end)
            i = end + len(delim) + 2
            continue
        elif c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum():
                i += 1  # A digit separator (1'000), not a character literal.
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            i = j + 1
            continue
        i += 1
    return out


def python_comments(text):
    """Comments and triple-quoted strings (the docstrings) of a Python file."""
    out = []
    try:
        for tok in tokenize.generate_tokens(io.StringIO(text).readline):
            if tok.type == tokenize.COMMENT:
                out.append((tok.start[0], tok.string[1:]))
            elif tok.type == tokenize.STRING and tok.string.lstrip(
                    "rbuRBU").startswith(('"""', "'''")):
                out.append((tok.start[0], tok.string))
    except (tokenize.TokenError, IndentationError):
        return hash_comments(text)
    return out


def hash_comments(text):
    out = []
    for number, line in enumerate(text.splitlines(), 1):
        m = re.search(r"(?:^|\s)#(?!!)(.*)", line)
        if m:
            out.append((number, m.group(1)))
    return out


def cited_text(path, text):
    """(line, text) pieces of `path` that are prose: comments, or all of a
    Markdown file; None for files that are not checked."""
    name = os.path.basename(path)
    if path.endswith(".md"):
        return list(enumerate(text.splitlines(), 1))
    if path.endswith(C_LIKE):
        return c_comments(text)
    if path.endswith(".py"):
        return python_comments(text)
    if path.endswith(HASH_COMMENTS) or name in HASH_NAMES:
        return hash_comments(text)
    return None


def expand_braces(path):
    m = re.search(r"\{([^{}]*)\}", path)
    if not m:
        return [path]
    out = []
    for choice in m.group(1).split(","):
        out += expand_braces(path[:m.start()] + choice + path[m.end():])
    return out


def ignored(path):
    """True for a path the repository ignores on purpose (.gitignore): a
    place the reader is told to create, like deploy/secrets."""
    return subprocess.run(["git", "-C", ROOT, "check-ignore", "-q", path],
                          stderr=subprocess.DEVNULL,
                          check=False).returncode == 0


def resolves(ref, citing_dir, paths):
    for candidate in expand_braces(ref.rstrip("/")):
        for base in ("", citing_dir):
            path = os.path.normpath(os.path.join(base, candidate))
            if path.startswith(".."):
                continue
            if "*" in path and fnmatch.filter(paths, path) or path in paths:
                return True
    return ignored(ref)


def clean(ref):
    ref = re.sub(r"(:\d+(-\d+)?)+$", "", ref.split("#", 1)[0])
    return ref.rstrip(".,;:")


def path_refs(piece, paths):
    refs = []
    for m in PATH.finditer(piece):
        ref = clean(m.group(1))
        first = ref.split("/", 1)[0]
        if first in paths or first == "..":
            refs.append(ref)
    for m in MD_LINK.finditer(piece):
        target = m.group(1)
        if not re.match(r"[a-z]+:", target) and not target.startswith("#"):
            refs.append(clean(target))
    refs += [m.group(1) for m in MD_NAME.finditer(piece)]
    return sorted(set(refs))


checked_refs = 0


def check_file(path, paths):
    try:
        with open(os.path.join(ROOT, path), encoding="utf-8") as f:
            text = f.read()
    except (UnicodeDecodeError, FileNotFoundError):
        return []
    pieces = cited_text(path, text)
    if pieces is None:
        return []
    problems = []
    global checked_refs
    citing_dir = os.path.dirname(path)
    for line, piece in pieces:
        for offset, part in enumerate(piece.split("\n")):
            where = "%s:%d" % (path, line + offset)
            for pattern, why in FORBIDDEN:
                for m in pattern.finditer(part):
                    problems.append("%s: %s (%r)" % (where, why, m.group(0)))
            for ref in path_refs(part, paths):
                checked_refs += 1
                if ref and not resolves(ref, citing_dir, paths):
                    problems.append("%s: %s does not exist" % (where, ref))
    return problems


def main(argv):
    paths = repository_paths()
    if argv[1:]:
        files = [os.path.relpath(os.path.abspath(f), ROOT) for f in argv[1:]]
    else:
        files = checked_files()
    problems = []
    for path in files:
        problems += check_file(path, paths)
    for p in problems:
        print(p)
    if problems:
        print("check-references: %d reference(s) do not resolve inside the "
              "repository" % len(problems), file=sys.stderr)
        return 1
    print("check-references: %d references in %d files resolve" %
          (checked_refs, len(files)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

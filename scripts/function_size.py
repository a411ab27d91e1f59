#!/usr/bin/env python3
"""Functions longer than a limit in Mien's C++ sources (core/, app/, widgets/).

    scripts/function_size.py                 list every function over 100 lines
    scripts/function_size.py --check         fail on a function over 100 lines that is not in
                                             scripts/function_size_allow.txt, on a listed one that
                                             grew past its listed length, and on a stale entry

Lines are counted as clang-tidy's readability-function-size counts them: the lines of the body,
the line of its closing brace less the line of its opening brace, comments and blank lines
included. Lambdas count toward the function around them. The scanner reads the code after removing
comments, strings and preprocessor lines, and keeps a stack of the braces it is inside: a brace
opened at namespace or class scope after a parameter list is a function body. Tables (a brace after
'=' or a braced initialiser) are not functions.

The allow list is a ratchet: each entry is 'path name lines'; an entry may only shrink, and goes
when its function is split (docs/architecture.md, "Functions").
"""
import argparse
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
DIRS = ("core", "app", "widgets")
LIMIT = 100
ALLOW = ROOT / "scripts" / "function_size_allow.txt"


def strip(text):
    """The text with comments, string and character literals and preprocessor lines blanked,
    newlines kept so line numbers stay."""
    out = []
    i, n = 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c == "#":
            # A preprocessor line, with its continuations.
            while i < n and text[i] != "\n":
                if text[i] == "\\" and i + 1 < n and text[i + 1] == "\n":
                    out.append(" \n")
                    i += 2
                    continue
                out.append(" ")
                i += 1
            continue
        if c == "/" and text.startswith("//", i):
            while i < n and text[i] != "\n":
                out.append(" ")
                i += 1
            continue
        if c == "/" and text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
            continue
        if c == "R" and text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'R"([^(]*)\(', text[i:])
            if m:
                end = text.find(")" + m.group(1) + '"', i)
                end = n if end < 0 else end + len(m.group(1)) + 2
                out.append('""' + re.sub(r"[^\n]", " ", text[i + 2:end]))
                i = end
                continue
        if c in "\"'":
            # A digit separator (1'000) is not a character literal.
            if c == "'" and i > 0 and text[i - 1].isalnum() and i + 1 < n and text[i + 1].isalnum():
                out.append(" ")
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + " " * (j - i - 1) + c)
            i = j + 1
            continue
        out.append(c)
        line_start = c == "\n" or (line_start and c in " \t")
        i += 1
    return "".join(out)


TRAILING = re.compile(r"(\s*(const|override|final|noexcept(\s*\([^)]*\))?|mutable|&|&&|->\s*[\w:<>,\s*&]+))*\s*$")


def classify(header):
    """What a brace opens, from the code before it (since the last ';', '{' or '}')."""
    h = " ".join(header.split())
    if re.search(r"\bnamespace\b", h) or re.match(r'^extern\s+""', h):
        return "scope"
    if re.search(r"\b(class|struct|union)\b", h) and "(" not in h.split(":")[0] and not h.rstrip().endswith(")"):
        return "scope"
    if re.search(r"\benum\b", h) or h.endswith("=") or h.endswith(","):
        return "other"
    body = TRAILING.sub("", h)
    # A constructor's initialiser list: 'X::X(int a) : m_a(a), m_b(2)'.
    if body.endswith(")") or re.search(r"\)\s*:\s*[\w:]+[({]", h):
        name = re.search(r"([~\w:]+(?:operator\s*[^\s(]+)?)\s*\(", h)
        return ("function", name.group(1).split("::")[-1] if name else "?")
    return "other"


def functions(path):
    """(name, first line, body lines) of every function defined at namespace or class scope."""
    text = strip(path.read_text(encoding="utf-8"))
    stack = []  # per open brace: "scope", "other" or ("function", name, line)
    header_start = 0
    line = 1
    found = []
    for i, c in enumerate(text):
        if c == "\n":
            line += 1
        elif c == "{":
            in_function = any(isinstance(s, tuple) for s in stack)
            kind = "other" if in_function or (stack and stack[-1] == "other") else classify(text[header_start:i])
            stack.append((kind[0], kind[1], line) if isinstance(kind, tuple) else kind)
            header_start = i + 1
        elif c == "}":
            if stack:
                top = stack.pop()
                if isinstance(top, tuple):
                    found.append((top[1], top[2], line - top[2]))
            header_start = i + 1
        elif c == ";":
            header_start = i + 1
    return found


def scan():
    out = []
    for d in DIRS:
        for p in sorted((ROOT / d).rglob("*")):
            if p.suffix in (".cpp", ".h") and p.is_file():
                rel = p.relative_to(ROOT).as_posix()
                for name, first, lines in functions(p):
                    if lines > LIMIT:
                        out.append((rel, name, first, lines))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true")
    args = ap.parse_args()
    long = scan()
    if not args.check:
        for rel, name, first, lines in long:
            print(f"{rel}:{first}: {name} {lines} lines")
        return 0
    allowed = {}
    for raw in ALLOW.read_text(encoding="utf-8").splitlines():
        raw = raw.split("#")[0].strip()
        if raw:
            rel, name, lines = raw.split()
            allowed[(rel, name)] = int(lines)
    bad = []
    seen = set()
    for rel, name, first, lines in long:
        key = (rel, name)
        seen.add(key)
        if key not in allowed:
            bad.append(f"{rel}:{first}: function '{name}' is {lines} lines (at most {LIMIT}): split it")
        elif lines > allowed[key]:
            bad.append(f"{rel}:{first}: function '{name}' grew to {lines} lines (listed at {allowed[key]}): split it")
        elif lines < allowed[key]:
            bad.append(f"{ALLOW.name}: '{rel} {name}' is {lines} lines now: lower its entry to {lines}")
    for key in allowed:
        if key not in seen:
            bad.append(f"{ALLOW.name}: '{key[0]} {key[1]}' is at most {LIMIT} lines now (or gone): remove its entry")
    for b in bad:
        print(b, file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())

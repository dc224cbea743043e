#!/usr/bin/python3
"""List the longest C++ function bodies in the tree (a brace scanner, not a compiler).

Usage: scripts/function_lengths.py [--max N] [--top K] [--include-tests] [PATH ...]

A function is a top-level brace block (outside any other function) whose header,
the text since the previous ';', '{' or '}', ends in a parameter list, optionally
followed by qualifiers, a trailing return type or a constructor's initializer
list. Its length is the number of lines from the header's last line to the
closing brace. Lambdas and local classes count toward the function around them.
With --max N the exit status is 1 when any function is longer than N lines,
naming each as file:line name length.
"""

import argparse
import os
import re
import sys

SOURCE_EXT = (".cpp", ".hpp", ".h", ".cc")
SKIP_DIRS = {"build", ".git", "tests", "fuzz", "third_party"}
CONTROL = re.compile(r"^\s*(if|for|while|switch|catch|do|else)\b")
TRAILER = re.compile(
    r"\)\s*((const|noexcept|override|final|mutable|volatile|&|&&)\s*)*"
    r"(noexcept\s*\([^)]*\)\s*)?(->\s*[\w:<>,\s*&\[\]]+)?\s*$"
)


def strip(text):
    """Blank out comments, string and char literals, keeping line breaks."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("\n" * text.count("\n", i, j))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append('""' + "\n" * text.count("\n", i, j))
            i = j
        elif c == "'" and re.search(r"(?<![\w.])\.?\d[\w.']*$", text[max(0, i - 64):i]):
            # A digit separator (100'000), not a character literal.
            out.append(c)
            i += 1
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def header_is_function(header):
    """True when the text before '{' reads as a function's signature."""
    h = re.sub(r"^\s*#.*$", "", header, flags=re.M).strip()
    if not h or CONTROL.match(h) or "=" in h.split("(")[0]:
        return False
    if re.match(r"^(namespace|class|struct|union|enum|extern)\b", h):
        return False
    if TRAILER.search(h):
        return True
    # A constructor's initializer list: ") : a_(x), b_{y}" up to this '{'.
    return bool(re.search(r"\)\s*(noexcept\s*)?:\s*[\w:]+\s*[({]", h))


def function_name(header):
    flat = " ".join(header.split())
    depth = 0
    for k, c in enumerate(flat):
        if c == "(":
            if depth == 0:
                m = re.search(r"([~\w:<>]+|operator\s*\S+)\s*$", flat[:k])
                return m.group(1) if m else "?"
            depth += 1
    return "?"


def functions(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        text = strip(f.read())
    results = []
    depth = 0
    fn_depth = None  # brace depth at which the current function opened
    start_line = 0
    name = ""
    last = 0  # index after the previous ';', '{' or '}'
    line = 1
    for i, c in enumerate(text):
        if c == "\n":
            line += 1
        elif c == "{":
            if fn_depth is None:
                header = text[last:i]
                if header_is_function(header):
                    fn_depth, start_line, name = depth, line, function_name(header)
            depth += 1
            last = i + 1
        elif c == "}":
            depth -= 1
            if fn_depth is not None and depth == fn_depth:
                results.append((line - start_line + 1, path, start_line, name))
                fn_depth = None
            last = i + 1
        elif c == ";" and fn_depth is None:
            last = i + 1
    return results


def sources(paths, include_tests):
    skip = SKIP_DIRS - ({"tests"} if include_tests else set())
    for root in paths:
        if os.path.isfile(root):
            yield root
            continue
        for d, dirs, files in os.walk(root):
            dirs[:] = sorted(x for x in dirs if x not in skip)
            for f in sorted(files):
                if f.endswith(SOURCE_EXT):
                    yield os.path.join(d, f)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("paths", nargs="*", default=["."])
    ap.add_argument("--max", type=int, help="exit 1 if a function is longer")
    ap.add_argument("--top", type=int, default=15)
    ap.add_argument("--include-tests", action="store_true")
    args = ap.parse_args()
    found = []
    for p in sources(args.paths, args.include_tests):
        found.extend(functions(p))
    found.sort(reverse=True)
    shown = found if args.max is None else [f for f in found if f[0] > args.max]
    for length, path, start, name in shown[: args.top] if args.max is None else shown:
        print(f"{os.path.relpath(path)}:{start}: {name} {length} lines")
    limit = 100 if args.max is None else args.max
    print(f"{len(found)} functions, {sum(1 for f in found if f[0] > limit)} over {limit} lines",
          file=sys.stderr)
    return 1 if args.max is not None and shown else 0


if __name__ == "__main__":
    sys.exit(main())

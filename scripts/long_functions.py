#!/usr/bin/env python3
"""Lists the functions of C++ sources longer than a limit (default 100 lines), and with
--max-file the files longer than that many lines, a body
being the lines from the one that opens it to the one that closes it. A function is a
brace block whose opening line (with the lines before it up to the last ';', '{' or '}')
has a parameter list ')' before the '{' and is not a control statement or a lambda, at
any depth (member functions in classes count; lambdas count as part of their function).
Exits 1 when any is over the limit.
  scripts/long_functions.py [--max N] [--max-file M] FILE...
"""
import re
import sys


def strip(text):
    # Comments, strings and character literals blanked, line structure kept.
    out, i, n = [], 0, len(text)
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
        elif c == '"' or c == "'":
            if c == '"' and i > 0 and text[i - 1] == 'R':  # raw string R"(...)"
                m = re.match(r'"([^(]*)\(', text[i:])
                end = text.find(")" + m.group(1) + '"', i) if m else -1
                if end >= 0:
                    out.append('""' + "\n" * text.count("\n", i, end))
                    i = end + len(m.group(1)) + 2
                    continue
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


CONTROL = re.compile(r"\b(if|for|while|switch|catch|return|else|do)\b\s*(\(|\{|$)")


def functions(path):
    text = strip(open(path, encoding="utf-8").read())
    stack = []  # (is_function, start line, name)
    head_start = 0
    line = 1
    found = []
    for i, c in enumerate(text):
        if c == "\n":
            line += 1
        elif c == "{":
            head = text[head_start:i]
            h = " ".join(head.split())
            is_fn = bool(re.search(r"\)\s*(const|noexcept|override|final|mutable|->\s*[\w:<>,\s\*&]+|\s)*$", h)) \
                and not CONTROL.search(h.split("(")[0] if "(" in h else h) \
                and not re.search(r"\]\s*\([^)]*\)\s*(mutable\s*)?(->\s*[\w:<>,\s\*&]+)?$", h) \
                and not any(f[0] for f in stack)
            name = re.sub(r"\s*\(.*", "", h).split(" ")[-1] if is_fn else ""
            stack.append((is_fn, line, name))
            head_start = i + 1
        elif c == "}":
            if stack:
                is_fn, start, name = stack.pop()
                if is_fn:
                    found.append((path, start, line - start + 1, name))
            head_start = i + 1
        elif c == ";":
            head_start = i + 1
    return found


def main(argv):
    limit, file_limit = 100, None
    while len(argv) >= 2 and argv[0] in ("--max", "--max-file"):
        if argv[0] == "--max":
            limit = int(argv[1])
        else:
            file_limit = int(argv[1])
        argv = argv[2:]
    over = [f for p in argv for f in functions(p) if f[2] > limit]
    for path, start, length, name in sorted(over, key=lambda f: -f[2]):
        print(f"{path}:{start}: {name}: {length} lines (limit {limit})")
    long_files = []
    if file_limit is not None:
        for p in argv:
            with open(p, encoding="utf-8") as f:
                n = sum(1 for _ in f)
            if n > file_limit:
                long_files.append((p, n))
    for path, n in sorted(long_files, key=lambda f: -f[1]):
        print(f"{path}: {n} lines (file limit {file_limit})")
    return 1 if over or long_files else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

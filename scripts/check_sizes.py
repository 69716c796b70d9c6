#!/usr/bin/env python3
"""Lists the solver modules' files over 500 lines and C++ functions over 80 lines.

A function's length is counted from the first line of its signature (template header
included) to its closing brace. The scan matches braces on the source with comments,
string and character literals and preprocessor lines blanked out; namespace, class,
struct, union and extern blocks are looked into, every other brace block at their level
is a function body when its header reads like a signature, and a table otherwise.

Exit status: 0 when nothing is over, 1 with the list when something is.
Usage: check_sizes.py [SOURCE_DIR]   (default: the repository holding this script)
       check_sizes.py --self-test    (the scanner on snippets whose answer is known)
"""

import os
import re
import sys

MODULES = ["core", "fluid", "solid", "coupling", "fixed_point", "unified", "app"]
SUFFIXES = (".cpp", ".hpp", ".h", ".cc")
MAX_FILE_LINES = 500
MAX_FUNCTION_LINES = 80

# Declarative tables that read one entry per statement, where splitting would scatter one
# list over several places. Keyed by "file:function"; the value says why.
EXCEPTIONS = {
    "core/case_schema_fluid.cpp:add_fluid_keys":
        "the schema's key list of the fluid module, one key per statement",
}

SCOPE_KEYWORDS = ("namespace", "class", "struct", "union", "extern")
CONTROL_KEYWORDS = ("if", "for", "while", "switch", "catch", "do", "else", "try")
QUALIFIER = re.compile(r"^(\s*(const|noexcept(\s*\([^()]*\))?|override|final|mutable|volatile|"
                       r"&&?|throw\s*\([^()]*\)|\[[^\]]*\]))*\s*$")


def blank_out(text):
    """Replaces comments, literals and preprocessor lines by spaces, keeping newlines."""
    out = []
    i, n = 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c == "#":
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
            end = text.find("*/", i + 2)
            end = n if end < 0 else end + 2
            out.append(re.sub(r"[^\n]", " ", text[i:end]))
            i = end
            continue
        raw = re.match(r'R"([^()\\ ]{0,16})\(', text[i:i + 20]) if c == "R" else None
        if raw and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            close = ")" + raw.group(1) + '"'
            end = text.find(close, i + raw.end())
            end = n if end < 0 else end + len(close)
            out.append(re.sub(r"[^\n]", " ", text[i:end]))
            i = end
            continue
        if c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum():  # digit separator 1'000
                out.append(" ")
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (min(j, n - 1) - i + 1))
            i = j + 1
            continue
        out.append(c)
        line_start = c == "\n" or (line_start and c in " \t")
        i += 1
    return "".join(out)


def matching_brace(code, open_at):
    depth = 0
    for k in range(open_at, len(code)):
        if code[k] == "{":
            depth += 1
        elif code[k] == "}":
            depth -= 1
            if depth == 0:
                return k
    return len(code) - 1


def strip_access_and_template(header):
    h = re.sub(r"^\s*(public|private|protected)\s*:", " ", header)
    while True:
        m = re.match(r"^\s*template\s*<", h)
        if not m:
            return h.strip()
        depth, k = 1, m.end()
        while k < len(h) and depth:
            depth += {"<": 1, ">": -1}.get(h[k], 0)
            k += 1
        h = h[k:]


def top_level_close(header):
    """Index of the last ')' at parenthesis depth 0, or -1."""
    depth, last = 0, -1
    for k, c in enumerate(header):
        if c == "(":
            depth += 1
        elif c == ")":
            depth -= 1
            if depth == 0:
                last = k
    return last


def classify(header):
    """'scope', 'function', 'init-list' (a constructor's initializers follow) or 'other'."""
    h = strip_access_and_template(header)
    first = re.match(r"[A-Za-z_]\w*", h)
    word = first.group(0) if first else ""
    if word in SCOPE_KEYWORDS and "(" not in h:
        return "scope"
    if word in ("enum",) or word in CONTROL_KEYWORDS or not h or h.endswith("="):
        return "other"
    if re.search(r"\)\s*(noexcept\s*)?:(?!:)", h):
        return "init-list"
    close = top_level_close(h)
    if close < 0:
        return "other"
    tail = h[close + 1:]
    if QUALIFIER.match(tail) or re.match(r"^[\s\w&]*->", tail):
        return "function"
    return "other"


def functions(code):
    """(name, first_line, last_line) of every function body in `code`."""
    results = []
    scan(code, 0, len(code), results)
    return results


def line_of(code, index):
    return code.count("\n", 0, index) + 1


def function_name(header):
    h = strip_access_and_template(header)
    initializers = re.search(r"\)\s*:(?!:)", h)
    if initializers:  # a constructor: the name precedes its parameter list, not the initializers
        h = h[:initializers.start() + 1]
    close = top_level_close(h)
    depth = 0
    for k in range(close, -1, -1):
        depth += {")": 1, "(": -1}.get(h[k], 0)
        if depth == 0:
            names = re.findall(r"[~\w:]*(?:operator\s*\S+?|[~\w]+)\s*$", h[:k])
            return names[0].strip() if names else "?"
    return "?"


def scan(code, start, end, results):
    k = start
    header_start = start
    while k < end:
        c = code[k]
        if c in ";}":
            header_start = k + 1
        elif c == "{":
            header = code[header_start:k]
            kind = classify(header)
            if kind == "init-list":
                k = skip_initializers(code, header_start, k, end)
                kind = "function"
            close = matching_brace(code, k)
            if kind == "scope":
                scan(code, k + 1, close, results)
            elif kind == "function":
                first = header_start + len(header) - len(header.lstrip())
                access = re.match(r"(public|private|protected)\s*:\s*", code[first:k])
                if access:
                    first += access.end()
                results.append((function_name(header), line_of(code, first), line_of(code, close)))
            k = close
            header_start = close + 1
        k += 1


def skip_initializers(code, header_start, k, end):
    """From a '{' among a constructor's initializers, the index of the body's '{'.

    Braces inside an initializer's parentheses, and brace initializers (`member_{...}`),
    belong to the initializers; the body's brace follows a ')' or a '}' outside them."""
    depth = code.count("(", header_start, k) - code.count(")", header_start, k)
    while k < end:
        c = code[k]
        if c == "(":
            depth += 1
        elif c == ")":
            depth -= 1
        elif c == "{":
            before = code[header_start:k].rstrip()[-1:]
            if depth == 0 and not (before.isalnum() or before in "_>"):
                return k
            k = matching_brace(code, k)
        k += 1
    return end


def check(root):
    """(problems, used exception keys) over the modules under `root`."""
    problems, used = [], set()
    for module in MODULES:
        directory = os.path.join(root, module)
        if not os.path.isdir(directory):
            continue
        for name in sorted(os.listdir(directory)):
            if not name.endswith(SUFFIXES):
                continue
            rel = module + "/" + name
            with open(os.path.join(directory, name), encoding="utf-8") as f:
                text = f.read()
            lines = text.count("\n") + (0 if text.endswith("\n") else 1)
            if lines > MAX_FILE_LINES:
                problems.append(f"{rel}: {lines} lines (file limit {MAX_FILE_LINES})")
            for fn, first, last in functions(blank_out(text)):
                length = last - first + 1
                if length <= MAX_FUNCTION_LINES:
                    continue
                key = f"{rel}:{fn.split('::')[-1]}"
                if key in EXCEPTIONS:
                    used.add(key)
                    continue
                problems.append(f"{rel}:{first}: {fn} is {length} lines (function limit {MAX_FUNCTION_LINES})")
    return problems, used


SELF_TEST = """
namespace a { namespace {
const std::vector<int> table = {
  1, 2, 3};
}  // namespace
template <class T>
T twice(T x) {
  return 2 * x;
}
class Box : public Base {
 public:
  Box(int n) : n_(n), v_{1, 2}, f_([](int k) { return k; }) {
    if (n) { n_ = 0; }
  }
  int size() const override { return n_; }
 private:
  int n_ = 0;
};
Box::Box(const Box& o)
    : n_(o.n_),
      v_{o.v_} {
  const char* s = "}{";  // }
}
auto f = [](int x) -> int {
  return x;
};
}
"""


def self_test():
    found = functions(blank_out(SELF_TEST))
    expected = [("twice", 6, 9), ("Box", 12, 14), ("size", 15, 15), ("Box::Box", 19, 23), ("?", 24, 26)]
    if found != expected:
        print(f"scanner self-test failed: found {found}, expected {expected}")
        return 1
    print("scanner self-test passed")
    return 0


def main(argv):
    if len(argv) > 1 and argv[1] == "--self-test":
        return self_test()
    root = argv[1] if len(argv) > 1 else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    problems, used = check(root)
    for key in sorted(set(EXCEPTIONS) - used):
        print(f"note: the exception {key} is no longer needed (nothing over the limit by that name)")
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} over the limits")
        return 1
    print(f"no file over {MAX_FILE_LINES} lines, no function over {MAX_FUNCTION_LINES} lines")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

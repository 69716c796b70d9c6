#!/usr/bin/env python3
"""The module dependency rules of README "Layout", checked on the #include lines: a module's
sources may include only the modules it is allowed to depend on. Exit 1 with each breach.

    scripts/check_dependencies.py [REPO_ROOT]
"""
import re
import sys
from pathlib import Path

ALLOWED = {
    "core": {"core"},
    "fixed_point": {"fixed_point", "core"},
    "verification": {"verification", "core"},
    "fluid": {"fluid", "core"},
    "solid": {"solid", "core"},
    "coupling": {"coupling", "fixed_point", "fluid", "solid", "core"},
    "unified": {"unified", "fixed_point", "fluid", "solid", "core"},
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/')


def breaches(root):
    for module, allowed in ALLOWED.items():
        for source in sorted((root / module).glob("*.[ch]pp")):
            for number, line in enumerate(source.read_text().splitlines(), 1):
                m = INCLUDE.match(line)
                if m and m.group(1) in ALLOWED and m.group(1) not in allowed:
                    yield f"{source.relative_to(root)}:{number}: {module}/ includes {m.group(1)}/"


def main():
    root = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent
    found = list(breaches(root))
    for line in found:
        print(line)
    print(f"{len(found)} breaches of the dependency rules" if found else "dependency rules hold")
    sys.exit(1 if found else 0)


if __name__ == "__main__":
    main()

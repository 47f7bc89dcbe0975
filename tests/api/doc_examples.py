#!/usr/bin/env python3
"""docs/api.md's C++ examples as one GoogleTest program: every ```cpp block
becomes a test of ApiDocExamples named after the heading above it, run in a
fresh folder that holds the repository's examples/ (tests/api/CMakeLists.txt).
The includes of a block go to the top of the file; the rest is the test's
body, as written in the page.

usage: doc_examples.py DOCS_API_MD OUTPUT_CPP
"""
import re
import sys


def blocks(text):
    heading = "example"
    in_code, body = False, []
    for line in text.splitlines():
        if in_code:
            if line.startswith("```"):
                yield heading, body
                in_code, body = False, []
            else:
                body.append(line)
        elif line.startswith("```cpp"):
            in_code = True
        elif line.startswith("#"):
            heading = line.lstrip("#").strip()


def test_name(heading, used):
    words = re.findall(r"[A-Za-z0-9]+", re.sub(r"\(.*?\)|`.*?`", "", heading))
    name = "".join(w[:1].upper() + w[1:] for w in words) or "Example"
    base, k = name, 2
    while name in used:
        name, k = f"{base}{k}", k + 1
    used.add(name)
    return name


def main():
    source, output = sys.argv[1], sys.argv[2]
    with open(source, encoding="utf-8") as f:
        text = f.read()
    includes, tests, used = set(), [], set()
    for heading, body in blocks(text):
        code = []
        for line in body:
            (includes.add(line.strip()) if line.startswith("#include") else code.append(line))
        tests.append((test_name(heading, used), code))
    if not tests:
        sys.exit(f"{source}: no ```cpp block")
    out = [f"// Generated from {source} by tests/api/doc_examples.py: do not edit.",
           "#include <gtest/gtest.h>", "", '#include "api_test_support.hpp"', ""]
    out += sorted(includes)
    out += ["", "#include <cmath>", "#include <stdexcept>", "#include <string>", "",
            "using namespace satlayout;", "",
            "class ApiDocExamples : public ::testing::Test {",
            " protected:",
            "  void SetUp() override { satlayout::testing::enter_examples_folder(\"api-doc\"); }",
            "};", ""]
    for name, code in tests:
        out.append(f"TEST_F(ApiDocExamples, {name}) {{")
        out += [("  " + line) if line else "" for line in code]
        out += ["}", ""]
    with open(output, "w", encoding="utf-8") as f:
        f.write("\n".join(out))


if __name__ == "__main__":
    main()

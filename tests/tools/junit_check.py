#!/usr/bin/env python3
"""Reads a JUnit XML file back for tests/tools/check_report_test.cpp and prints what CI
servers take from it, one line per element, strings JSON-quoted (ASCII-only):

    suites <count> tests=<n> failures=<n> errors=<n> skipped=<n>
    suite name="..." tests=<n> failures=<n> errors=<n> skipped=<n> time=<float>
    case classname="..." name="..." time=<float> result=<pass|failure|error> \
        [type="..." message="..."] out="<first line of system-out>"

Exits 1 (with the reason) if the file is not well-formed XML or not shaped as JUnit.
"""
import json
import sys
import xml.etree.ElementTree as ElementTree


def quoted(text):
    return json.dumps(text if text is not None else "")


def main(path):
    try:
        root = ElementTree.parse(path).getroot()
    except ElementTree.ParseError as error:
        print(f"not well-formed: {error}")
        return 1
    if root.tag != "testsuites":
        print(f"root is <{root.tag}>, not <testsuites>")
        return 1
    suites = root.findall("testsuite")
    counts = " ".join(f"{key}={root.get(key)}"
                      for key in ("tests", "failures", "errors", "skipped"))
    print(f"suites {len(suites)} {counts}")
    for suite in suites:
        counts = " ".join(f"{key}={int(suite.get(key))}"
                          for key in ("tests", "failures", "errors", "skipped"))
        print(f"suite name={quoted(suite.get('name'))} {counts} "
              f"time={float(suite.get('time')):.3f}")
        for case in suite.findall("testcase"):
            line = (f"case classname={quoted(case.get('classname'))} "
                    f"name={quoted(case.get('name'))} "
                    f"time={float(case.get('time')):.3f}")
            outcomes = case.findall("failure") + case.findall("error")
            if len(outcomes) > 1:
                print(f"{case.get('name')!r}: more than one failure or error")
                return 1
            if outcomes:
                outcome = outcomes[0]
                line += (f" result={outcome.tag} type={quoted(outcome.get('type'))} "
                         f"message={quoted(outcome.get('message'))}")
            else:
                line += " result=pass"
            out = case.findtext("system-out") or ""
            line += f" out={quoted(out.splitlines()[0] if out else '')}"
            print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))

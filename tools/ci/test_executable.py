#!/usr/bin/env python3
"""Prints the path of a test executable from cargo's JSON messages (for .ci/no_recursion.sh).

usage: cargo test ... --no-run --message-format=json | test_executable.py TEST_NAME

Reads cargo's messages on standard input, skips the lines that are not JSON,
and prints the `executable` of every compiler-artifact message whose target
is named TEST_NAME (one line each; nothing when there is none).
"""
import sys, json

name = sys.argv[1]
for l in sys.stdin:
    try: m = json.loads(l)
    except ValueError: continue
    if m.get("reason") == "compiler-artifact" and m.get("executable") and m["target"]["name"] == name:
        print(m["executable"])

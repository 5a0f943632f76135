#!/usr/bin/env python3
"""Relays hrisim's planner protocol to another planner and appends every message, both ways, to
a log (one JSON object a line: {"dir": "to_planner" | "from_planner", "msg": ...}), for
tests/test_external_planner.cpp to validate against the schema.
Usage: relay.py LOG COMMAND...
"""
import json
import subprocess
import sys

log = open(sys.argv[1], "a")
child = subprocess.Popen(sys.argv[2:], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, bufsize=1)
for line in sys.stdin:
    msg = json.loads(line)
    log.write(json.dumps({"dir": "to_planner", "msg": msg}) + "\n")
    log.flush()  # the test reads the log while this relay waits for its next trial
    child.stdin.write(line)
    child.stdin.flush()
    if msg["type"] == "end":
        continue  # no answer
    answer = child.stdout.readline()
    log.write(json.dumps({"dir": "from_planner", "msg": json.loads(answer)}) + "\n")
    log.flush()
    sys.stdout.write(answer)
    sys.stdout.flush()
child.stdin.close()
child.wait()

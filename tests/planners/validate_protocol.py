#!/usr/bin/env python3
"""Validates a log of planner-protocol messages (tests/planners/relay.py) against the protocol's
JSON Schema (docs/protocol/hrisim-planner-v1.schema.json) with python3-jsonschema, and checks that
the schema refuses broken copies of them (a missing field, a wrong type, an unknown type, a wrong
version), so a schema that accepts anything fails too. Prints one line per kind of message seen.
Usage: validate_protocol.py SCHEMA LOG
"""
import copy
import json
import sys

import jsonschema

schema = json.load(open(sys.argv[1]))
jsonschema.Draft202012Validator.check_schema(schema)
validators = {
    d: jsonschema.Draft202012Validator({"$defs": schema["$defs"], "$ref": "#/$defs/" + d})
    for d in ("to_planner", "from_planner")
}
# Keys a message may leave out (the schema marks them optional).
optional = {"hello": ("name",), "error": ("message",), "command": ("intent",), "path": ("intent",)}
seen = {}
failures = 0
for n, line in enumerate(open(sys.argv[2]), 1):
    entry = json.loads(line)
    v = validators[entry["dir"]]
    msg = entry["msg"]
    errors = list(v.iter_errors(msg))
    if errors:
        failures += 1
        print("line %d (%s %s): %s" % (n, entry["dir"], msg.get("type"), errors[0].message))
        continue
    kind = "%s %s" % (entry["dir"], msg["type"])
    if kind in seen:
        continue
    seen[kind] = msg
    # Broken copies of the first of each kind must be refused.
    broken = []
    for key in list(msg):
        if key != "type":
            b = copy.deepcopy(msg)
            del b[key]
            broken.append(("without %s" % key, b))
    b = copy.deepcopy(msg)
    b["type"] = "nonsense"
    broken.append(("of an unknown type", b))
    if "version" in msg:
        b = copy.deepcopy(msg)
        b["version"] = 2
        broken.append(("of version 2", b))
    for key in ("v_mps", "t_s", "step"):
        if key in msg:
            b = copy.deepcopy(msg)
            b[key] = "text"
            broken.append(("with %s a string" % key, b))
    if isinstance(msg.get("intent"), dict):
        b = copy.deepcopy(msg)
        b["intent"]["path"] = [[1]]
        broken.append(("with an intent path point of one number", b))
        b = copy.deepcopy(msg)
        b["intent"]["text"] = 5
        broken.append(("with an intent text that is a number", b))
    for why, b in broken:
        if v.is_valid(b) and not (why.startswith("without") and why[8:] in optional.get(msg["type"], ())):
            failures += 1
            print("line %d: a %s message %s was accepted" % (n, kind, why))
    if failures > 20:
        break

for kind in sorted(seen):
    print("valid:", kind)
sys.exit(1 if failures or not seen else 0)

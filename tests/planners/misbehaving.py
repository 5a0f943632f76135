#!/usr/bin/env python3
"""A planner that fails on purpose, for tests/test_external_planner.cpp: the first argument says
how; until then (from control step `at`, the second argument, default 2) it drives straight on.
Modes: good, malformed, missing, nan, inf, wrong_type, version, slow, crash, exit_at_reset,
silent (never says hello), error (replies {"type": "error"}), path (replies the path from
the start to the goal),
log (writes a lot to stderr at every step), carry (keeps state across trials, which it must not).
"""
import json
import sys
import time

mode = sys.argv[1] if len(sys.argv) > 1 else "good"
at = int(sys.argv[2]) if len(sys.argv) > 2 else 2
trials = 0


def send(obj, **kw):
    sys.stdout.write(json.dumps(obj, **kw) + "\n")
    sys.stdout.flush()


for line in sys.stdin:
    msg = json.loads(line)
    kind = msg["type"]
    if kind == "hello":
        if mode == "silent":
            time.sleep(60)
        send({"type": "hello", "protocol": "hrisim-planner", "version": 2 if mode == "version" else 1})
    elif kind == "reset":
        trials += 1
        start = msg["robot"]["start"]
        if mode == "exit_at_reset":
            sys.stderr.write("cannot load my policy weights\n")
            sys.exit(4)
        send({"type": "ready"})
    elif kind == "end":
        continue
    elif kind == "step":
        step = msg["step"]
        x, y, yaw = msg["robot"]["pose"]
        gx, gy, _ = msg["goal"]
        good = {"type": "command", "v_mps": 0.3 * (1 + (trials - 1) * (mode == "carry")), "omega_radps": 0.0}
        if mode == "log":
            sys.stderr.write("x" * 10000 + "\n")
        if step < at or mode in ("good", "log", "carry"):
            send(good)
        elif mode == "malformed":
            sys.stdout.write("this is not json\n")
            sys.stdout.flush()
        elif mode == "missing":
            send({"type": "command", "v_mps": 0.1})
        elif mode == "nan":
            send({"type": "command", "v_mps": float("nan"), "omega_radps": 0.0})
        elif mode == "inf":
            sys.stdout.write('{"type": "command", "v_mps": 1e999, "omega_radps": 0}\n')
            sys.stdout.flush()
        elif mode == "wrong_type":
            send({"type": "command", "v_mps": "fast", "omega_radps": 0.0})
        elif mode == "slow":
            time.sleep(5)
            send(good)
        elif mode == "crash":
            sys.stderr.write("planner exploded: division by zero in the policy\n")
            sys.stderr.flush()
            sys.exit(3)
        elif mode == "error":
            send({"type": "error", "message": "my policy has no answer here"})
        elif mode == "path":
            send({"type": "path", "path": [start[:2], [gx, gy]]})  # the same path every step

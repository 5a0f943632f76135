#!/usr/bin/env python3
"""A planner for hrisim's `external` controller, standard library only (docs/external-planners.md).

Straight to the goal, slowing down for people: it turns towards the current goal and drives
(the law of hrisim's built-in go_to_goal controller), and scales the speed down linearly as the
gap to the nearest person ahead shrinks from slow_gap_m to stop_gap_m (it stops below that).

Run by hrisim, one JSON object per line on stdin and stdout (protocol v1):
    controller: {type: external, command: [python3, straight_to_goal.py],
                 config: {slow_gap_m: 1.0}}
Copy it as the starting point of your own planner: replace `decide`.
"""
import json
import math
import sys

PROTOCOL = "hrisim-planner"
VERSION = 1

DEFAULTS = {
    "heading_gain": 2.0,         # omega = gain * heading error [1/s] (go_to_goal's)
    "align_threshold_rad": 0.2,  # drive only when the heading error is below this
    "approach_gain_per_s": 1.0,  # v = gain * distance to the goal, capped by max_speed_mps
    "slow_gap_m": 1.0,           # a person ahead closer than this (surface to surface) slows us
    "stop_gap_m": 0.3,           # ... and closer than this stops us
    "ahead_rad": 1.5708,         # "ahead": within this angle of our heading (< 0: never slow down)
    "intent": False,             # also declare an intent (docs/external-planners.md#intent)
    "prediction_horizon_s": 3.0,  # ... with each person's constant-velocity track this far ahead
}


def wrap(a):
    """To (-pi, pi], as hrisim's WrapAngle (so this planner and go_to_goal agree to the bit)."""
    a = math.fmod(a + math.pi, 2.0 * math.pi)
    if a < 0.0:
        a += 2.0 * math.pi
    return a - math.pi


class StraightToGoal:
    def __init__(self, config):
        unknown = set(config) - set(DEFAULTS)
        if unknown:
            raise ValueError("unknown config keys: %s" % ", ".join(sorted(unknown)))
        self.p = dict(DEFAULTS, **config)
        self.robot = None

    def reset(self, msg):
        # Nothing carries over from an earlier trial: a trial's result depends on it alone.
        self.robot = msg["robot"]

    def decide(self, msg):
        p = self.p
        x, y, yaw = msg["robot"]["pose"]
        gx, gy, _ = msg["goal"]
        dx, dy = gx - x, gy - y
        error = wrap(math.atan2(dy, dx) - yaw)
        omega = p["heading_gain"] * error
        v = 0.0
        if abs(error) < p["align_threshold_rad"]:
            v = min(p["approach_gain_per_s"] * math.sqrt(dx * dx + dy * dy), msg["limits"]["max_speed_mps"])
        radius = self.robot["radius_m"]
        slowed_for = None
        for other in msg["others"]:
            if not other["is_human"]:
                continue
            ox, oy = other["pose"][0] - x, other["pose"][1] - y
            bearing = wrap(math.atan2(oy, ox) - yaw)
            if abs(bearing) > p["ahead_rad"]:
                continue
            gap = math.sqrt(ox * ox + oy * oy) - radius - other["radius_m"]
            scale = (gap - p["stop_gap_m"]) / (p["slow_gap_m"] - p["stop_gap_m"])
            if scale < 1.0:
                slowed_for = other["name"]
            v *= min(1.0, max(0.0, scale))
        reply = {"type": "command", "v_mps": v, "omega_radps": omega}
        if p["intent"]:
            reply["intent"] = self.intent(msg, slowed_for)
        return reply

    def intent(self, msg, slowed_for):
        """What this planner means to do, for the replay: the straight line to the goal, where it
        expects each person (constant velocity, every second up to the horizon), and why."""
        x, y, _ = msg["robot"]["pose"]
        gx, gy, _ = msg["goal"]
        steps = int(self.p["prediction_horizon_s"])
        predictions = []
        for o in msg["others"]:
            if o["is_human"]:
                ox, oy, _ = o["pose"]
                vx, vy = o["velocity"]
                predictions.append([[ox + vx * k, oy + vy * k] for k in range(steps + 1)])
        text = ("slowing for " + slowed_for) if slowed_for else "to goal %d" % msg["goal_index"]
        return {"path": [[x, y], [gx, gy]], "predictions": predictions, "text": text}


def main():
    out = sys.stdout
    planner = None
    for line in sys.stdin:
        msg = json.loads(line)
        kind = msg["type"]
        if kind == "step":
            reply = planner.decide(msg)
        elif kind == "reset":
            planner.reset(msg)
            reply = {"type": "ready"}
        elif kind == "hello":
            if msg["version"] != VERSION:
                reply = {"type": "error", "message": "this planner speaks version %d" % VERSION}
            else:
                planner = StraightToGoal(msg.get("config", {}))
                reply = {"type": "hello", "protocol": PROTOCOL, "version": VERSION, "name": "straight_to_goal"}
        elif kind == "end":
            continue  # no answer: the next message is a reset or the end of input
        else:
            reply = {"type": "error", "message": "unknown message type %r" % kind}
        out.write(json.dumps(reply, allow_nan=False) + "\n")
        out.flush()


if __name__ == "__main__":
    main()

"""One readable line per online event (the text form of SPEC §3's event stream)."""

from __future__ import annotations


def story_line(event: dict) -> str:
    kind = event.get("event")
    if kind == "plan":
        if event.get("strength") is None:  # a path plan (hapx.control.path_control)
            assumed = ", ".join(f"{a['literal']}@{a['step']}" for a in event.get("assumed", []))
            line = (
                f"plan     horizon {event['horizon']}, path from step {event.get('from', 0)}, "
                f"{event.get('actions', '?')} actions, found in {event['ms']:.0f} ms"
                + (f"; assumes {assumed}" if assumed else "")
            )
        else:
            line = (
                f"plan     horizon {event['horizon']}, strength {event['strength']}%, "
                f"{event.get('actions', '?')} actions, found in {event['ms']:.0f} ms"
            )
        for d in event.get("deadlines", []):
            by = "never" if d["latest"] is None else f"by {d['latest']} s"
            line += f"; deadline {d['literal']} within {d['seconds']} s: {by}"
        return line
    if kind == "exec":
        at = f"   t={event['start']} s" if "start" in event else ""
        return f"step {event['step']:>2}  do {event['action']}   (branch {event['branch']}){at}"
    if kind == "took":
        return f"step {event['step']:>2}  took {event['seconds']} s (planned {event['planned']} s)"
    if kind == "sensed":
        return f"step {event['step']:>2}  sensed {event['literal']}"
    if kind == "postdicted":
        return f"         postdicted {event['literal']} (held at step {event['step']})"
    if kind == "contradiction":
        return (f"step {event['step']:>2}  CONTRADICTION: sensed {event['literal']}, "
                f"but {event['known']} was known; believing the observation")
    if kind == "explained":
        return f"         explained: {event['action']} happened at step {event['step']}"
    if kind == "goal":
        at = f" at t={event['start']} s" if "start" in event else ""
        which = f" (goal {event['index']})" if "index" in event else ""
        return f"step {event['step']:>2}  GOAL reached{which}{at}"
    if kind == "failed":
        return f"FAILED   {event['reason']}"
    return str(event)

"""One readable line per online event (the text form of SPEC §3's event stream)."""

from __future__ import annotations


def story_line(event: dict) -> str:
    kind = event.get("event")
    if kind == "plan":
        return (
            f"plan     horizon {event['horizon']}, strength {event['strength']}%, "
            f"{event.get('actions', '?')} actions, found in {event['ms']:.0f} ms"
        )
    if kind == "exec":
        return f"step {event['step']:>2}  do {event['action']}   (branch {event['branch']})"
    if kind == "sensed":
        return f"step {event['step']:>2}  sensed {event['literal']}"
    if kind == "postdicted":
        return f"         postdicted {event['literal']} (held at step {event['step']})"
    if kind == "explained":
        return f"         explained: {event['action']} happened at step {event['step']}"
    if kind == "goal":
        return f"step {event['step']:>2}  GOAL reached"
    if kind == "failed":
        return f"FAILED   {event['reason']}"
    return str(event)

"""A run report: one self-contained HTML file of an online run or of one plan.

``online ... --report run.html`` and ``plan ... --report run.html`` write it.  The
report is built from the event stream of SPEC §3 (``RunReport.add`` is an
``on_event`` callback) and holds, with no network access, no external script or
style sheet:

* a timeline, steps across: the plans adopted, the executed actions, sensing
  results, monitoring reports, postdictions (at the step they are about),
  explanations (exogenous actions at the step they happened), contradictions,
  the goals reached and a failure, each in the column of its step; a long run is
  cut into several tables of at most ``STEPS_PER_TABLE`` steps, so that the page
  never scrolls sideways;
* a table of the plans adopted: step, horizon, strength, m-value, actions,
  assumed sensing results, time to find;
* every plan as a picture (Graphviz SVG, inline; hapx.render.plan_graph): the
  part of it the run lived through bold blue, goal leaves green, and the node
  where the world disagreed with it (and the controller re-planned) orange.

The plan events carry their plans: a path plan (hapx.control.path_control) its
``occurrences`` and ``assumed`` sensing results from step ``from``; a tree plan
(hapx.control.tree_control) its ``occurrences``, ``branches`` and ``leaves``.

A sensed event is a *sensing result* when it follows an exec event of its own
step (the world answered an action), and a *monitoring report* otherwise (the
controllers ask the world for reports at the start of every step, before acting).

A small inline script sets ``data-fits`` on ``<body>`` after loading ("yes" when
the page is no wider than the window) and ``data-svgs`` (how many plan pictures
were drawn, with a size) and ``data-height`` (the page's height in pixels): tests and the
screenshot in docs/ read them from the DOM of a headless browser.

``sweep_html`` is the page of a sweep (``hapx sweep --report``, hapx.sweep): its
summary, a histogram of seconds per state drawn as inline SVG, a table of the states.
"""

from __future__ import annotations

import html
import json
import math
import re
import shutil
import subprocess
import sys
import tempfile
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from hapx.model.events import KINDS, Failed
from hapx.render import plan_graph
from translator import InputError

#: At most this many steps in one timeline table (a longer run gets more tables).
STEPS_PER_TABLE = 16

#: The rows of the timeline, in order: (key, heading).  A row without entries is left out.
ROWS = (
    ("plan", "plan adopted"),
    ("exec", "executed"),
    ("sensing", "sensing result"),
    ("monitor", "monitoring"),
    ("postdicted", "postdicted"),
    ("explained", "explained"),
    ("contradiction", "contradiction"),
    ("goal", "goal"),
)

STYLE = """
body { font: 14px/1.4 system-ui, sans-serif; margin: 1.5em; color: #222; }
h1 { font-size: 1.5em; margin: 0 0 .3em; }
h2 { font-size: 1.2em; margin: 1.4em 0 .5em; border-bottom: 1px solid #ccc; }
code, .lit { font-family: ui-monospace, monospace; font-size: 12px; }
.meta { color: #555; }
.meta code { overflow-wrap: anywhere; }
.outcome.ok { color: #1a7f37; font-weight: bold; }
.outcome.bad { color: #b42318; font-weight: bold; }
table { border-collapse: collapse; width: 100%; }
table.timeline { table-layout: fixed; margin-bottom: 1em; }
th, td { border: 1px solid #ddd; padding: 3px 4px; vertical-align: top; text-align: left; }
thead th { background: #f4f4f4; }
table.timeline th.row { width: 6.5em; background: #f4f4f4; font-weight: normal; }
table.timeline td { overflow-wrap: break-word; font: 12px/1.3 ui-monospace, monospace; }
.e { display: block; margin: 1px 0; padding: 1px 3px; border-radius: 3px; }
.plan .e { background: #e8eefc; }
.exec .e { background: #eef6ee; }
.sensing .e { background: #fff6d6; }
.monitor .e { background: #f3f0ff; }
.postdicted .e { background: #ffe9d6; }
.explained .e { background: #e2f4f7; }
.contradiction .e { background: #ffd9d9; font-weight: bold; }
.goal .e { background: #c9f0cf; font-weight: bold; }
.failed .e { background: #ffd9d9; font-weight: bold; }
.e small { color: #666; }
table.plans td.n { text-align: right; }
table.plans td { overflow-wrap: break-word; }
.pictures { display: flex; flex-wrap: wrap; gap: 1em; align-items: flex-start; }
figure { margin: 0; border: 1px solid #ddd; padding: .5em; max-width: 100%;
         box-sizing: border-box; }
figure svg { max-width: 100%; height: auto; display: block; }
figcaption { font-size: 12px; color: #444; margin-bottom: .3em; }
pre { white-space: pre-wrap; overflow-wrap: anywhere; }
.legend span { display: inline-block; padding: 0 .4em; margin-right: .6em; }
"""

SCRIPT = """
window.addEventListener("load", function () {
  var d = document.documentElement, b = document.body;
  b.dataset.fits = d.scrollWidth <= d.clientWidth ? "yes" : "no";
  var drawn = Array.prototype.filter.call(
    document.querySelectorAll("figure.plan-picture svg"),
    function (svg) { var r = svg.getBoundingClientRect(); return r.width > 0 && r.height > 0; });
  b.dataset.svgs = String(drawn.length);
  b.dataset.height = String(d.scrollHeight);
});
"""


def _e(text: object) -> str:
    """HTML-escaped text in which a long term may break after ``,`` and ``(``."""
    return re.sub(r"([,(])", r"\1<wbr>", html.escape(str(text)))


@dataclass
class Adopted:
    """A plan the controller adopted: its event, and what the run made of it."""

    number: int
    event: dict[str, Any]
    at: int  # the step it was adopted at
    lived: set[tuple[int, int]] = field(default_factory=set)  # its nodes the run lived
    until: tuple[int, int] | None = None  # the node at which the next plan replaced it
    disagreed: bool = False  # replaced because the world did not do what it projected
    world: list[str] = field(default_factory=list)  # what was sensed there

    def plan_dict(self) -> dict[str, Any]:
        """The plan as a SPEC §3 plan object (what hapx.render draws)."""
        e = self.event
        if e.get("strength") is None:  # a path plan: one branch, from ``from`` to the goal
            return {
                "status": "plan",
                "start": e.get("from", 0),
                "horizon": e["horizon"],
                "actions": e.get("actions", 0),
                "occurrences": e.get("occurrences", []),
                "branches": [],
                "leaves": [{"branch": 0, "goal": True}],
                "assumed": e.get("assumed", []),
            }
        return {
            "status": "plan",
            **{k: e[k] for k in ("horizon", "strength", "m_value", "exogenous", "actions")
               if k in e},
            "occurrences": e.get("occurrences", []),
            "branches": e.get("branches", []),
            "leaves": e.get("leaves", []),
        }


class RunReport:
    """Collects the events of a run (``add``) and writes the report (``html``)."""

    def __init__(self, title: str, command: str = "") -> None:
        self.title = title
        self.command = command
        self.events: list[dict[str, Any]] = []
        self.plans: list[Adopted] = []
        self.cells: dict[tuple[str, int], list[str]] = defaultdict(list)
        self.last_exec_step = -1
        self.now = 0  # the step the run is at
        self.branch = 0  # the branch the run is in (tree plans)
        self.final: dict[str, Any] | None = None
        self.plan_only: dict[str, Any] | None = None  # a report of one plan (no run)

    # -- events ----------------------------------------------------------------------
    def add(self, event: dict[str, Any]) -> None:
        """Take one event of SPEC §3 (the ``on_event`` callback of a controller)."""
        self.events.append(event)
        kind = event.get("event")
        step = event.get("step", self.now)
        if kind == "plan":
            self._adopt(event)
        elif kind == "exec":
            self.now, self.branch, self.last_exec_step = step, event["branch"], step
            self._live(step)
            note = f"branch {event['branch']}" if event["branch"] else ""
            self._cell("exec", step, _e(event["action"]), note)
        elif kind == "sensed":
            row = "sensing" if step == self.last_exec_step else "monitor"
            self.now = max(self.now, step)
            self._cell(row, step, _e(event["literal"]))
            self._world(step, event["literal"])
        elif kind == "postdicted":
            self._cell("postdicted", step, _e(event["literal"]), f"known at {self.now}")
        elif kind == "explained":
            self._cell("explained", step, _e(event["action"]), "exogenous")
        elif kind == "contradiction":
            self._cell("contradiction", step,
                       f"sensed {_e(event['literal'])}, knew {_e(event['known'])}")
            self._world(step, event["literal"])
        elif kind == "goal":
            self.now = max(self.now, step)
            self._live(step)
            which = f" {event['index']}" if "index" in event else ""
            self._cell("goal", step, f"GOAL{which} reached")
            self.final = event
        elif kind == "failed":
            self.final = event

    def _cell(self, row: str, step: int, text: str, note: str = "") -> None:
        small = f" <small>{html.escape(note)}</small>" if note else ""
        self.cells[(row, step)].append(f'<span class="e">{text}{small}</span>')

    def _live(self, step: int) -> None:
        if self.plans:
            self.plans[-1].lived.add((step, self.branch))

    def _world(self, step: int, literal: str) -> None:
        if self.plans:
            self.plans[-1].world.append(f"{literal}@{step}")

    def _adopt(self, event: dict[str, Any]) -> None:
        at = event.get("from", self.now)
        branch = event.get("branch", self.branch)
        if self.plans:
            old = self.plans[-1]
            old.until = (at, branch)
            previous = self.events[-2]["event"] if len(self.events) > 1 else None
            old.disagreed = previous != "goal"  # a new goal is no disagreement
        self.now, self.branch = at, branch
        adopted = Adopted(len(self.plans) + 1, event, at, {(at, branch)})
        self.plans.append(adopted)
        text = f'<a href="#plan-{adopted.number}">plan {adopted.number}</a>'
        self._cell("plan", at, text, f"horizon {event['horizon']}")

    # -- a plan without a run -----------------------------------------------------------
    def add_plan(self, plan: dict[str, Any]) -> None:
        """Report one plan (``plan --report``): the timeline shows it branch by branch."""
        self.plan_only = plan
        if plan.get("status") != "plan":
            self.final = Failed(f"no plan ({plan.get('status')})").to_json()
            return
        event = {"event": "plan", "from": 0, "branch": 0, "ms": plan.get("ms"),
                 **{k: v for k, v in plan.items() if k != "knowledge"}}
        self.plans.append(Adopted(1, event, 0))
        for occ in plan.get("occurrences", []):
            self.cells[(f"b{occ['branch']}", occ["step"])].append(
                f'<span class="e">{_e(occ["action"])}</span>')
        for split in plan.get("branches", []):
            self.cells[(f"b{split['child']}", split["step"])].append(
                f'<span class="e">splits from b{split["parent"]} if '
                f'{_e(split["literal"])}</span>')
        for leaf in plan.get("leaves", []):
            text = "GOAL" if leaf["goal"] else "no goal"
            self.cells[(f"b{leaf['branch']}", plan["horizon"])].append(
                f'<span class="e">{text}</span>')

    # -- output ------------------------------------------------------------------------
    def steps(self) -> int:
        """How many step columns the timeline has (0 .. last step)."""
        last = max((step for _, step in self.cells), default=0)
        for p in self.plans:
            if self.plan_only is not None:
                last = max(last, p.event["horizon"])
        return last + 1

    def html(self) -> str:
        parts = [
            "<!DOCTYPE html>",
            '<html lang="en"><head><meta charset="utf-8">',
            '<meta name="viewport" content="width=device-width, initial-scale=1">',
            f"<title>{html.escape(self.title)}</title>",
            f"<style>{STYLE}</style>",
            f"<script>{SCRIPT}</script>",
            "</head><body>",
            f"<h1>{html.escape(self.title)}</h1>",
            self._summary(),
            '<h2 id="timeline">Timeline</h2>',
            self._timeline(),
            '<h2 id="plans">Plans</h2>',
            self._plan_table(),
            '<h2 id="pictures">Plan pictures</h2>',
            '<p class="legend"><span style="border:3px solid royalblue">lived</span>'
            '<span style="background:palegreen">goal leaf</span>'
            '<span style="background:orange">world disagreed: re-planned here</span>'
            '<span style="background:mistyrose">leaf without the goal</span></p>',
            self._pictures(),
            "</body></html>",
        ]
        return "\n".join(parts) + "\n"

    def _summary(self) -> str:
        lines = []
        if self.command:
            lines.append(f'<p class="meta">command: <code>{html.escape(self.command)}</code></p>')
        f = self.final
        if f is None:
            outcome = '<span class="outcome">a plan</span>' if self.plan_only else "unfinished"
        elif f.get("event") == "goal":
            goals = sum(1 for e in self.events if e.get("event") == "goal")
            outcome = (f'<span class="outcome ok">goal reached at step {f["step"]}</span>'
                       + (f" ({goals} goals)" if goals > 1 else ""))
        else:
            outcome = f'<span class="outcome bad">failed: {_e(f.get("reason", ""))}</span>'
        counts = []
        if self.plan_only is None:
            n_exec = sum(1 for e in self.events if e.get("event") == "exec")
            ms = sum(p.event.get("ms") or 0 for p in self.plans)
            counts.append(f"{n_exec} actions executed")
            counts.append(f"{len(self.plans)} plans adopted, {ms:.0f} ms planning")
        lines.append(f'<p class="meta">{outcome}' +
                     "".join(f"; {c}" for c in counts) + "</p>")
        return "\n".join(lines)

    def _rows(self) -> list[tuple[str, str]]:
        if self.plan_only is not None:
            branches = sorted({int(r[1:]) for r, _ in self.cells if r.startswith("b")})
            return [(f"b{b}", f"branch {b}") for b in branches]
        rows = [(key, head) for key, head in ROWS if any(r == key for r, _ in self.cells)]
        if self.final is not None and self.final.get("event") == "failed":
            rows.append(("failed", "failed"))
        return rows

    def _timeline(self) -> str:
        n = self.steps()
        tables = math.ceil(n / STEPS_PER_TABLE)
        size = math.ceil(n / tables)
        rows = self._rows()
        out = []
        for first in range(0, n, size):
            steps = range(first, min(first + size, n))
            head = "".join(f"<th>{t}</th>" for t in steps)
            body = []
            for key, heading in rows:
                cells = []
                for t in steps:
                    entries = self.cells.get((key, t), [])
                    if (key == "failed" and t == steps[-1] and first + size >= n
                            and self.final is not None):
                        entries = [f'<span class="e">{_e(self.final["reason"])}</span>']
                    cells.append(f"<td>{''.join(entries)}</td>")
                body.append(f'<tr class="{key}"><th class="row">{heading}</th>'
                            + "".join(cells) + "</tr>")
            out.append(f'<table class="timeline" id="timeline-{first}">'
                       f'<thead><tr><th class="row">step</th>{head}</tr></thead>'
                       f"<tbody>{''.join(body)}</tbody></table>")
        return "\n".join(out)

    def _plan_table(self) -> str:
        if not self.plans:
            return "<p>No plan was found.</p>"
        head = ("<tr><th>plan</th><th>adopted at step</th><th>horizon</th><th>strength</th>"
                "<th>m-value</th><th>actions</th><th>exogenous</th>"
                "<th>assumes (sensing result@step)</th><th>time to find</th></tr>")
        rows = []
        for p in self.plans:
            e = p.event
            strength = "path" if e.get("strength") is None else f"{e['strength']} %"
            assumed = ", ".join(f"{a['literal']}@{a['step']}" for a in e.get("assumed", []))
            ms = "" if e.get("ms") is None else f"{e['ms']:.0f} ms"
            cells = [f'<a href="#plan-{p.number}">{p.number}</a>', p.at, e["horizon"],
                     strength, e.get("m_value", "–"), e.get("actions", "–"),
                     e.get("exogenous", "–")]
            rows.append("<tr>" + "".join(f'<td class="n">{c}</td>' for c in cells)
                        + f"<td>{_e(assumed) or '–'}</td>"
                        + f'<td class="n">{ms}</td></tr>')
        return (f'<table class="plans"><thead>{head}</thead>'
                f"<tbody>{''.join(rows)}</tbody></table>")

    def _pictures(self) -> str:
        out = ['<div class="pictures">']
        for p in self.plans:
            out.append(self._picture(p))
        out.append("</div>")
        return "\n".join(out)

    def _picture(self, p: Adopted) -> str:
        plan = p.plan_dict()
        marked, label = None, ""
        if p.disagreed and p.until is not None:
            marked = p.until
            seen = [w for w in p.world if w.endswith(f"@{marked[0]}")]
            label = "world: " + ", ".join(seen) if seen else "re-planned here"
        graph = plan_graph(plan, lived=frozenset(p.lived), marked=marked, marked_label=label,
                           id_prefix=f"p{p.number}_")
        if shutil.which("dot") is not None:
            picture = _inline_svg(graph.pipe(format="svg").decode("utf-8"))
        else:  # no Graphviz binary: the DOT source instead
            picture = f"<pre>{html.escape(graph.source)}</pre>"
        caption = f"plan {p.number}: adopted at step {p.at}, horizon {p.event['horizon']}"
        if marked is not None:
            caption += f"; replaced at step {marked[0]}"
        return (f'<figure class="plan-picture" id="plan-{p.number}">'
                f"<figcaption>{html.escape(caption)}</figcaption>{picture}</figure>")


def _inline_svg(svg: str) -> str:
    """Graphviz's SVG document as an element to put inside HTML (no XML prolog)."""
    start = svg.find("<svg")
    return svg[start:].strip()


#: The events of SPEC §3 and §5 that a saved run may hold.
EVENTS = frozenset(KINDS)


def saved_run(text: str, source: str = "<events>") -> RunReport:
    """The report of a saved run: the JSON lines of ``online --json`` (one event a
    line), or the one object of ``plan --json``.  A line that is not such an object
    raises ``translator.InputError`` with its line."""


    report = RunReport(f"hapx report: {Path(source).name}", f"hapx report {source}")
    stripped = text.strip()
    if stripped.startswith("{") and "\n{" not in stripped:  # one object: a plan, or one event
        try:
            whole = json.loads(stripped)
        except json.JSONDecodeError:
            whole = None
        if isinstance(whole, dict) and "status" in whole and "event" not in whole:
            report.add_plan(whole)
            return report
    seen = 0
    for number, line in enumerate(text.splitlines(), 1):
        if not line.strip():
            continue
        try:
            event = json.loads(line)
        except json.JSONDecodeError as err:
            raise InputError(source, number, err.colno,
                             f"expected a JSON object (an event of online --json): {err.msg}"
                             ) from None
        if not isinstance(event, dict) or event.get("event") not in EVENTS:
            raise InputError(source, number, 1, "expected an event of online --json "
                             f"(\"event\": one of {', '.join(sorted(EVENTS))})")
        report.add(event)
        seen += 1
    if not seen:
        raise InputError(source, 1, 1, "no events: expected the JSON lines of online --json "
                         "or the object of plan --json")
    return report


def write_report(report: RunReport, path: str | Path) -> Path:
    """Write the report's HTML to ``path`` (UTF-8)."""
    path = Path(path)
    path.write_text(report.html(), encoding="utf-8")
    return path



# -- the page of a sweep (hapx sweep --report, hapx.sweep) --------------------------------

#: Bars of the histogram of seconds per state: about the square root of the states,
#: within these bounds.
HISTOGRAM_BINS = (5, 30)

SWEEP_STYLE = """
table.states td.n { text-align: right; }
.histogram { max-width: 100%; height: auto; display: block; }
.histogram text { font: 11px system-ui, sans-serif; fill: #333; }
.result-goal { color: #1a7f37; }
.result-failed, .result-timeout, .result-crashed { color: #b42318; font-weight: bold; }
"""


def _bins(values: list[float]) -> tuple[float, int]:
    """The width and number of the histogram's bars over 0 .. max(values)."""
    low, high = HISTOGRAM_BINS
    count = min(high, max(low, math.ceil(math.sqrt(len(values)))))
    top = max(values, default=0.0)
    return (top / count if top > 0 else 1.0), count


def histogram_svg(records: list[dict[str, Any]], width: int = 720, height: int = 260) -> str:
    """Seconds per state as an inline SVG histogram: the states that reached the goal
    green, the others red on top of them."""
    seconds = [float(r["seconds"]) for r in records if r.get("seconds") is not None]
    step, count = _bins(seconds)
    goal, other = [0] * count, [0] * count
    for r in records:
        if r.get("seconds") is None:
            continue
        i = min(count - 1, int(float(r["seconds"]) / step))
        (goal if r["result"] == "goal" else other)[i] += 1
    tallest = max((g + o for g, o in zip(goal, other, strict=True)), default=0) or 1
    left, right, top, bottom = 44, 12, 12, 36
    w, h = width - left - right, height - top - bottom
    bar = w / count
    parts = [f'<svg class="histogram" xmlns="http://www.w3.org/2000/svg" '
             f'viewBox="0 0 {width} {height}" width="{width}" height="{height}" '
             'role="img" aria-label="histogram of seconds per state">']
    for k in range(tallest + 1):  # the count axis: a tick per state, at most ten
        if tallest > 10 and k % math.ceil(tallest / 10):
            continue
        y = top + h - h * k / tallest
        parts.append(f'<line x1="{left}" x2="{left + w}" y1="{y:.1f}" y2="{y:.1f}" '
                     'stroke="#eee"/>')
        parts.append(f'<text x="{left - 6}" y="{y + 4:.1f}" text-anchor="end">{k}</text>')
    for i in range(count):
        x = left + i * bar
        for n, below, colour, kind in ((goal[i], 0, "#4caf50", "goal"),
                                       (other[i], goal[i], "#e05252", "not goal")):
            if not n:
                continue
            y = top + h - h * (below + n) / tallest
            parts.append(f'<rect x="{x + 1:.1f}" y="{y:.1f}" width="{max(bar - 2, 1):.1f}" '
                         f'height="{h * n / tallest:.1f}" fill="{colour}">'
                         f'<title>{n} state(s), {kind}: {i * step:.2f}-{(i + 1) * step:.2f} s'
                         '</title></rect>')
    for i in range(count + 1):  # the seconds axis: the bars' edges
        if count > 10 and i % 2:
            continue
        x = left + i * bar
        parts.append(f'<text x="{x:.1f}" y="{top + h + 16}" text-anchor="middle">'
                     f'{i * step:.2f}</text>')
    parts.append(f'<line x1="{left}" x2="{left + w}" y1="{top + h}" y2="{top + h}" '
                 'stroke="#333"/>')
    parts.append(f'<text x="{left + w / 2:.1f}" y="{height - 4}" text-anchor="middle">'
                 'seconds per state</text>')
    parts.append("</svg>")
    return "\n".join(parts)


def sweep_html(records: list[dict[str, Any]], summary: dict[str, Any], title: str,
               command: str = "") -> str:
    """The HTML page of a sweep (SPEC §6): its summary, a histogram of seconds per
    state and a table of the states, self-contained like the run report."""

    def num(value: object, digits: int = 2) -> str:
        if value is None:
            return "–"
        return f"{value:.{digits}f}" if isinstance(value, float) else html.escape(str(value))

    counts = {k: sum(1 for r in records if r["result"] == k)
              for k in ("goal", "failed", "timeout", "crashed")}
    every = summary["states"] and summary["goal"] == summary["states"]
    outcome = (f'<span class="outcome {"ok" if every else "bad"}">'
               f'{summary["goal"]} of {summary["states"]} states reached the goal</span>')
    rest = ", ".join(f"{n} {k}" for k, n in counts.items() if n and k != "goal")
    lines = []
    if command:
        lines.append(f'<p class="meta">command: <code>{html.escape(command)}</code></p>')
    lines.append(f'<p class="meta">{outcome}{"; " + rest if rest else ""}; seconds per '
                 f'state: median {num(summary["median_s"])}, mean {num(summary["mean_s"])}, '
                 f'max {num(summary["max_s"])}</p>')
    rows = []
    for r in sorted(records, key=lambda r: r["state"]):
        rows.append(
            f'<tr><td class="n">{r["state"]}</td>'
            f'<td class="result-{html.escape(r["result"])}">{html.escape(r["result"])}</td>'
            f'<td class="n">{num(r.get("seconds"))}</td><td class="n">{num(r.get("steps"))}</td>'
            f'<td class="n">{num(r.get("plans"))}</td>'
            f'<td class="n">{num(r.get("peak_mb"), 0)}</td>'
            f'<td>{_e(r.get("reason", ""))}</td></tr>')
    parts = [
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8">',
        '<meta name="viewport" content="width=device-width, initial-scale=1">',
        f"<title>{html.escape(title)}</title>",
        f"<style>{STYLE}{SWEEP_STYLE}</style>",
        f"<script>{SCRIPT}</script>",
        "</head><body>",
        f"<h1>{html.escape(title)}</h1>",
        *lines,
        '<h2 id="histogram">Seconds per state</h2>',
        histogram_svg(records),
        '<h2 id="states">States</h2>',
        '<table class="states"><thead><tr><th>state</th><th>result</th><th>seconds</th>'
        "<th>steps</th><th>plans</th><th>peak RSS (MB)</th><th>reason</th></tr></thead>"
        "<tbody>",
        *rows,
        "</tbody></table>",
        "</body></html>",
    ]
    return "\n".join(parts) + "\n"


# -- a headless browser (tests, and the screenshot in docs/) ------------------------------

#: The browser's names on PATH (Debian's package ``chromium``; others' names after it).
BROWSERS = ("chromium", "chromium-browser", "google-chrome")


def browser() -> str | None:
    """The headless browser on PATH, or None."""
    return next((b for b in map(shutil.which, BROWSERS) if b is not None), None)


def _headless(page: str | Path, width: int, height: int, *args: str) -> str:
    exe = browser()
    if exe is None:
        raise RuntimeError(f"no browser on PATH (one of {', '.join(BROWSERS)})")
    with tempfile.TemporaryDirectory() as profile:
        proc = subprocess.run(
            [exe, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
             f"--user-data-dir={profile}", f"--window-size={width},{height}", *args,
             Path(page).resolve().as_uri()],
            capture_output=True, text=True, timeout=120, check=True,
        )
    return proc.stdout


def rendered_dom(page: str | Path, width: int = 1024, height: int = 768) -> str:
    """The DOM of ``page`` after loading it (scripts run) in a window ``width`` wide."""
    return _headless(page, width, height, "--dump-dom")


def screenshot(page: str | Path, png: str | Path, width: int = 1280) -> Path:
    """A PNG of the whole of ``page`` in a window ``width`` wide (its height from the
    report's ``data-height``)."""
    found = re.search(r'data-height="(\d+)"', rendered_dom(page, width))
    height = int(found.group(1)) if found else 2000
    _headless(page, width, height, f"--screenshot={Path(png).resolve()}")
    return Path(png)


if __name__ == "__main__":  # python -m hapx.report --screenshot REPORT.html SHOT.png
    if len(sys.argv) != 4 or sys.argv[1] != "--screenshot":
        sys.exit("usage: python -m hapx.report --screenshot REPORT.html SHOT.png")
    print(f"wrote {screenshot(sys.argv[2], sys.argv[3])}")

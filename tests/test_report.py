"""hapx.report: the HTML run report, read as HTML and rendered in a headless browser.

The browser is Debian's ``chromium`` (``.ci/run`` installs it when missing): a
missing browser is a failure, not a skip.
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

from hapx.report import RunReport, browser, rendered_dom

REPO = Path(__file__).resolve().parents[1]
BAALL = ["domains/baall/domain.pddl", "domains/baall/problem.pddl"]
DOOR = ["domains/door/domain.pddl", "domains/door/problem.pddl"]

#: A path controller's events (hapx.control.path_control), cut down from the door with a
#: broken opener.
PATH_RUN = [
    {"event": "sensed", "literal": "neg(open(d1))", "step": 0},  # monitoring, before acting
    {"event": "plan", "horizon": 2, "strength": None, "ms": 5.0, "actions": 2, "from": 0,
     "assumed": [{"literal": "open(d1)", "step": 1}],
     "occurrences": [{"action": "doopen(d1)", "step": 0, "branch": 0},
                     {"action": "senseopen(d1)", "step": 1, "branch": 0}]},
    {"event": "exec", "action": "doopen(d1)", "step": 0, "branch": 0},
    {"event": "exec", "action": "senseopen(d1)", "step": 1, "branch": 0},
    {"event": "sensed", "literal": "neg(open(d1))", "step": 1},  # the sensing result
    {"event": "postdicted", "literal": "ab_doopen(d1)", "step": 0},
    {"event": "contradiction", "step": 2, "literal": "open(d1)", "known": "neg(open(d1))"},
    {"event": "plan", "horizon": 3, "strength": None, "ms": 7.0, "actions": 1, "from": 2,
     "assumed": [], "occurrences": [{"action": "doopen(d1)", "step": 2, "branch": 0}]},
    {"event": "exec", "action": "doopen(d1)", "step": 2, "branch": 0},
    {"event": "explained", "action": "exoopen(d1)", "step": 1},
    {"event": "goal", "step": 3},
]

#: A tree controller's events (hapx.control.tree_control): the run follows the split into branch 1.
TREE_PLAN = {
    "event": "plan", "horizon": 3, "strength": 50, "ms": 9.0, "m_value": 0, "exogenous": 0,
    "actions": 4, "from": 0, "branch": 0,
    "occurrences": [{"action": "doopen(d1)", "step": 0, "branch": 0},
                    {"action": "senseopen(d1)", "step": 1, "branch": 0},
                    {"action": "doopen(d1)", "step": 2, "branch": 1}],
    "branches": [{"step": 1, "parent": 0, "child": 1, "literal": "neg(open(d1))"}],
    "leaves": [{"branch": 0, "goal": True}, {"branch": 1, "goal": False}],
}
TREE_RUN = [
    TREE_PLAN,
    {"event": "exec", "action": "doopen(d1)", "step": 0, "branch": 0},
    {"event": "exec", "action": "senseopen(d1)", "step": 1, "branch": 0},
    {"event": "sensed", "literal": "neg(open(d1))", "step": 1},
    {"event": "exec", "action": "doopen(d1)", "step": 2, "branch": 1},
    {"event": "failed", "reason": "horizon 3 reached without the goal"},
]


def report_of(events: list[dict]) -> str:
    report = RunReport("test run")
    for event in events:
        report.add(event)
    return report.html()


def row(page: str, key: str) -> list[str]:
    """The cells of one timeline row (its text, tags removed), by step."""
    found = re.search(rf'<tr class="{key}"><th class="row">[^<]*</th>(.*?)</tr>', page)
    assert found, f"no timeline row {key}"
    cells = re.findall(r"<td>(.*?)</td>", found.group(1))
    return [re.sub(r"<[^>]+>", "", c) for c in cells]


def svg_element(page: str, element_id: str) -> str:
    found = re.search(rf'<g id="{re.escape(element_id)}" class="(node|edge)">(.*?)</g>', page,
                      re.S)
    assert found, f"no SVG element {element_id}"
    return found.group(2)


def test_the_timeline_puts_every_event_at_its_step() -> None:
    page = report_of(PATH_RUN)
    assert row(page, "exec") == ["doopen(d1)", "senseopen(d1)", "doopen(d1)", ""]
    # sensed after an exec of its step: a sensing result; before acting: monitoring
    assert row(page, "sensing") == ["", "neg(open(d1))", "", ""]
    assert row(page, "monitor") == ["neg(open(d1))", "", "", ""]
    assert row(page, "postdicted") == ["ab_doopen(d1) known at 1", "", "", ""]
    assert row(page, "explained") == ["", "exoopen(d1) exogenous", "", ""]
    assert row(page, "contradiction") == ["", "", "sensed open(d1), knew neg(open(d1))", ""]
    assert row(page, "goal") == ["", "", "", "GOAL reached"]
    assert row(page, "plan") == ["plan 1 horizon 2", "", "plan 2 horizon 3", ""]
    assert "goal reached at step 3" in page
    assert '<tr class="failed">' not in page


def test_a_path_plan_picture_marks_the_lived_path_and_the_disagreement() -> None:
    page = report_of(PATH_RUN)
    assert page.count('<figure class="plan-picture"') == 2
    # plan 1 lived steps 0 and 1; the world disagreed at step 2 (where plan 2 starts)
    for node in ("p1_s0b0", "p1_s1b0"):
        assert 'stroke="#3a5fcd"' in svg_element(page, node)  # royalblue3
    marked = svg_element(page, "p1_s2b0_leaf")
    assert 'stroke="#cd6600"' in marked  # darkorange3
    assert "world: open(d1)@2" in marked
    assert "assume open(d1)" in page  # the assumed sensing result on its edge
    # plan 2 was not replaced: no orange node, its goal leaf green and lived
    goal = svg_element(page, "p2_s3b0_leaf")
    assert 'fill="palegreen"' in goal and "GOAL" in goal
    assert "#cd6600" not in page.split('id="plan-2"')[1]


def test_a_tree_plan_picture_follows_the_branch_the_run_took() -> None:
    page = report_of(TREE_RUN)
    for node in ("p1_s0b0", "p1_s1b0", "p1_s2b1"):
        assert 'stroke="#3a5fcd"' in svg_element(page, node)
    assert 'stroke="#3a5fcd"' not in svg_element(page, "p1_s3b0_leaf")  # not lived
    assert 'fill="palegreen"' in svg_element(page, "p1_s3b0_leaf")
    assert 'fill="mistyrose"' in svg_element(page, "p1_s3b1_leaf")
    assert row(page, "exec")[2] == "doopen(d1) branch 1"
    assert "failed: horizon 3 reached without the goal" in page
    assert row(page, "failed")[-1] == "horizon 3 reached without the goal"
    plans = re.search(r'<table class="plans">.*?</table>', page, re.S).group(0)
    assert "<td class=\"n\">50 %</td>" in plans


def test_a_long_run_is_cut_into_tables_that_fit() -> None:
    events = [{"event": "exec", "action": f"a{t}", "step": t, "branch": 0} for t in range(40)]
    page = report_of([{**PATH_RUN[1], "horizon": 41, "occurrences": []}, *events])
    tables = re.findall(r'<table class="timeline" id="timeline-(\d+)">', page)
    assert tables == ["0", "14", "28"]  # 40 steps: three tables of at most 16
    assert all(f"<th>{t}</th>" in page for t in range(40))


def run_cli(*args: str, cwd: Path = REPO) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, str(REPO / "tools/run.py"), *args], cwd=cwd,
                          capture_output=True, text=True, timeout=120)


@pytest.fixture(scope="module")
def case_study(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, list[str]]:
    out = tmp_path_factory.mktemp("report") / "run.html"
    proc = run_cli("online", *BAALL, "--world", "domains/baall/world.lp", "--concurrency", "1",
                   "--json", "--report", str(out))
    assert proc.returncode == 0, proc.stderr
    return out, proc.stdout.splitlines()


def test_the_report_is_self_contained(case_study: tuple[Path, list[str]]) -> None:
    page = case_study[0].read_text()
    assert re.search(r"<(link|img|iframe)\b", page) is None
    assert re.search(r'\b(src|href)="(?!#)', page) is None  # only links inside the page
    assert "@import" not in page and "url(" not in page
    assert page.count("<svg") == 3


def test_the_case_study_report_renders_in_a_browser(case_study: tuple[Path, list[str]]) -> None:
    assert browser() is not None, "no headless browser: install Debian's chromium (.ci/run does)"
    path, lines = case_study
    plans = sum('"event": "plan"' in line for line in lines)
    assert plans == 3
    for width in (1024, 1280):
        dom = rendered_dom(path, width)
        body = re.search(r"<body[^>]*>", dom).group(0)
        assert 'data-fits="yes"' in body, (width, body)  # no horizontal scrolling
        assert f'data-svgs="{plans}"' in body, body  # every plan picture is an SVG
    for n in range(1, plans + 1):
        assert f'<g id="p{n}_graph" class="graph"' in dom
    assert dom.count('<table class="timeline"') == 1  # 14 steps: one table
    assert row(dom, "goal")[13] == "GOAL reached"
    assert row(dom, "explained")[7] == "exoclosed(d3) exogenous"
    # each abnormality at the step it held (step 0: none of them changes), with the
    # step at which the chair came to know it
    assert row(dom, "postdicted")[0] == "".join(
        f"{lit} known at {at}" for lit, at in [
            ("ab_doopen(d1)", 2), ("neg(ab_doopen(d2))", 4), ("neg(ab_doopen(d3))", 8),
            ("neg(ab_doopen(d4))", 12)])


def test_a_plan_report_shows_the_tree_by_branch(tmp_path: Path) -> None:
    assert browser() is not None, "no headless browser: install Debian's chromium (.ci/run does)"
    out = tmp_path / "plan.html"
    proc = run_cli("plan", *DOOR, "-q", "--report", str(out))
    assert proc.returncode == 0, proc.stderr
    dom = rendered_dom(out)
    assert 'data-fits="yes"' in dom and 'data-svgs="1"' in dom
    assert row(dom, "b0") == ["doopen(d1)", "senseopen(d1)", "GOAL"]
    assert row(dom, "b1") == ["", "splits from b0 if neg(open(d1))", "no goal"]
    assert 'fill="palegreen"' in svg_element(dom, "p1_s2b0_leaf")


def test_an_unwritable_report_is_a_clean_error(tmp_path: Path) -> None:
    proc = run_cli("plan", *DOOR, "-q", "--report", str(tmp_path / "no" / "such" / "r.html"))
    assert proc.returncode == 2, proc.stderr
    assert "cannot write the report" in proc.stderr and "Traceback" not in proc.stderr


# -- reports from saved runs (SPEC §6: hapx report EVENTS.jsonl -o REPORT.html) ----------


def _same_report(live: Path, saved: Path) -> None:
    """The two reports differ only in their title and command line."""
    def body(page: str) -> str:
        return re.sub(r'<h1>.*?</h1>|<p class="meta">command: .*?</p>|<title>.*?</title>', "",
                      page, flags=re.S)
    assert body(live.read_text()) == body(saved.read_text())


def test_a_saved_run_gives_the_report_that_report_writes(
        case_study: tuple[Path, list[str]], tmp_path: Path) -> None:
    """The case study's --json lines saved, then turned into a report: the same page as
    --report wrote during the run, and it renders in the browser."""
    live, lines = case_study
    saved = tmp_path / "run.jsonl"
    saved.write_text("\n".join(lines) + "\n")
    out = tmp_path / "saved.html"
    proc = run_cli("report", str(saved), "-o", str(out))
    assert proc.returncode == 0, proc.stderr
    _same_report(live, out)
    dom = rendered_dom(out, 1024)
    body = re.search(r"<body[^>]*>", dom).group(0)
    assert 'data-fits="yes"' in body and 'data-svgs="3"' in body, body
    assert row(dom, "goal")[13] == "GOAL reached"


def test_a_tree_run_report_renders_in_a_browser(tmp_path: Path) -> None:
    """A --tree run (the tree controller: plans with branches), saved and reported."""
    assert browser() is not None, "no headless browser: install Debian's chromium (.ci/run does)"
    proc = run_cli("online", *BAALL, "--world", "domains/baall/world.lp", "--concurrency", "1",
                   "--tree", "--json", "--report", str(tmp_path / "live.html"))
    assert proc.returncode == 0, proc.stderr
    plans = sum('"event": "plan"' in line for line in proc.stdout.splitlines())
    assert plans >= 2
    saved = tmp_path / "tree.jsonl"
    saved.write_text(proc.stdout)
    out = tmp_path / "tree.html"
    assert run_cli("report", str(saved), "-o", str(out)).returncode == 0
    _same_report(tmp_path / "live.html", out)
    for width in (1024, 1280):
        dom = rendered_dom(out, width)
        body = re.search(r"<body[^>]*>", dom).group(0)
        assert 'data-fits="yes"' in body, (width, body)
        assert f'data-svgs="{plans}"' in body, body
    assert row(dom, "explained")[7] == "exoclosed(d3) exogenous"


def test_a_saved_plan_gives_the_plan_report(tmp_path: Path) -> None:
    proc = run_cli("plan", *DOOR, "-q", "--json")
    assert proc.returncode == 0, proc.stderr
    saved = tmp_path / "plan.json"
    saved.write_text(proc.stdout)
    out = tmp_path / "plan.html"
    assert run_cli("report", str(saved), "-o", str(out)).returncode == 0
    dom = rendered_dom(out)
    assert 'data-fits="yes"' in dom and 'data-svgs="1"' in dom
    assert row(dom, "b0") == ["doopen(d1)", "senseopen(d1)", "GOAL"]


@pytest.mark.parametrize(("text", "where"), [
    ('{"event": "exec", "action": "a", "step": 0, "branch": 0}\nnot json\n', ":2:"),
    ('{"event": "dance", "step": 0}\n', ":1:1: error: expected an event"),
    ('[1, 2]\n', ":1:1: error: expected an event"),
    ("\n\n", ":1:1: error: no events"),
])
def test_a_bad_saved_run_is_a_clean_error(tmp_path: Path, text: str, where: str) -> None:
    saved = tmp_path / "bad.jsonl"
    saved.write_text(text)
    proc = run_cli("report", str(saved), "-o", str(tmp_path / "r.html"))
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.startswith(f"{saved}{where}"), proc.stderr
    assert "Traceback" not in proc.stderr

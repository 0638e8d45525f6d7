"""Fuzzing the readers of input files: the translator (domain, problem) and the world
files (ASP facts, CLG hidden states).  Whatever the bytes, the answer is a result or
an ``InputError`` naming file, line and column (exit status 2 on the command line),
never another exception, never a traceback.

Inputs: random bytes, and mutations (deletions, insertions of PDDL/ASP tokens,
duplications) of the real domains of domains/ and of the benchmarks.
"""

from __future__ import annotations

import re
import subprocess
import sys
import tempfile
from collections import Counter
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hapx.api import translate
from hapx.planning.explain import read_narrative
from hapx.worlds.simulated import load_world
from tests.conftest import contingent_dir
from translator import InputError, translate_files, translate_text

ROOT = Path(__file__).resolve().parents[1]
BENCH = contingent_dir()
RUN = ROOT / "tools" / "run.py"

FUZZ = settings(max_examples=150, derandomize=True, deadline=None, database=None,
                suppress_health_check=[HealthCheck.too_slow])

#: (domain, problem) texts: every domain of domains/ and the benchmarks small enough to
#: translate in milliseconds (doors15 and wumpus10 are the same families, larger).
PAIRS = [
    ((d.read_text(), d.with_name("problem.pddl").read_text()))
    for d in sorted(ROOT.glob("domains/*/domain.pddl"))
    + [BENCH / n / "domain.pddl" for n in ("blocks2", "blocks3", "colorballs2-2", "doors5",
                                           "localize5", "medpks010", "unix1", "wumpus05")]
]

TOKENS = ["(", ")", " ", "\n", "and", "not", "when", "oneof", "or", "unknown", ":effect",
          ":precondition", ":parameters", ":observe", ":monitor", ":action", ":exogenous",
          ":hidden", ":duration", ":init", ":goal", ":types", ":constants", ":predicates",
          ":requirements", ":contingent", "(:deadline", "(:maintain", "weak", "strong",
          "define", "(domain", "(problem", "?x", "?d", "-", "object", "either", "forall",
          "mon_", "ab_", "neg", "0", "-1", "1.5", "99999999999", "()", "(and)", "(not",
          ";", "%", '"', "\x00", "\x7f", "é", "\ufeff", "1x", "a-b", "A_B", "true(", ").",
          "happens(", "took(", ",", ".", ":-", "#show", "%*", "*%", "(:hidden (open d1))"]

@st.composite
def mutated(draw: st.DrawFn, text: str) -> str:
    for _ in range(draw(st.integers(1, 4))):
        i = draw(st.integers(0, len(text)))
        j = min(len(text), i + draw(st.integers(0, 40)))
        op = draw(st.sampled_from(["delete", "insert", "duplicate", "char"]))
        if op == "delete":
            text = text[:i] + text[j:]
        elif op == "insert":
            text = text[:i] + draw(st.sampled_from(TOKENS)) + text[i:]
        elif op == "duplicate":
            text = text[:j] + text[i:j] + text[j:]
        else:
            text = text[:i] + draw(st.characters(max_codepoint=0x2FF)) + text[i:]
    return text


def judged(call, file: str, text: str, seen: Counter) -> None:
    """``call()`` succeeds or raises an InputError at a place in ``file``'s ``text``;
    ``seen`` counts which."""
    try:
        call()
    except InputError as err:
        seen["error"] += 1
        message = str(err)
        assert re.match(rf"{re.escape(err.file)}:\d+:\d+: error: \S", message), message
        if err.file == file:
            assert 1 <= err.line <= text.count("\n") + 2 and err.column >= 1, message
    else:
        seen["ok"] += 1


def test_mutated_domains_and_problems() -> None:
    """Both outcomes happened many times: mutated texts that still read, and errors."""
    seen: Counter[str] = Counter()

    @FUZZ
    @given(data=st.data())
    def prop(data: st.DataObject) -> None:
        domain, problem = data.draw(st.sampled_from(PAIRS))
        if data.draw(st.booleans()):
            domain = data.draw(mutated(domain))
        else:
            problem = data.draw(mutated(problem))
        judged(lambda: translate_text(domain, problem), "problem.pddl", problem, seen)

    prop()
    assert seen["ok"] >= 20 and seen["error"] >= 50, seen


def test_random_bytes_as_input_files() -> None:
    """Errors, each at its place (random bytes make no domain or problem that reads)."""
    seen: Counter[str] = Counter()

    @FUZZ
    @given(raw=st.binary(max_size=300), which=st.sampled_from(["domain", "problem"]))
    def prop(raw: bytes, which: str) -> None:
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / f"{which}.pddl"
            path.write_bytes(raw)
            door = ROOT / "domains" / "door"
            domain = path if which == "domain" else door / "domain.pddl"
            problem = path if which == "problem" else door / "problem.pddl"
            text = raw.decode("utf-8", "replace")
            judged(lambda: translate_files(domain, problem), str(path), text, seen)

    prop()
    assert seen["error"] >= 100, seen


DOORS5 = (str(BENCH / "doors5" / "domain.pddl"), str(BENCH / "doors5" / "problem.pddl"))
BAALL = ("domains/baall/domain.pddl", "domains/baall/problem.pddl")
WORLDS = [
    (BAALL, "world.lp", (ROOT / "domains/baall/world.lp").read_text()),
    (BAALL, "world.lp", (ROOT / "domains/baall/world_ok.lp").read_text() + "took(move(corridor,"
     "bedroom),3,2).\n"),
    (DOORS5, "hidden.pddl", (ROOT / "tests/data/clg/doors5_hidden.pddl").read_text()),
    (DOORS5, "world.pddl", Path(DOORS5[1]).read_text()[:-3] + "(:hidden (opened p2-2) "
     "(opened p4-4)))\n"),
]
FACTS = {files: translate(*files) for files in (BAALL, DOORS5)}


def test_mutated_and_random_world_files() -> None:
    """Both outcomes happened: world files that still read, and many errors."""
    seen: Counter[str] = Counter()

    @FUZZ
    @given(data=st.data())
    def prop(data: st.DataObject) -> None:
        files, name, text = data.draw(st.sampled_from(WORLDS))
        raw = (data.draw(st.binary(max_size=200)) if data.draw(st.integers(0, 9)) == 0
               else data.draw(mutated(text)).encode("utf-8", "surrogatepass"))
        state = data.draw(st.sampled_from([None, None, 1, 2, 4]))
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / name
            path.write_bytes(raw)
            judged(lambda: load_world(FACTS[files], path, domain=files[0], problem=files[1],
                                      state=state),
                   str(path), raw.decode("utf-8", "replace"), seen)

    prop()
    assert seen["ok"] >= 10 and seen["error"] >= 100, seen


def test_a_world_file_beyond_ascii_is_an_error_not_an_abort(tmp_path) -> None:
    """Regression (found by the fuzzer): clingo 5.8 aborts the process ("PANIC:
    exception in nothrow scope") when its parse message quotes a cut UTF-8 character;
    the reader refuses such a character first, and keeps it in comments."""
    world = tmp_path / "world.lp"
    world.write_text("true(at(bedroom)).\ntrue(é(.\n")
    try:
        load_world(FACTS[BAALL], world)
    except InputError as err:
        assert (err.line, err.column) == (2, 6) and "'é' is not ASCII" in err.message
    else:
        raise AssertionError("no error")
    world.write_text("% café au lait\ntrue(at(bedroom)). % é\n")
    assert load_world(FACTS[BAALL], world).state(0) == {"at(bedroom)"}
    narrative = tmp_path / "narrative.lp"
    narrative.write_text("exec(é(.\n")
    proc = subprocess.run([sys.executable, str(RUN), "explain", *BAALL, "--narrative",
                           str(narrative)], capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr and "PANIC" not in proc.stderr
    assert f"{narrative}:1:6: error: character 'é' is not ASCII" in proc.stderr


def test_cli_bad_files_exit_2_with_file_line_and_column(tmp_path) -> None:
    """A few inputs of the kinds above, through the command line: exit status 2, the
    place in the message, no traceback."""
    binary = tmp_path / "binary.pddl"
    binary.write_bytes(b"(define (domain x)\n\xff\xfe\x00")
    cut = tmp_path / "cut.pddl"
    cut.write_text(PAIRS[-1][0][:300])  # wumpus05's domain, cut short
    world = tmp_path / "world.lp"
    world.write_text("true(at(bedroom)).\ntrue(at(é)).\n")
    hidden = tmp_path / "hidden.pddl"
    hidden.write_text("(:hidden (opened p2-1) (opened p4-1)\n")
    for args, where in [
        (["translate", str(binary), "domains/door/problem.pddl"], f"{binary}:2:1"),
        (["translate", str(cut), *DOORS5[1:]], f"{cut}:"),
        (["online", *BAALL, "--world", str(world)], f"{world}:2:9"),
        (["online", *DOORS5, "--world", str(hidden)], f"{hidden}:1:1"),
    ]:
        proc = subprocess.run([sys.executable, str(RUN), *args], capture_output=True,
                              text=True, cwd=ROOT)
        assert proc.returncode == 2, (args, proc.stderr)
        assert proc.stderr.startswith(where), (args, proc.stderr)
        assert re.match(r"\S+:\d+:\d+: error: ", proc.stderr), proc.stderr
        assert "Traceback" not in proc.stderr


NARRATIVE = (ROOT / "domains/baall/narrative.lp").read_text()


def test_mutated_narratives() -> None:
    """Both outcomes happened many times: narratives that still read, and errors."""
    seen: Counter[str] = Counter()

    @FUZZ
    @given(text=mutated(NARRATIVE))
    def prop(text: str) -> None:
        judged(lambda: read_narrative(text, "narrative.lp"), "narrative.lp", text, seen)

    prop()
    assert seen["ok"] >= 20 and seen["error"] >= 50, seen


def test_a_narrative_fact_of_another_predicate_is_an_error_not_a_crash() -> None:
    """Regression (found by the fuzzer): an InputError raised inside clingo's parse
    callback came out as a TypeError (clingo re-creates the exception from its
    message); the statements are checked after the parse now."""
    try:
        read_narrative("exec(a,0,0).\nfoo(1).\n", "narrative.lp")
    except InputError as err:
        assert (err.line, err.column) == (2, 1) and "unknown narrative fact foo/1" in str(err)
    else:
        raise AssertionError("no error")


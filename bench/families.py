"""Scalable problem families for the benchmark (bench/run.py).

* ``flat(n)``: the wheelchair domain of ``domains/baall`` (copied unchanged) in a flat
  of rooms ``r0 .. rn`` in a row, door ``di`` between ``r(i-1)`` and ``ri``, and a detour
  around the first door: door ``e1`` from ``r0`` to room ``x``, a passage from ``x`` to
  ``r1``.  Paul starts in ``r0`` and wants to reach ``rn`` (weak goal).  The world file
  breaks ``d1``, the first door on the short route.
* ``doors(n)``: the contingent ``doors`` domain of the benchmarks (copied unchanged) on a
  grid of ``n`` columns and 3 rows: rows 1 and 3 are open, row 2 is a wall with exactly
  one open door (``oneof``).  Start and goal are in the middle column of rows 1 and 3;
  a strong plan has ``n`` leaves (one per door position), so it needs ``n - 1`` branch ids
  besides the root.
* ``clg_doors(n)``: the CLG family ``doors-n`` itself (the shared doors5 and doors15):
  an ``n`` by ``n`` grid (``n`` odd), every odd row open, every even row a wall with
  exactly one open door (``oneof``); from the middle of row 1 to the middle of row ``n``.
  ``clg_doors_hidden_text(n, count)`` writes hidden states of it (``hapx sweep --world``).
  ``tests/test_families.py`` checks that it gives the shared instances' facts.
* ``clg_wumpus(n)``: the CLG family ``wumpus-n`` (the shared wumpus05 and wumpus10): an
  ``n`` by ``n`` grid from ``p1-1`` to the gold at ``pn-n``; on each anti-diagonal pair
  ``p(i)-(i+1)``, ``p(i+1)-i`` (i = 2 .. n-1) exactly one cell is safe, the other holds
  the wumpus or a pit; stench and breeze tell of them in the cells beside them.  The
  domain lists the grid as constants, so it is written too.
* ``clg_medpks(n)``: the CLG family ``medicalPKS-n`` (the shared medpks010): one of the
  illnesses ``i0 .. in`` (``oneof``), a stain that shows illness ``ik`` as stain ``sk``,
  and a medicine per illness that cures it into ``i0``; the goal is ``i0``, alive.
* ``clg_localize(n)``, ``clg_colorballs(n, m)``, ``clg_unix(n)``: the CLG families
  ``localize-n`` (the shared localize5), ``colorballs-n-m`` (colorballs2-2) and
  ``unix-n`` (unix1); ``clg_ebtcs(n)``, ``clg_elog(n)``, ``clg_clog(n)``: bomb in the
  toilet with clogging and sensing, and the two logistics variants, which have no
  shared instance (their docstrings say which definition they follow).

Each function writes ``domain.pddl`` and ``problem.pddl`` (and ``world.lp`` for the flat)
into a directory and returns their paths.  The CLG generators also write ``hidden.pddl``:
true initial states in the CLG style, ``(define (problem NAME) (:hidden LITERAL...) ...)``,
which ``hapx online D P --world hidden.pddl --state N`` reads (SPEC §5).  Each family's
``*_hidden`` function gives the :class:`Hidden` space of its states, to count, enumerate
or sample them; the file holds up to ``HIDDEN_STATES`` of them in a seeded random order,
so that its first few states are a sample, not the first corner of the space.
"""

from __future__ import annotations

import itertools
import random
import shutil
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BAALL_DOMAIN = ROOT / "domains" / "baall" / "domain.pddl"
CONTINGENT = ROOT.parent / "shared" / "benchmarks" / "contingent"  # ../shared, as in the brief
DOORS_DOMAIN = CONTINGENT / "doors5" / "domain.pddl"
WUMPUS_DOMAIN = CONTINGENT / "wumpus05" / "domain.pddl"
COLORBALLS_DOMAIN = CONTINGENT / "colorballs2-2" / "domain.pddl"
UNIX_DOMAIN = CONTINGENT / "unix1" / "domain.pddl"
HIDDEN_STATES = 100  # hidden states a generated hidden.pddl holds at most


def _both(pred: str, a: str, b: str) -> str:
    return f"({pred} {a} {b}) ({pred} {b} {a})"


def flat_problem(n: int) -> str:
    rooms = [f"r{i}" for i in range(n + 1)] + ["x"]
    doors = [f"d{i}" for i in range(1, n + 1)] + ["e1"]
    links = [(f"d{i}", f"r{i - 1}", f"r{i}") for i in range(1, n + 1)] + [("e1", "r0", "x")]
    init = []
    for d, a, b in links:
        init.append(f"{_both('connects ' + d, a, b)} (beside {d} {a}) (beside {d} {b})")
    init.append(_both("passage", "x", "r1"))
    init.append("(at r0) " + " ".join(f"(not (at {r}))" for r in rooms if r != "r0"))
    init.append(" ".join(f"(not (open {d})) (not (mon_open {d}))" for d in doors))
    body = "\n     ".join(init)
    return (
        f"(define (problem flat-{n}) (:domain baall)\n"
        f"  (:objects {' '.join(rooms)} - room\n            {' '.join(doors)} - door)\n"
        f"  (:init\n     {body})\n"
        f"  (:goal weak (at r{n})))\n"
    )


def doors_problem(n: int) -> str:
    cols = range(1, n + 1)
    cells = [f"p{r}-{c}" for r in (1, 2, 3) for c in cols]
    adj = [_both("adj", f"p{r}-{c}", f"p{r + 1}-{c}") for r in (1, 2) for c in cols]
    adj += [_both("adj", f"p{r}-{c}", f"p{r}-{c + 1}") for r in (1, 2, 3) for c in cols[:-1]]
    mid = (n + 1) // 2
    opened = [f"(opened p{r}-{c})" for r in (1, 3) for c in cols]
    oneof = "(oneof " + " ".join(f"(opened p2-{c})" for c in cols) + ")"
    init = "\n     ".join([f"(at p1-{mid})", *adj, *opened, oneof])
    return (
        f"(define (problem doors-{n}) (:domain doors)\n"
        f"  (:objects {' '.join(cells)} - pos)\n"
        f"  (:init (and\n     {init}))\n"
        f"  (:goal (and (at p3-{mid}))))\n"
    )


def clg_doors_problem(n: int) -> str:
    """The problem ``doors-n`` of the CLG benchmarks (see the module text)."""
    if n < 3 or n % 2 == 0:
        raise ValueError(f"doors-{n}: the family has odd sizes from 3 on")
    rows = cols = range(1, n + 1)
    cells = [f"p{r}-{c}" for r in rows for c in cols]
    adj = [_both("adj", f"p{r}-{c}", f"p{r + 1}-{c}") for r in rows[:-1] for c in cols]
    adj += [_both("adj", f"p{r}-{c}", f"p{r}-{c + 1}") for r in rows for c in cols[:-1]]
    mid = (n + 1) // 2
    doors = []
    for r in rows:
        row = " ".join(f"(opened p{r}-{c})" for c in cols)
        doors.append(row if r % 2 else f"(oneof {row})")
    init = "\n     ".join([f"(at p1-{mid})", *adj, *doors])
    return (
        f"(define (problem doors-{n}) (:domain doors)\n"
        f"  (:objects {' '.join(cells)} - pos)\n"
        f"  (:init (and\n     {init}))\n"
        f"  (:goal (and (at p{n}-{mid}))))\n"
    )


def clg_doors_hidden_text(n: int, count: int) -> str:
    """``count`` hidden states of ``doors-n`` in the CLG style, one ``(:hidden ...)``
    clause a line: the open door of each wall (the even rows).  State i (from 0) opens
    column ``(i // n**j) % n + 1`` of the j-th wall, so the first ``n**walls`` states
    are every combination once, and more states go round them again."""
    if n < 3 or n % 2 == 0:
        raise ValueError(f"doors-{n}: the family has odd sizes from 3 on")
    walls = range(2, n + 1, 2)
    lines = []
    for i in range(count):
        doors = " ".join(f"(opened p{r}-{(i // n ** j) % n + 1})" for j, r in enumerate(walls))
        lines.append(f"(:hidden {doors})\n")
    return "".join(lines)

def _write(out: Path, domain: Path, problem: str, world: str | None = None) -> dict[str, str]:
    out.mkdir(parents=True, exist_ok=True)
    paths = {"domain": str(out / "domain.pddl"), "problem": str(out / "problem.pddl")}
    shutil.copyfile(domain, paths["domain"])
    Path(paths["problem"]).write_text(problem, encoding="utf-8")
    if world is not None:
        paths["world"] = str(out / "world.lp")
        Path(paths["world"]).write_text(world, encoding="utf-8")
    return paths


def flat(n: int, out: Path) -> dict[str, str]:
    world = "% the first door on the short route is broken\ntrue(at(r0)).\ntrue(ab_doopen(d1)).\n"
    return _write(out, BAALL_DOMAIN, flat_problem(n), world)


def doors(n: int, out: Path) -> dict[str, str]:
    return _write(out, DOORS_DOMAIN, doors_problem(n))


def clg_doors(n: int, out: Path) -> dict[str, str]:
    return _write_clg(out, DOORS_DOMAIN, clg_doors_problem(n), clg_doors_hidden(n))


def _grid(n: int) -> list[tuple[int, int]]:
    return [(r, c) for r in range(1, n + 1) for c in range(1, n + 1)]


def _cell(r: int, c: int) -> str:
    return f"p{r}-{c}"


def clg_wumpus_domain(n: int) -> str:
    """wumpus05's domain with the grid of size ``n`` as its constants."""
    text = WUMPUS_DOMAIN.read_text()
    start = text.index("(:constants")
    end = text.index(")", start) + 1
    cells = "\n    ".join(_cell(r, c) for r, c in _grid(n))
    return text[:start] + f"(:constants\n    {cells}\n     - pos\n   )" + text[end:]


def clg_wumpus_problem(n: int) -> str:
    """The problem ``wumpus-n`` of the CLG benchmarks (see the module text)."""
    if n < 3:
        raise ValueError(f"wumpus-{n}: the family has sizes from 3 on")
    grid = _grid(n)

    def beside(r: int, c: int) -> list[tuple[int, int]]:
        return [(r + dr, c + dc) for dr, dc in ((1, 0), (-1, 0), (0, 1), (0, -1))
                if 1 <= r + dr <= n and 1 <= c + dc <= n]

    pairs = [((i, i + 1), (i + 1, i)) for i in range(2, n)]
    unsure = {cell for pair in pairs for cell in pair}
    init = [f"(at {_cell(1, 1)})", "(alive)"]
    init += [_both("adj", _cell(r, c), _cell(r2, c2))
             for r, c in grid for r2, c2 in beside(r, c) if (r2, c2) > (r, c)]
    init.append(f"(gold-at {_cell(n, n)})")
    init += [f"(safe {_cell(*cell)})" for cell in grid if cell not in unsure]
    init += [f"(oneof (safe {_cell(*a)}) (safe {_cell(*b)}))" for a, b in pairs]
    for cell in sorted(unsure):
        x = _cell(*cell)
        init += [f"(or (not (safe {x})) (not (wumpus-at {x})))",
                 f"(or (not (safe {x})) (not (pit-at {x})))",
                 f"(or (safe {x}) (wumpus-at {x}) (pit-at {x}))"]
    for sense, danger in (("stench", "wumpus-at"), ("breeze", "pit-at")):
        for cell in grid:
            near = [u for u in beside(*cell) if u in unsure]
            if cell in unsure or not near:
                continue
            x = _cell(*cell)
            init.append(f"(or (not ({sense} {x})) "
                        + " ".join(f"({danger} {_cell(*u)})" for u in near) + ")")
            init += [f"(or ({sense} {x}) (not ({danger} {_cell(*u)})))" for u in near]
    body = "\n     ".join(init)
    return (f"(define (problem wumpus-{n}) (:domain wumpus)\n"
            f"  (:init (and\n     {body}))\n"
            "  (:goal (and (got-the-treasure) (alive))))\n")


def clg_wumpus(n: int, out: Path) -> dict[str, str]:
    out.mkdir(parents=True, exist_ok=True)
    paths = {"domain": str(out / "domain.pddl"), "problem": str(out / "problem.pddl")}
    Path(paths["domain"]).write_text(clg_wumpus_domain(n), encoding="utf-8")
    Path(paths["problem"]).write_text(clg_wumpus_problem(n), encoding="utf-8")
    paths["hidden"] = write_hidden(out, clg_wumpus_hidden(n))
    return paths


def clg_medpks_domain(n: int) -> str:
    """The domain ``medicalPKS-n`` of the CLG benchmarks (see the module text)."""
    ill = " ".join(f"i{k}" for k in range(n + 1))
    stains = " ".join(f"s{k}" for k in range(n + 1))
    medicate = "\n".join(
        f"(:action medicate{k} :precondition (and (ndead) (ill i{k}))"
        f" :effect (when (ill i{k}) (ill i0)))" for k in range(1, n + 1))
    shows = "\n  ".join(f"(when (ill i{k}) (stain s{k}))" for k in range(1, n + 1))
    return (f"(define (domain medicalPKS{n})\n(:requirements :contingent)\n"
            f"(:constants {ill} - ILLNESS\n{stains} - STAIN)\n"
            "(:predicates (ndead) (stained) (stain ?i - STAIN) (ill ?i - ILLNESS))\n"
            "(:action inspect-stain :parameters (?i - STAIN)\n"
            "   :precondition (and (ndead) (stained)) :observe (stain ?i))\n"
            f"{medicate}\n"
            "(:action stain :parameters () :precondition (ndead)\n"
            f" :effect (and (stained)\n  {shows})))\n")


def clg_medpks_problem(n: int) -> str:
    ill = " ".join(f"(ill i{k})" for k in range(n + 1))
    return (f"(define (problem medicalPKS{n}) (:domain medicalPKS{n})\n"
            f" (:init (stain s0) (ndead) (oneof {ill}))\n"
            " (:goal (and (ill i0) (ndead))))\n")


def clg_medpks(n: int, out: Path) -> dict[str, str]:
    if n < 1:
        raise ValueError(f"medpks-{n}: the family has sizes from 1 on")
    out.mkdir(parents=True, exist_ok=True)
    paths = {"domain": str(out / "domain.pddl"), "problem": str(out / "problem.pddl")}
    Path(paths["domain"]).write_text(clg_medpks_domain(n), encoding="utf-8")
    Path(paths["problem"]).write_text(clg_medpks_problem(n), encoding="utf-8")
    paths["hidden"] = write_hidden(out, clg_medpks_hidden(n))
    return paths


# -- hidden states ---------------------------------------------------------------------

Literals = tuple[str, ...]


@dataclass(frozen=True)
class Hidden:
    """The true initial states a CLG problem allows: one alternative (a tuple of positive
    literals, ``"(at p2-1)"``) from every group, plus what ``derive`` adds to the chosen
    literals (the percepts of wumpus); a state lists the fluents true beyond the known
    ones of ``:init``, every other unknown fluent is false."""

    name: str
    groups: tuple[tuple[Literals, ...], ...]
    derive: Callable[[list[str]], list[str]] | None = None

    def count(self) -> int:
        total = 1
        for group in self.groups:
            total *= len(group)
        return total

    def _state(self, choice: Sequence[Literals]) -> list[str]:
        lits = [lit for alternative in choice for lit in alternative]
        return lits + (self.derive(lits) if self.derive else [])

    def all(self) -> Iterator[list[str]]:
        """Every state, in the order of the groups' product."""
        for choice in itertools.product(*self.groups):
            yield self._state(choice)

    def sample(self, k: int, seed: int = 1) -> list[list[str]]:
        """``k`` distinct states (all of them if there are fewer), in a random order
        that ``seed`` fixes: one alternative of each group drawn uniformly."""
        rng = random.Random(seed)
        if self.count() <= k:
            states = list(self.all())
            rng.shuffle(states)
            return states
        seen: set[tuple[Literals, ...]] = set()
        out: list[list[str]] = []
        while len(out) < k:
            choice = tuple(rng.choice(group) for group in self.groups)
            if choice not in seen:
                seen.add(choice)
                out.append(self._state(choice))
        return out

    def text(self, states: list[list[str]]) -> str:
        body = "".join(f"    (:hidden {' '.join(s)})\n" for s in states)
        return f"(define (problem {self.name})\n{body})\n"


def write_hidden(out: Path, hidden: Hidden, k: int = HIDDEN_STATES) -> str:
    """hidden.pddl in ``out``: ``k`` sampled states of ``hidden`` (``Hidden.sample``)."""
    path = out / "hidden.pddl"
    path.write_text(hidden.text(hidden.sample(k)), encoding="utf-8")
    return str(path)


def _one_each(name: str, literals: list[str]) -> Hidden:
    """One group: exactly one of ``literals`` holds (a single ``oneof``)."""
    return Hidden(name, (tuple((lit,) for lit in literals),))


def _write_clg(out: Path, domain: str | Path, problem: str, hidden: Hidden) -> dict[str, str]:
    """domain.pddl (a text, or a file to copy), problem.pddl and hidden.pddl in ``out``."""
    out.mkdir(parents=True, exist_ok=True)
    paths = {"domain": str(out / "domain.pddl"), "problem": str(out / "problem.pddl")}
    if isinstance(domain, Path):
        shutil.copyfile(domain, paths["domain"])
    else:
        Path(paths["domain"]).write_text(domain, encoding="utf-8")
    Path(paths["problem"]).write_text(problem, encoding="utf-8")
    paths["hidden"] = write_hidden(out, hidden)
    return paths


def clg_doors_hidden(n: int) -> Hidden:
    """doors-n: the open door of every wall (even) row."""
    walls = tuple(tuple((f"(opened p{r}-{c})",) for c in range(1, n + 1))
                  for r in range(2, n + 1, 2))
    return Hidden(f"doors-{n}", walls)


def clg_wumpus_hidden(n: int) -> Hidden:
    """wumpus-n: per anti-diagonal pair the safe cell and what the other holds (the
    wumpus or a pit); the stench and breeze of the cells beside follow from them."""
    pairs = [((i, i + 1), (i + 1, i)) for i in range(2, n)]
    groups = []
    for a, b in pairs:
        alts = []
        for safe, bad in ((a, b), (b, a)):
            for danger in ("wumpus-at", "pit-at"):
                alts.append((f"(safe {_cell(*safe)})", f"({danger} {_cell(*bad)})"))
        groups.append(tuple(alts))
    unsure = {cell for pair in pairs for cell in pair}

    def percepts(lits: list[str]) -> list[str]:
        out = []
        for sense, danger in (("stench", "wumpus-at"), ("breeze", "pit-at")):
            for r, c in _grid(n):
                if (r, c) in unsure:
                    continue
                near = [(r + dr, c + dc) for dr, dc in ((1, 0), (-1, 0), (0, 1), (0, -1))]
                if any(f"({danger} {_cell(*u)})" in lits for u in near if u in unsure):
                    out.append(f"({sense} {_cell(r, c)})")
        return out

    return Hidden(f"wumpus-{n}", tuple(groups), percepts)


def clg_medpks_hidden(n: int) -> Hidden:
    return _one_each(f"medicalPKS{n}", [f"(ill i{k})" for k in range(n + 1)])


# -- localize ----------------------------------------------------------------------------


def _localize_cells(n: int) -> list[tuple[int, int]]:
    """The free cells ``px-y`` of localize-n: the columns 1 and n and the odd rows."""
    return [(x, y) for y in range(1, n + 1) for x in range(1, n + 1)
            if x in (1, n) or y % 2 == 1]


def clg_localize_domain(n: int) -> str:
    """The domain ``sliding-doors`` of CLG's localize-n, laid out as the shared
    localize5: the robot moves in a direction only where the cell that way is free,
    which it can sense after ``checking`` at its cell."""
    cells = set(_localize_cells(n))

    def moves(name: str, dx: int, dy: int) -> str:
        whens = [f"       (when (at p{x}-{y}) (and (at p{x + dx}-{y + dy}) (not (at p{x}-{y}))))"
                 for x, y in sorted(cells, key=lambda c: (c[1], c[0]))
                 if (x + dx, y + dy) in cells]
        return (f"  (:action {name}\n     :parameters ()\n"
                f"     :precondition (and (ok) (free-{name.removeprefix('move-')}))\n"
                "     :effect (and (not (ok))\n" + "\n".join(whens) + "))\n")

    checks = []
    for x, y in sorted(cells, key=lambda c: (c[1], c[0])):
        free = {"up": (x, y + 1), "down": (x, y - 1), "left": (x - 1, y), "right": (x + 1, y)}
        lits = " ".join(f"(free-{d})" if there in cells else f"(not (free-{d}))"
                        for d, there in free.items())
        checks.append(f"       (when (and (not (ok)) (at p{x}-{y})) (and {lits}))")
    constants = " ".join(f"p{x}-{y}" for x in range(1, n + 1) for y in range(1, n + 1))
    senses = "".join(f"  (:action sense-{d}\n     :parameters ()\n     :observe (free-{d}))\n"
                     for d in ("up", "down", "left", "right"))
    return ("(define (domain sliding-doors)\n"
            "  (:requirements :strips :typing :contingent)\n  (:types pos)\n"
            f"  (:constants {constants} - pos)\n"
            "  (:predicates (ok) (at ?i) (free-up) (free-down) (free-left) (free-right))\n"
            + senses
            + moves("move-up", 0, 1) + moves("move-down", 0, -1)
            + moves("move-left", -1, 0) + moves("move-right", 1, 0)
            + "  (:action checking\n     :parameters ()\n     :effect (and (ok)\n"
            + "\n".join(checks) + ")))\n")


def clg_localize_problem(n: int) -> str:
    """The problem ``sliding-doors-n`` of the CLG benchmarks: the robot is at one of the
    free cells (``oneof``) and must reach the corner ``pn-n``."""
    where = " ".join(f"(at p{x}-{y})" for x, y in _localize_cells(n))
    return (f"(define (problem sliding-doors-{n}) (:domain sliding-doors)\n"
            f"  (:init (and (oneof {where})))\n  (:goal (at p{n}-{n})))\n")


def clg_localize_hidden(n: int) -> Hidden:
    return _one_each(f"sliding-doors-{n}", [f"(at p{x}-{y})" for x, y in _localize_cells(n)])


def clg_localize(n: int, out: Path) -> dict[str, str]:
    """CLG's localize-n (the shared localize5), n odd from 3 on: an n by n grid whose
    free cells are the columns 1 and n and the odd rows; the robot does not know where
    it is, senses which ways are free after ``checking`` and must reach ``pn-n``."""
    if n < 3 or n % 2 == 0:
        raise ValueError(f"localize-{n}: the family has odd sizes from 3 on")
    return _write_clg(out, clg_localize_domain(n), clg_localize_problem(n),
                      clg_localize_hidden(n))


# -- colorballs ----------------------------------------------------------------------

_COLORS = ("red", "blue", "green", "purple")


def _colorballs_cans(n: int) -> list[tuple[str, str, str]]:
    """(can, cell, colour): a garbage can of each colour in a corner."""
    return [("t1", "p1-1", "red"), ("t2", f"p1-{n}", "blue"), ("t3", f"p{n}-1", "green"),
            ("t4", f"p{n}-{n}", "purple")]


def _colorballs_places(n: int) -> list[str]:
    """Where a ball may be: any cell but the cans' corners (all four cells when n = 2,
    as in colorballs-2-m)."""
    corners = {cell for _, cell, _ in _colorballs_cans(n)}
    cells = [f"p{r}-{c}" for r in range(1, n + 1) for c in range(1, n + 1)]
    return cells if n == 2 else [c for c in cells if c not in corners]


def clg_colorballs_problem(n: int, m: int) -> str:
    """The problem ``colorballs-n-m`` of the CLG benchmarks (the domain is the shared
    colorballs2-2's): an n by n grid, the robot in the middle cell, a garbage can of
    each of 4 colours in the corners, ``m`` balls each at an unknown cell of an unknown
    colour; every ball must be trashed in the can of its colour."""
    cells = [f"p{r}-{c}" for r in range(1, n + 1) for c in range(1, n + 1)]
    balls = [f"o{i}" for i in range(1, m + 1)]
    mid = (n + 1) // 2
    init = [f"(at p{mid}-{mid})"]
    init += [f"(garbage-at {t} {cell})" for t, cell, _ in _colorballs_cans(n)]
    init += [f"(garbage-color {t} {col})" for t, _, col in _colorballs_cans(n)]
    init += [_both("adj", f"p{r}-{c}", f"p{r + 1}-{c}")
             for r in range(1, n) for c in range(1, n + 1)]
    init += [_both("adj", f"p{r}-{c}", f"p{r}-{c + 1}")
             for r in range(1, n + 1) for c in range(1, n)]
    places = _colorballs_places(n)
    init += ["(oneof " + " ".join(f"(obj-at {o} {p})" for p in places) + ")" for o in balls]
    init += ["(oneof " + " ".join(f"(color {o} {col})" for col in _COLORS) + ")"
             for o in balls]
    body = "\n     ".join(init)
    return (f"(define (problem colorballs-{n}-{m}) (:domain colorballs)\n"
            f"  (:objects {' '.join(balls)} - obj\n    {' '.join(cells)} - pos\n"
            f"    {' '.join(_COLORS)} - col\n    t1 t2 t3 t4 - gar)\n"
            f"  (:init (and\n     {body}))\n"
            f"  (:goal (and {' '.join(f'(trashed {o})' for o in balls)})))\n")


def clg_colorballs_hidden(n: int, m: int) -> Hidden:
    """Per ball its cell and its colour (one group a ball)."""
    places = _colorballs_places(n)
    groups = tuple(tuple((f"(obj-at o{i} {p})", f"(color o{i} {col})")
                         for p in places for col in _COLORS) for i in range(1, m + 1))
    return Hidden(f"colorballs-{n}-{m}", groups)


def clg_colorballs(n: int, m: int, out: Path) -> dict[str, str]:
    if n < 2 or m < 1:
        raise ValueError(f"colorballs-{n}-{m}: the family has grids from 2 and balls from 1")
    return _write_clg(out, COLORBALLS_DOMAIN, clg_colorballs_problem(n, m),
                      clg_colorballs_hidden(n, m))


# -- unix ------------------------------------------------------------------------------


def _unix_levels(n: int) -> list[list[str]]:
    """The directories of unix-n by depth: ``root``, then ``sub`` and the path of child
    numbers (1 or 2) from the root, down to depth n + 1."""
    levels = [["root"]]
    for depth in range(1, n + 2):
        levels.append(["sub" + "".join(p) for p in itertools.product("12", repeat=depth)])
    return levels


def _unix_parent(d: str) -> str:
    return "root" if len(d) == 4 else d[:-1]


def clg_unix_problem(n: int) -> str:
    """The problem ``unix-n`` of the CLG benchmarks (the domain is the shared unix1's): a
    binary directory tree of depth n + 1 below ``root``, ``my-file`` in one directory of
    depth 2 or more (``unknown`` and ``oneof``); the goal is to move it into ``root``."""
    levels = _unix_levels(n)
    dirs = [d for level in levels for d in level]
    init = [f"(sub-dir {_unix_parent(d)} {d})" for d in dirs[1:]]
    init.append("(is-cur-dir root)")
    places = [d for level in levels[2:] for d in level]
    init += [f"(unknown (file-in-dir my-file {d}))" for d in places]
    init.append("(oneof " + " ".join(f"(file-in-dir my-file {d})" for d in places) + ")")
    body = "\n     ".join(init)
    return (f"(define (problem unix-{n}) (:domain unix)\n"
            f"  (:objects {' '.join(dirs)} - DIR my-file - FILE)\n"
            f"  (:init\n     {body})\n"
            "  (:goal (file-in-dir my-file root)))\n")


def clg_unix_hidden(n: int) -> Hidden:
    places = [d for level in _unix_levels(n)[2:] for d in level]
    return _one_each(f"unix-{n}", [f"(file-in-dir my-file {d})" for d in places])


def clg_unix(n: int, out: Path) -> dict[str, str]:
    if n < 1:
        raise ValueError(f"unix-{n}: the family has sizes from 1 on")
    return _write_clg(out, UNIX_DOMAIN, clg_unix_problem(n), clg_unix_hidden(n))


# -- ebtcs -----------------------------------------------------------------------------

EBTCS_DOMAIN = """(define (domain btcs)
  (:types package bomb toilet)
  (:predicates (in ?p - package ?b - bomb) (defused ?b - bomb) (nclog ?t - toilet))
  (:action senseP
   :parameters (?p - package ?b - bomb)
   :observe (in ?p ?b))
  (:action dunk
   :parameters (?p - package ?b - bomb ?t - toilet)
   :precondition (and (nclog ?t) (in ?p ?b))
   :effect (and (defused ?b) (not (nclog ?t))))
  (:action flush
   :parameters (?t - toilet)
   :effect (nclog ?t)))
"""


def clg_ebtcs_problem(n: int) -> str:
    packages = " ".join(f"p{i}" for i in range(n))
    where = " ".join(f"(in p{i} b0)" for i in range(n))
    return (f"(define (problem btcs-{n}-1) (:domain btcs)\n"
            f"  (:objects b0 - bomb {packages} - package t0 - toilet)\n"
            f"  (:init (nclog t0) (oneof {where}))\n"
            "  (:goal (defused b0)))\n")


def clg_ebtcs_hidden(n: int) -> Hidden:
    return _one_each(f"btcs-{n}-1", [f"(in p{i} b0)" for i in range(n)])


def clg_ebtcs(n: int, out: Path) -> dict[str, str]:
    """CLG's ebtcs-n, bomb in the toilet with clogging and sensing: the bomb ``b0`` is in
    one of the packages ``p0 .. p(n-1)`` (``oneof``); ``senseP`` tells whether a package
    holds it, ``dunk`` needs the bomb known in the package and an unclogged toilet
    (``nclog``) and defuses it, clogging ``t0``; ``flush`` unclogs.  The domain is
    K-replanner's copy of the CLG ebtcs domain (bonetblai/cp2fsc-and-replanner,
    benchmarks/replanner/CLG/ebtcs/ebtcs-10/d.pddl); the problem follows its hidden
    states (ebtcs-50/hidden.pddl: ``(in pI b0)`` for each package) and the btcs problems
    of that repository (one bomb, one toilet, unclogged at the start)."""
    if n < 1:
        raise ValueError(f"ebtcs-{n}: the family has sizes from 1 on")
    return _write_clg(out, EBTCS_DOMAIN, clg_ebtcs_problem(n), clg_ebtcs_hidden(n))


# -- elog and clog: logistics with unknown package places -----------------------------


def _logistics_domain(name: str, conditional_unload: bool) -> str:
    """The CLG logistics domain (``logistics-conf``): trucks within a city between its
    post office (LOCATION) and airport, an airplane between airports, packages loaded
    and unloaded, and sensing of whether a package is where a truck or the airplane is.
    ``conditional_unload``: unloading needs no knowledge of the load (its effects are
    conditional on it), else it is a precondition."""

    def unload(action: str, params: str, where: str, held: str, at: str) -> str:
        if conditional_unload:
            pre, eff = where, f"(when {held} (and (not {held}) {at}))"
        else:
            pre, eff = f"(and {where[5:-1]} {held})", f"(and (not {held}) {at})"
        return (f"  (:action {action}\n   :parameters ({params})\n"
                f"   :precondition {pre}\n   :effect {eff})\n")

    truck_l = "(and (at-tl ?truck ?loc) (in-city-t ?truck ?city) (in-city-l ?loc ?city))"
    truck_a = "(and (at-ta ?truck ?loc) (in-city-t ?truck ?city) (in-city-a ?loc ?city))"
    return (
        f"(define (domain {name})\n"
        "  (:types OBJ TRUCK LOCATION AIRPLANE CITY AIRPORT)\n"
        "  (:predicates (at-tl ?obj - TRUCK ?loc - LOCATION) (at-ta ?obj - TRUCK ?loc - AIRPORT)\n"
        "    (at-aa ?obj - AIRPLANE ?loc - AIRPORT) (at-ol ?obj - OBJ ?loc - LOCATION)\n"
        "    (at-oa ?obj - OBJ ?loc - AIRPORT) (in-ot ?obj1 - OBJ ?obj2 - TRUCK)\n"
        "    (in-oa ?obj1 - OBJ ?obj2 - AIRPLANE) (in-city-l ?loc - LOCATION ?city - CITY)\n"
        "    (in-city-a ?loc - AIRPORT ?city - CITY) (in-city-t ?loc - TRUCK ?city - CITY))\n"
        "  (:action sense-package-loc-t\n"
        "   :parameters (?obj - OBJ ?loc - LOCATION ?truck - TRUCK)\n"
        "   :precondition (at-tl ?truck ?loc) :observe (at-ol ?obj ?loc))\n"
        "  (:action sense-package-ap-t\n"
        "   :parameters (?obj - OBJ ?loc - AIRPORT ?truck - TRUCK)\n"
        "   :precondition (at-ta ?truck ?loc) :observe (at-oa ?obj ?loc))\n"
        "  (:action sense-package-ap-a\n"
        "   :parameters (?obj - OBJ ?loc - AIRPORT ?airplane - AIRPLANE)\n"
        "   :precondition (at-aa ?airplane ?loc) :observe (at-oa ?obj ?loc))\n"
        "  (:action load-truck-loc\n"
        "   :parameters (?obj - OBJ ?truck - TRUCK ?loc - LOCATION ?city - CITY)\n"
        f"   :precondition (and {truck_l[5:-1]} (at-ol ?obj ?loc))\n"
        "   :effect (and (not (at-ol ?obj ?loc)) (in-ot ?obj ?truck)))\n"
        "  (:action load-truck-ap\n"
        "   :parameters (?obj - OBJ ?truck - TRUCK ?loc - AIRPORT ?city - CITY)\n"
        f"   :precondition (and {truck_a[5:-1]} (at-oa ?obj ?loc))\n"
        "   :effect (and (not (at-oa ?obj ?loc)) (in-ot ?obj ?truck)))\n"
        "  (:action load-airplane\n"
        "   :parameters (?obj - OBJ ?airplane - AIRPLANE ?loc - AIRPORT)\n"
        "   :precondition (and (at-aa ?airplane ?loc) (at-oa ?obj ?loc))\n"
        "   :effect (and (not (at-oa ?obj ?loc)) (in-oa ?obj ?airplane)))\n"
        + unload("unload-truck-loc", "?obj - OBJ ?truck - TRUCK ?loc - LOCATION ?city - CITY",
                 truck_l, "(in-ot ?obj ?truck)", "(at-ol ?obj ?loc)")
        + unload("unload-truck-ap", "?obj - OBJ ?truck - TRUCK ?loc - AIRPORT ?city - CITY",
                 truck_a, "(in-ot ?obj ?truck)", "(at-oa ?obj ?loc)")
        + unload("unload-airplane", "?obj - OBJ ?airplane - AIRPLANE ?loc - AIRPORT",
                 "(and (at-aa ?airplane ?loc))", "(in-oa ?obj ?airplane)", "(at-oa ?obj ?loc)")
        + "  (:action drive-truck-loc-ap\n"
        "   :parameters (?truck - TRUCK ?loc1 - LOCATION ?loc2 - AIRPORT ?city - CITY)\n"
        "   :precondition (and (at-tl ?truck ?loc1) (in-city-l ?loc1 ?city)\n"
        "                      (in-city-a ?loc2 ?city) (in-city-t ?truck ?city))\n"
        "   :effect (and (not (at-tl ?truck ?loc1)) (at-ta ?truck ?loc2)))\n"
        "  (:action drive-truck-ap-loc\n"
        "   :parameters (?truck - TRUCK ?loc1 - AIRPORT ?loc2 - LOCATION ?city - CITY)\n"
        "   :precondition (and (at-ta ?truck ?loc1) (in-city-a ?loc1 ?city)\n"
        "                      (in-city-l ?loc2 ?city) (in-city-t ?truck ?city))\n"
        "   :effect (and (not (at-ta ?truck ?loc1)) (at-tl ?truck ?loc2)))\n"
        "  (:action fly-airplane\n"
        "   :parameters (?airplane - AIRPLANE ?loc1 - AIRPORT ?loc2 - AIRPORT)\n"
        "   :precondition (at-aa ?airplane ?loc1)\n"
        "   :effect (and (not (at-aa ?airplane ?loc1)) (at-aa ?airplane ?loc2))))\n")


def _logistics_places(n: int) -> list[tuple[int, tuple[int, int], int]]:
    """(package, its two possible post offices' cities, its goal airport's city) in
    cities 1..n: package i is at the post office of city i or i+1 and goes to the
    airport of city i+2 (cyclically), the one city of att-log0's pattern it is not in."""
    def city(k: int) -> int:
        return (k - 1) % n + 1
    return [(i, (i, city(i + 1)), city(i + 2)) for i in range(1, n + 1)]


def _logistics_problem(name: str, domain: str, n: int) -> str:
    cities = range(1, n + 1)
    objects = [" ".join(f"package{i}" for i in cities) + " - OBJ",
               " ".join(f"truck{c}" for c in cities) + " - TRUCK", "airplane1 - AIRPLANE",
               " ".join(f"po{c}" for c in cities) + " - LOCATION",
               " ".join(f"airport{c}" for c in cities) + " - AIRPORT",
               " ".join(f"city{c}" for c in cities) + " - CITY"]
    init = []
    for c in cities:
        init.append(f"(in-city-l po{c} city{c}) (in-city-a airport{c} city{c}) "
                    f"(in-city-t truck{c} city{c}) (at-tl truck{c} po{c})")
    init.append("(at-aa airplane1 airport1)")
    goal = []
    for i, (a, b), to in _logistics_places(n):
        init.append(f"(unknown (at-ol package{i} po{a})) (unknown (at-ol package{i} po{b}))")
        init.append(f"(oneof (at-ol package{i} po{a}) (at-ol package{i} po{b}))")
        goal.append(f"(at-oa package{i} airport{to})")
    body = "\n     ".join(init)
    return (f"(define (problem {name}) (:domain {domain})\n"
            f"  (:objects {' '.join(objects)})\n"
            f"  (:init\n     {body})\n"
            f"  (:goal (and {' '.join(goal)})))\n")


def _logistics_hidden(name: str, n: int) -> Hidden:
    groups = tuple(tuple((f"(at-ol package{i} po{c})",) for c in where)
                   for i, where, _ in _logistics_places(n))
    return Hidden(name, groups)


def clg_elog_hidden(n: int) -> Hidden:
    return _logistics_hidden(f"elog-{n}", n)


def clg_clog_hidden(n: int) -> Hidden:
    return _logistics_hidden(f"clog-{n}", n)


def clg_elog(n: int, out: Path) -> dict[str, str]:
    """CLG's elog (logistics with sensing), at ``n`` cities.  The domain is CLG's elog
    domain as K-replanner keeps it (bonetblai/cp2fsc-and-replanner,
    benchmarks/clg/CLG/elog/elog7/domain.pddl: unloading is conditional on the load).
    The CLG elog problems themselves were not found; the problem is the att-log0 pattern
    of CLG's clog instances (see ``clg_clog``) at n cities, so elog-n and clog-n differ in
    the domain only."""
    if n < 3:
        raise ValueError(f"elog-{n}: the family has sizes from 3 cities on")
    return _write_clg(out, _logistics_domain("logistics-conf", True),
                      _logistics_problem(f"elog-{n}", "logistics-conf", n),
                      clg_elog_hidden(n))


def clg_clog(n: int, out: Path) -> dict[str, str]:
    """CLG's clog (logistics with sensing), at ``n`` cities: a truck at the post office of
    each city, one airplane at the first airport, package i at the post office of city i
    or i+1 (``unknown`` and ``oneof``) bound for the airport of city i+2.  At n = 3 this
    is CLG's clog5 (att-log0: three cities, three packages, each in one of two post
    offices, bound for the third city; the 8 hidden states of K-replanner's
    benchmarks/replanner/CLG/clog/clog5/hidden.pddl) up to the names.  The domain is the
    CLG logistics domain with unloading preconditioned on the load, as the clog domain
    of LW1's benchmarks (benchmarks/lw1/clog/d2.pddl of bonetblai/cp2fsc-and-replanner)
    has it, its sensing written as CLG's ``:observe`` actions."""
    if n < 3:
        raise ValueError(f"clog-{n}: the family has sizes from 3 cities on")
    return _write_clg(out, _logistics_domain("logistics-conf", False),
                      _logistics_problem(f"clog-{n}", "logistics-conf", n),
                      clg_clog_hidden(n))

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
  ``clg_doors_hidden(n, count)`` writes hidden states of it (``hapx sweep --world``).
  ``tests/test_families.py`` checks that it gives the shared instances' facts.
* ``clg_wumpus(n)``: the CLG family ``wumpus-n`` (the shared wumpus05 and wumpus10): an
  ``n`` by ``n`` grid from ``p1-1`` to the gold at ``pn-n``; on each anti-diagonal pair
  ``p(i)-(i+1)``, ``p(i+1)-i`` (i = 2 .. n-1) exactly one cell is safe, the other holds
  the wumpus or a pit; stench and breeze tell of them in the cells beside them.  The
  domain lists the grid as constants, so it is written too.
* ``clg_medpks(n)``: the CLG family ``medicalPKS-n`` (the shared medpks010): one of the
  illnesses ``i0 .. in`` (``oneof``), a stain that shows illness ``ik`` as stain ``sk``,
  and a medicine per illness that cures it into ``i0``; the goal is ``i0``, alive.

Each function writes ``domain.pddl`` and ``problem.pddl`` (and ``world.lp`` for the flat)
into a directory and returns their paths.
"""

from __future__ import annotations

import shutil
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BAALL_DOMAIN = ROOT / "domains" / "baall" / "domain.pddl"
CONTINGENT = ROOT.parent / "shared" / "benchmarks" / "contingent"  # ../shared, as in the brief
DOORS_DOMAIN = CONTINGENT / "doors5" / "domain.pddl"
WUMPUS_DOMAIN = CONTINGENT / "wumpus05" / "domain.pddl"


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


def clg_doors_hidden(n: int, count: int) -> str:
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
    return _write(out, DOORS_DOMAIN, clg_doors_problem(n))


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
    return paths

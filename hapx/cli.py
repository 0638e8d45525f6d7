"""hapx command line: translate, plan, explain, online (SPEC §3), sweep (SPEC §6).

The console script ``hapx`` (pyproject.toml) and ``tools/run.py`` both call ``main``;
``hapx encodings`` prints the directory of the drop-in encodings
(``clingo $(hapx encodings)/hapx_base.lp FACTS -c horizon=N``).

Everything after ``--`` goes to clingo unchanged (``-- --parallel-mode=2``);
``--time-limit=N`` there bounds the whole search (wall clock, seconds).

Exit status: 0 plan found / goal reached, 1 no plan / failed, 2 bad input or usage,
3 solver time-out.
"""

from __future__ import annotations

import argparse
import os
import sys
from typing import NoReturn

from hapx.commands import (
    EXIT_INPUT,
    EXIT_NO_PLAN,
    UsageError,
    cmd_check,
    cmd_encodings,
    cmd_explain,
    cmd_incremental,
    cmd_online,
    cmd_plan,
    cmd_report,
    cmd_ros_world,
    cmd_sweep,
    cmd_translate,
)


class Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:  # argparse would exit with status 2 too
        raise UsageError(f"{self.prog}: error: {message}")


def build_parser() -> Parser:
    p = Parser(
        prog="hapx", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    sub = p.add_subparsers(dest="command", required=True, parser_class=Parser)

    def problem_args(q: argparse.ArgumentParser) -> None:
        q.add_argument("domain")
        q.add_argument("problem")
        q.add_argument(
            "--closed-init",
            action="store_true",
            default=None,
            help="unlisted fluents are known false (the default for contingent PDDL: a "
                 "domain with :contingent, a problem with oneof, or, unknown or :hidden)",
        )
        q.add_argument(
            "--open-init",
            dest="closed_init",
            action="store_const",
            const=False,
            help="unlisted fluents are unknown, also in contingent PDDL",
        )

    def planning_args(q: argparse.ArgumentParser, budget_help: str, think_default: str) -> None:
        """The options of online planning, the same for ``online`` and ``sweep``;
        ``think_default``: when --think is on by default, in the command's terms."""
        q.add_argument("--max-horizon", type=int, default=None, metavar="N",
                       help="steps a path may look ahead (default: 20, and more when the "
                            "relaxed bound of a state needs more, within --budget)")
        q.add_argument("--branches", type=int, default=4,
                       help="branch ids 0..N (splits on the path; default 4)")
        q.add_argument("--concurrency", type=int, default=0,
                       help="at most N own actions per step (0: no limit)")
        q.add_argument("--optimize", action="store_true", help="choose plans by quality.lp")
        q.add_argument("--past-window", type=int, default=-1, metavar="W",
                       help="knowledge about at most W steps back (-1: no bound, the seed's)")
        q.add_argument(
            "--opt-budget",
            type=float,
            default=1.0,
            help="seconds of optimisation per re-plan after the first plan",
        )
        q.add_argument("--budget", type=float, default=120.0, help=budget_help)
        q.add_argument(
            "--from-scratch",
            action="store_true",
            help="re-ground and re-solve from scratch after every event (baseline)",
        )
        q.add_argument("--goals", metavar="FILE",
                       help="goals that arrive while running, one a line (SPEC §5)")
        q.add_argument(
            "--tree",
            action="store_true",
            help="plan branching trees over the whole narrative instead of paths from the "
            "knowledge state (implied by --optimize, --from-scratch and time)",
        )
        q.add_argument(
            "--think",
            action=argparse.BooleanOptionalAction,
            default=None,
            help="plan while the robot acts: the tree controller extends the horizon and "
            "keeps a stronger plan, the path controller prepares the plan for the sensing "
            f"outcome its path does not assume (default: {think_default})",
        )
        q.add_argument("--exo-mod", type=int, default=10,
                       help="the seed's bound: a plan of horizon H has at most H mod N "
                            "exogenous actions (default 10)")
        q.add_argument("--max-exo", type=int, default=-1,
                       help="at most N exogenous actions instead (-1: the seed's bound)")

    t = sub.add_parser("translate", help="print the ASP facts of a problem")
    problem_args(t)
    t.add_argument("-o", "--output", help="write the facts to this file")

    pl = sub.add_parser("plan", help="find a conditional plan")
    problem_args(pl)
    g = pl.add_mutually_exclusive_group()
    g.add_argument("--horizon", type=int, help="plan at exactly this horizon")
    g.add_argument("--max-horizon", type=int, default=12, help="iterative deepening bound")
    pl.add_argument("--branches", type=int, default=7, help="branch ids 0..N (max splits)")
    pl.add_argument("--weak", action="store_true", help="treat strong goals as weak")
    pl.add_argument("--concurrency", type=int, default=0,
                    help="at most N actions per step (0: no limit)")
    pl.add_argument("--optimize", action="store_true", help="optimise plan quality (quality.lp)")
    pl.add_argument(
        "--one-shot",
        action="store_true",
        help="ground the whole branching tree at once (the default for strong goals is "
        "expansion: path plans from every open node, the tree checked by the one-shot "
        "encodings)",
    )
    pl.add_argument("--past-window", type=int, default=-1, metavar="W",
                    help="knowledge about at most W steps back (-1: no bound, the seed's)")
    pl.add_argument(
        "--timed",
        action="store_true",
        help="durations and deadlines with clingo-dl (encodings/time.lp): start times, "
        "makespan (minimised last with --optimize)",
    )
    pl.add_argument("--workers", type=int, metavar="N",
                    help="processes (with --ray: Ray actors) for the expansion's path plans "
                         "and its check (default: up to 2; 1: all in this process)")
    pl.add_argument("--ray", action="store_true",
                    help="run the expansion's workers as Ray actors (a local Ray of this "
                         "machine's cores) instead of a process pool")
    pl.add_argument("--address", metavar="ADDR",
                    help="the Ray cluster for the expansion's workers (ray.init(address=ADDR); "
                         "implies --ray)")
    pl.add_argument("--json", action="store_true", help="print the SPEC §3 JSON object")
    pl.add_argument(
        "--dot", metavar="FILE", help="write the plan tree as Graphviz (.dot/.png/.svg)"
    )
    pl.add_argument("-q", "--quiet", action="store_true", help="no progress on stderr")
    pl.add_argument("--report", metavar="FILE", help="write an HTML report of the plan")

    ex = sub.add_parser("explain", help="postdictions and explanations of a narrative")
    problem_args(ex)
    ex.add_argument("--narrative", required=True, help="exec/3, sensed/2, idle/2 facts")
    ex.add_argument("--horizon", type=int, help="default: one past the narrative's last step")
    ex.add_argument("--branches", type=int, default=7, help="branch ids 0..N (max splits)")
    ex.add_argument("--max-exo", type=int, default=-1,
                    help="at most N exogenous actions (default: the seed's horizon mod 10)")
    ex.add_argument("--json", action="store_true")

    on = sub.add_parser("online", help="control a (simulated) robot online")
    problem_args(on)
    worlds = on.add_mutually_exclusive_group(required=True)
    worlds.add_argument(
        "--world",
        metavar="FILE",
        help="simulated world: true/1, happens/2, took/3 facts, or a CLG file of "
        "(:hidden ...) states (.pddl; see --state)",
    )
    worlds.add_argument(
        "--world-cmd",
        metavar="CMD",
        help="a world in another process: CMD talks JSON lines on stdin/stdout "
        "(SPEC §5, docs/WORLD_PROTOCOL.md)",
    )
    worlds.add_argument(
        "--ros",
        action="store_true",
        help="the controller as a ROS node: actions out, sensing and monitoring in, on "
        "the topics of docs/ROS.md (a world node: `hapx ros-world`, or the robot's)",
    )
    on.add_argument("--ros-ns", metavar="NS",
                    help="the namespace of the --ros topics (default /hapx)")
    on.add_argument("--world-timeout", type=float, default=10.0, metavar="S",
                    help="seconds the --world-cmd process has for each answer (default 10)")
    on.add_argument("--state", type=int, metavar="N",
                    help="the N-th hidden state of a CLG --world (1-based; default 1)")
    on.add_argument("--json", action="store_true", help="one SPEC §3 event per line")
    on.add_argument("--report", metavar="FILE",
                    help="write an HTML report of the run (timeline, plans, pictures)")
    on.add_argument(
        "--act-seconds",
        type=float,
        default=0.0,
        metavar="S",
        help="the simulated --world takes S real seconds for each step at which the robot "
        "acts (default 0: instantly); the controller plans meanwhile (--think)",
    )
    planning_args(on, "wall-clock budget (s)", "when the world takes time: --act-seconds "
                  "> 0, or a --world-cmd that reports took > 0")

    sw = sub.add_parser("sweep", help="online once per hidden state of an instance, on Ray "
                        "(SPEC §6): a record per state, a summary")
    problem_args(sw)
    states = sw.add_mutually_exclusive_group(required=True)
    states.add_argument("--world", metavar="HIDDEN.pddl",
                        help="a CLG file of (:hidden ...) states (or a problem with them)")
    states.add_argument("--sample", type=int, metavar="N",
                        help="N distinct initial states drawn from the problem's own oneof "
                             "and or groups instead (the same N states on every run)")
    sw.add_argument("--states", metavar="A-B",
                    help="the states A..B (1-based; default: all of --world's, or 1-N)")
    sw.add_argument("--address", metavar="ADDR",
                    help="the Ray cluster to run on (ray.init(address=ADDR); default: a "
                         "local Ray of this machine's cores)")
    sw.add_argument("-o", "--output", metavar="RESULTS.jsonl",
                    help="append a record per state (one JSON object a line); a re-run "
                         "runs only the states without a record")
    sw.add_argument("--retry-failed", action="store_true",
                    help="run the states whose record in -o is not goal again too")
    sw.add_argument("--report", metavar="SWEEP.html",
                    help="write an HTML page of the sweep (summary, histogram, states)")
    sw.add_argument("--workers", type=int, metavar="N",
                    help="Ray actors at a time (default and most: one per CPU of the Ray "
                         "cluster)")
    sw.add_argument("--restart-every", type=int, metavar="N", default=None,
                    help="replace a worker by a new one after it has run N states, which "
                         "gives its memory back (default 25; 0: never)")
    planning_args(sw, "wall-clock budget of each state (s): a state that uses it up is a "
                      "timeout (default 120)",
                  "off: a sweep's simulated worlds take no time to act")

    rw = sub.add_parser("ros-world", help="serve a world file as a ROS node (docs/ROS.md), "
                        "for `online --ros`")
    problem_args(rw)
    rw.add_argument("world", help="the simulated world, as `online --world` takes it")
    rw.add_argument("--state", type=int, metavar="N",
                    help="the N-th hidden state of a CLG world (1-based; default 1)")
    rw.add_argument("--ros-ns", metavar="NS", default=None,
                    help="the namespace of the topics (default /hapx)")
    rw.add_argument("--act-seconds", type=float, default=0.0, metavar="S",
                    help="the world takes S real seconds for each step at which the robot "
                    "acts (default 0), as with `online --world`")

    inc = sub.add_parser("incremental", help="print the multi-shot form of the encodings")
    inc.add_argument("files", nargs="*", help="encodings (default: encodings/hapx_base.lp)")

    sub.add_parser("encodings", help="print the directory of the drop-in encodings")

    rp = sub.add_parser("report", help="the HTML report of a saved run: the JSON lines of "
                        "online --json, or the object of plan --json")
    rp.add_argument("events", help="the saved events (- for standard input)")
    rp.add_argument("-o", "--output", metavar="FILE", required=True,
                    help="the HTML report to write")

    ck = sub.add_parser("check", help="check a fact set (SPEC §2) for errors: every "
                        "malformed fact with its line (encodings/errors.lp), exit 2")
    ck.add_argument("facts", help="an ASP file of facts, as `translate` writes them")
    ck.add_argument("--const", action="append", default=[], metavar="NAME=VALUE",
                    help="a constant of the encodings (horizon, max_branch, max_exo, "
                         "exo_mod, past_window, start), as clingo's -c")
    return p


def split_clingo_args(argv: list[str]) -> tuple[list[str], list[str], float | None]:
    if "--" not in argv:
        return argv, [], None
    i = argv.index("--")
    ours, theirs = argv[:i], argv[i + 1 :]
    limit = None
    rest = []
    for opt in theirs:
        if opt.startswith("--time-limit="):
            value = opt.split("=", 1)[1]
            try:
                limit = float(value)
            except ValueError:
                raise UsageError(f"hapx: error: --time-limit={value}: expected seconds") from None
        else:
            rest.append(opt)
    return ours, rest, limit


def check_numbers(args: argparse.Namespace) -> None:
    for name in ("horizon", "max_horizon", "branches", "concurrency", "max_exo"):
        value = getattr(args, name, None)
        low = -1 if name == "max_exo" else 0
        if value is not None and value < low:
            flag = "--" + name.replace("_", "-")
            raise UsageError(f"hapx: error: {flag} {value}: expected a number >= {low}")
    timeout = getattr(args, "world_timeout", None)
    if timeout is not None and not 0 < timeout < float("inf"):
        raise UsageError(f"hapx: error: --world-timeout {timeout}: expected seconds > 0")
    act = getattr(args, "act_seconds", None)
    if act is not None and not 0 <= act < float("inf"):
        raise UsageError(f"hapx: error: --act-seconds {act}: expected seconds >= 0")
    if act and getattr(args, "world", None) is None:
        raise UsageError("hapx: error: --act-seconds needs a simulated --world FILE "
                         "(a --world-cmd world takes the time it takes)")
    state = getattr(args, "state", None)
    if state is not None and state < 1:
        raise UsageError(f"hapx: error: --state {state}: expected a number >= 1")
    if state is not None and getattr(args, "world", None) is None:
        raise UsageError("hapx: error: --state needs a CLG --world FILE")
    ns = getattr(args, "ros_ns", None)
    if ns is not None:
        from hapx.ros import check_ns

        if args.command == "online" and not args.ros:
            raise UsageError("hapx: error: --ros-ns needs --ros")
        try:
            check_ns(ns)
        except ValueError as err:
            raise UsageError(f"hapx: error: --ros-ns: {err}") from None
    window = getattr(args, "past_window", -1)
    if window == 0 or window < -1:
        raise UsageError(
            f"hapx: error: --past-window {window}: expected -1 (no bound) or a number >= 1"
        )


def main(argv: list[str] | None = None) -> int:
    from translator import InputError

    try:
        ours, clingo_args, limit = split_clingo_args(
            list(sys.argv[1:] if argv is None else argv)
        )
        args = build_parser().parse_args(ours)
        check_numbers(args)
        if args.command == "translate":
            return cmd_translate(args)
        if args.command == "plan":
            return cmd_plan(args, clingo_args, limit)
        if args.command == "explain":
            return cmd_explain(args)
        if args.command == "online":
            return cmd_online(args, clingo_args, limit)
        if args.command == "sweep":
            return cmd_sweep(args, clingo_args, limit)
        if args.command == "ros-world":
            return cmd_ros_world(args)
        if args.command == "incremental":
            return cmd_incremental(args)
        if args.command == "encodings":
            return cmd_encodings()
        if args.command == "check":
            return cmd_check(args)
        if args.command == "report":
            return cmd_report(args)
    except UsageError as err:
        print(err, file=sys.stderr)
        return EXIT_INPUT
    except InputError as err:
        print(err, file=sys.stderr)
        return EXIT_INPUT
    except RuntimeError as err:  # clingo reports bad options and programs this way
        print(f"hapx: error: {err}", file=sys.stderr)
        return EXIT_INPUT
    except KeyboardInterrupt:  # online turns it into its failed event; elsewhere:
        print("hapx: interrupted", file=sys.stderr)
        return EXIT_NO_PLAN
    return EXIT_INPUT


def exit_now(status: int) -> NoReturn:
    """End the process with ``status`` once standard output and error are flushed,
    without Python's teardown: freeing the solvers' memory object by object takes
    longer than the process's exit does (wumpus05: about 50 ms of a 1 s run).  The
    console script and bench/run.py's child processes end this way; ``main`` returns
    as before, for callers in the same process."""
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):  # a closed pipe or stream: nothing left to say
            pass
    os._exit(status)


#: The exit status of a command whose reader went away (``hapx plan ... | head``): the
#: shell's for a process ended by SIGPIPE.
BROKEN_PIPE = 128 + 13


def script() -> NoReturn:
    """The ``hapx`` command (pyproject.toml's console script).  A reader that closes
    the pipe early ends the command quietly, as it ends ``cat``."""
    try:
        status = main()
    except BrokenPipeError:
        sys.stdout = open(os.devnull, "w")  # the flush at exit goes nowhere
        status = BROKEN_PIPE
    exit_now(status)


if __name__ == "__main__":
    script()

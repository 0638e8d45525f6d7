"""The commands of ``hapx`` (SPEC §3): what each subcommand does with its parsed
arguments (hapx.cli parses them and sets the exit status).

Each ``cmd_*`` returns the exit status: 0 plan found / goal reached, 1 no plan /
failed, 2 bad input or usage, 3 solver time-out.  The modules a command needs are
imported when it runs, so that one command does not pay for loading another's.
"""

from __future__ import annotations

import argparse
import json
import shlex
import signal
import sys
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from hapx.control.settings import Settings
    from hapx.report import RunReport

EXIT_OK, EXIT_NO_PLAN, EXIT_INPUT, EXIT_TIMEOUT = 0, 1, 2, 3


class UsageError(Exception):
    pass


def window_options(args: argparse.Namespace) -> list[str]:
    """``-c past_window=W`` for clingo, unless unbounded (the encodings' default)."""
    return [] if args.past_window == -1 else ["-c", f"past_window={args.past_window}"]


def write_output(path: str, text: str) -> None:
    try:
        Path(path).write_text(text)
    except OSError as err:
        from translator import InputError

        raise InputError(path, 1, 1, f"cannot write the output file: {err.strerror}") from err


def command_line() -> str:
    """The command as the user typed it (shown in a report)."""
    return " ".join(["hapx", *sys.argv[1:]])


def save_report(report: RunReport, path: str) -> None:
    from hapx.report import write_report
    from translator import InputError

    try:
        write_report(report, path)
    except OSError as err:
        raise InputError(path, 1, 1, f"cannot write the report: {err.strerror}") from err


def cmd_translate(args: argparse.Namespace) -> int:
    from hapx.api import translate

    facts = translate(args.domain, args.problem, args.closed_init)
    if args.output:
        write_output(args.output, facts)
    else:
        sys.stdout.write(facts)
    return EXIT_OK


def cmd_plan(args: argparse.Namespace, clingo_args: list[str], limit: float | None) -> int:
    """``plan``; with ``--timed`` hapx.planning.timed.plan_timed, whose text adds the start
    times."""
    from hapx.api import plan_facts, translate
    from hapx.planning.explain import abnormal_fluents
    from hapx.planning.oneshot import stderr_progress
    from hapx.render import plan_tree_text

    if args.workers is not None and args.workers < 1:
        raise UsageError(f"hapx plan: error: --workers {args.workers}: expected a number >= 1")
    on_ray = args.ray or args.address is not None
    if on_ray and (args.timed or args.one_shot):
        raise UsageError(f"hapx plan: error: --{'ray' if args.ray else 'address'} runs the "
                         f"expansion's workers; --{'timed' if args.timed else 'one-shot'} "
                         "plans in this process")
    facts = translate(args.domain, args.problem, args.closed_init)
    solve: Callable[..., dict[str, Any]] = plan_facts
    if args.timed:
        from hapx.planning.timed import plan_timed

        solve = plan_timed
    result = solve(
        facts,
        horizon=args.horizon,
        max_horizon=args.max_horizon,
        max_branch=args.branches,
        max_actions=args.concurrency,
        weak=args.weak,
        optimize=args.optimize,
        options=[*clingo_args, *window_options(args)] if args.timed else clingo_args,
        time_limit=limit,
        progress=None if args.quiet else stderr_progress,
        **({} if args.timed else {"one_shot": True if args.one_shot else None,
                                  "past_window": args.past_window, "workers": args.workers,
                                  "ray": on_ray, "address": args.address}),
    )
    if args.timed:
        from hapx.model.plan import with_graph

        with_graph(result, facts)
    if args.json:
        print(json.dumps(result))
    elif args.timed:
        from hapx.planning.timed import start_times_text

        print(plan_tree_text(result, abnormal_fluents(facts)).rstrip("\n") + "\n"
              + start_times_text(result), end="")
    else:
        print(plan_tree_text(result, abnormal_fluents(facts)))
    if args.dot and result.get("status") == "plan":
        from hapx.render import write_dot
        from translator import InputError

        try:
            written = write_dot(result, args.dot)
        except OSError as err:
            raise InputError(args.dot, 1, 1, f"cannot write the picture: {err.strerror}") from err
        if not args.quiet:
            print(f"hapx: {written.message}", file=sys.stderr)
    if args.report:
        from hapx.report import RunReport

        report = RunReport(f"hapx plan: {Path(args.problem).name}", command_line())
        report.add_plan(result)
        save_report(report, args.report)
    return {"plan": EXIT_OK, "timeout": EXIT_TIMEOUT}.get(result["status"], EXIT_NO_PLAN)


def cmd_explain(args: argparse.Namespace) -> int:
    from hapx.api import translate
    from hapx.planning.explain import explain, explanation_text, read_narrative

    facts = translate(args.domain, args.problem, args.closed_init)
    try:
        text = Path(args.narrative).read_text()
    except (OSError, UnicodeDecodeError) as err:
        from translator import InputError

        raise InputError(args.narrative, 1, 1, f"cannot read the narrative: {err}") from err
    narrative, last = read_narrative(text, args.narrative)
    horizon = args.horizon if args.horizon is not None else last + 1
    result = explain(facts, narrative, horizon, args.branches, args.max_exo)
    print(json.dumps(result) if args.json else explanation_text(result))
    return EXIT_OK if result["status"] == "explained" else EXIT_NO_PLAN


def online_goals(args: argparse.Namespace) -> list[str]:
    """The goals of ``--goals FILE`` (SPEC §5; none without it), for ``online`` and
    ``sweep``."""
    from translator import translate_goals

    goals = []
    if args.goals:
        goals = translate_goals(args.domain, args.problem, args.goals, args.closed_init)
    if goals and (args.tree or args.optimize or args.from_scratch):
        raise UsageError(f"hapx {args.command}: error: --goals needs path plans "
                         "(not --tree, --optimize or --from-scratch)")
    return goals


def online_settings(args: argparse.Namespace, clingo_args: list[str],
                    limit: float | None) -> Settings:
    """The controller's settings of the planning options (hapx.cli's planning_args),
    for ``online`` and ``sweep``; clingo's ``--time-limit`` is the budget when given."""
    from hapx.control.settings import Settings

    return Settings(
        max_horizon=Settings.max_horizon if args.max_horizon is None else args.max_horizon,
        grow_horizon=args.max_horizon is None,
        max_branch=args.branches,
        max_actions=args.concurrency,
        optimize=args.optimize,
        opt_budget=args.opt_budget,
        budget=limit if limit is not None else args.budget,
        from_scratch=args.from_scratch,
        past_window=args.past_window,
        options=clingo_args,
        exo_mod=args.exo_mod,
        max_exo=args.max_exo,
        paths=False if args.tree else None,
        think=args.think,
    )


def cmd_online(args: argparse.Namespace, clingo_args: list[str], limit: float | None) -> int:
    from hapx.api import translate
    from hapx.control.path_control import make_controller
    from hapx.model import events
    from hapx.story import story_line
    from hapx.worlds.process import ProcessWorld, WorldFault, fluents_of
    from hapx.worlds.simulated import load_world

    facts = translate(args.domain, args.problem, args.closed_init)
    goals = online_goals(args)
    settings = online_settings(args, clingo_args, limit)
    budget = settings.budget

    report = None
    if args.report:
        from hapx.report import RunReport

        report = RunReport(f"hapx online: {Path(args.problem).name}", command_line())

    def show(event: dict) -> None:
        print(json.dumps(event) if args.json else story_line(event), flush=True)
        if report is not None:
            report.add(event)

    def finish(status: int) -> int:
        if report is not None:
            save_report(report, args.report)
        return status

    if args.world_cmd is None and not args.ros:
        world = load_world(facts, args.world, domain=args.domain, problem=args.problem,
                           state=args.state, act_seconds=args.act_seconds)
        controller = make_controller(facts, world, settings, on_event=show, goals=goals)
        return finish(run_online(controller, None, show))
    try:
        argv = ros_command(args) if args.ros else shlex.split(args.world_cmd)
    except ValueError as err:
        raise UsageError(f"hapx: error: --world-cmd: {err}") from None
    if not argv:
        raise UsageError("hapx: error: --world-cmd: expected a command")
    try:
        process = ProcessWorld(argv, timeout=args.world_timeout,
                               deadline=time.perf_counter() + budget, fluents=fluents_of(facts))
    except WorldFault as fault:
        show(events.Failed(f"world fault: {fault}").to_json())
        return finish(EXIT_NO_PLAN)
    try:
        controller = make_controller(facts, process, settings, on_event=show, goals=goals)
        return finish(run_online(controller, process, show))
    finally:
        process.close()  # on every way out: nothing the world started outlives the run


def ros_command(args: argparse.Namespace) -> list[str]:
    """``online --ros``: the world command is the ROS bridge (hapx.ros)."""
    from hapx.ros import DEFAULT_NS, bridge_command

    return bridge_command("controller", args.ros_ns or DEFAULT_NS, args.world_timeout)


def cmd_ros_world(args: argparse.Namespace) -> int:
    """``ros-world``: the simulated world of a world file, served as a ROS node."""
    from hapx.api import translate
    from hapx.ros import DEFAULT_NS, serve
    from hapx.worlds.simulated import load_world

    facts = translate(args.domain, args.problem, args.closed_init)
    world = load_world(facts, args.world, domain=args.domain, problem=args.problem,
                       state=args.state, act_seconds=args.act_seconds)
    return serve(world, args.ros_ns or DEFAULT_NS, label=args.world)


def cmd_sweep(args: argparse.Namespace, clingo_args: list[str], limit: float | None) -> int:
    """``sweep``: ``online`` once per hidden state, on Ray (hapx.sweep, SPEC §6); the
    records on stdout as they come, the summary last."""
    from hapx.api import translate
    from hapx.sweep import (
        RESTART_EVERY,
        SweepError,
        hidden_worlds,
        parse_states,
        sampled_worlds,
        sweep,
    )
    from hapx.sweep import write_report as write_sweep_report

    states = None
    if args.states is not None:
        try:
            states = parse_states(args.states)
        except ValueError as err:
            raise UsageError(f"hapx sweep: error: {err}") from None
    if args.sample is not None and args.sample < 1:
        raise UsageError(f"hapx sweep: error: --sample {args.sample}: expected a number >= 1")
    if args.workers is not None and args.workers < 1:
        raise UsageError(f"hapx sweep: error: --workers {args.workers}: expected a number >= 1")
    if args.restart_every is not None and args.restart_every < 0:
        raise UsageError(f"hapx sweep: error: --restart-every {args.restart_every}: "
                         "expected a number >= 0")
    if not 0 < args.budget < float("inf"):
        raise UsageError(f"hapx sweep: error: --budget {args.budget}: expected seconds > 0")
    facts = translate(args.domain, args.problem, args.closed_init)
    goals = online_goals(args)
    settings = online_settings(args, clingo_args, limit)

    def warn(message: str) -> None:
        print(f"hapx sweep: {message}", file=sys.stderr)

    if args.world is not None:
        from hapx.worlds.simulated import is_pddl_world

        if not is_pddl_world(args.world):
            raise UsageError(f"hapx sweep: error: --world {args.world}: expected a CLG file "
                             "of (:hidden ...) states (.pddl)")
        worlds = hidden_worlds(args.domain, args.problem, args.world, states)
    else:
        try:
            worlds = sampled_worlds(facts, args.sample, states, warn)
        except ValueError as err:
            raise UsageError(f"hapx sweep: error: {err}") from None

    def show(record: dict) -> None:
        print(json.dumps(record), flush=True)

    try:
        summary = sweep(facts, worlds, settings, goals=goals, address=args.address,
                        output=args.output, retry_failed=args.retry_failed,
                        workers=args.workers, on_record=show, progress=sys.stderr,
                        restart_every=RESTART_EVERY if args.restart_every is None
                        else args.restart_every)
    except SweepError as err:
        print(f"hapx sweep: error: {err}", file=sys.stderr)
        return EXIT_NO_PLAN
    if args.report:
        write_sweep_report(summary, args.report, f"hapx sweep: {Path(args.problem).name}",
                           command_line())
    print(json.dumps(summary.to_json()), flush=True)
    return EXIT_OK if summary.all_goal else EXIT_NO_PLAN


def run_online(controller: Any, world: Any, show: Callable[[dict], None]) -> int:
    """Run the controller to its last event (``goal`` or ``failed``); an interrupt
    (Ctrl-C, SIGTERM) is a ``failed`` event too.  ``world``: a ProcessWorld to tell."""
    from hapx.model import events

    def terminate(signum: int, frame: object) -> None:
        raise KeyboardInterrupt

    main = threading.current_thread() is threading.main_thread()  # signals: main only
    previous = signal.signal(signal.SIGTERM, terminate) if main else None
    try:
        try:
            final = controller.run()
        except KeyboardInterrupt:
            final = events.Failed("interrupted").to_json()
            show(final)
        if world is not None:
            world.end(final["event"])
    finally:
        if main:
            signal.signal(signal.SIGTERM, previous)
    return EXIT_OK if final["event"] == "goal" else EXIT_NO_PLAN


def cmd_incremental(args: argparse.Namespace) -> int:
    from hapx.solver.encodings import encoding_files
    from hapx.solver.incremental import incremental_program

    sys.stdout.write(incremental_program(args.files or encoding_files(), incmode=True))
    return EXIT_OK


def cmd_report(args: argparse.Namespace) -> int:
    """``report``: a saved run (hapx.report.saved_run) as the report --report writes."""
    from hapx.report import saved_run
    from translator import InputError

    try:
        text = sys.stdin.read() if args.events == "-" else Path(args.events).read_text()
    except OSError as err:
        raise InputError(args.events, 1, 1, f"cannot read file: {err.strerror}") from err
    report = saved_run(text, "<stdin>" if args.events == "-" else args.events)
    save_report(report, args.output)
    return EXIT_OK


def cmd_check(args: argparse.Namespace) -> int:
    """``check``: the errors of a fact set (hapx.model.errors), or a line that there are none."""
    from hapx.model.errors import check_facts
    from translator import InputError

    try:
        text = Path(args.facts).read_text()
    except OSError as err:
        raise InputError(args.facts, 1, 1, f"cannot read file: {err.strerror}") from err
    consts: dict[str, int | str] = {}
    for item in args.const:
        name, sep, value = item.partition("=")
        if not sep or not name.isidentifier():
            raise UsageError(f"hapx check: error: --const {item}: expected NAME=VALUE")
        consts[name] = value
    check_facts(text, consts, args.facts)
    print(f"{args.facts}: no errors")
    return EXIT_OK


def cmd_encodings() -> int:
    from hapx.solver.encodings import ENCODINGS

    print(ENCODINGS)
    return EXIT_OK

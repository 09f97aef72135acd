"""`python -m grapheqa ask`: the Rust `grapheqa ask --orchestrator URL` from Python.

Prints each planner decision and walk as it happens, then the answer. Exit status 0 when the
answer is confident, 2 when the step budget ran out first, 1 when the episode failed.

`python -m grapheqa rerun EPISODE_DIR -o ep.rrd` converts an episode record to a Rerun
recording; `python -m grapheqa watch QUESTION ...` runs an episode like `ask` and logs its events
to Rerun as they arrive (a spawned viewer, `--connect` to a running one, or `-o FILE.rrd`).
"""

from __future__ import annotations

import argparse
import os
import pathlib
import sys
from collections.abc import Sequence

import grpc

from grapheqa.client import (
    Client,
    EpisodeError,
    Failed,
    Finished,
    PlannerDecided,
    TrajectoryExecuted,
)
from grapheqa.security import Security


def answer_text(choices: Sequence[str], answer: str) -> str:
    """' — <choice text>' for a letter answer."""
    letter = answer.strip()
    if len(letter) == 1 and "A" <= letter <= "Z" and ord(letter) - ord("A") < len(choices):
        return f" — {choices[ord(letter) - ord('A')]}"
    return ""


def describe_decision(d: PlannerDecided) -> str:
    if d.next_step and d.next_step[0] == "object":
        action = f"go to {d.next_step[2]} in {d.next_step[1]}"
    elif d.next_step:
        action = f"explore {d.next_step[1]}"
    else:
        action = "no further step"
    confident = " (confident)" if d.is_confident else ""
    return (
        f"step {d.step + 1:>2} in {d.agent_room_id or '?'}: answer {d.answer} at confidence "
        f"{d.confidence_level:.2f}{confident}\n         {action}"
    )


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m grapheqa")
    sub = p.add_subparsers(dest="command", required=True)
    ask = sub.add_parser("ask", help="ask a question about a simulator house")
    add_episode_args(ask)
    watch = sub.add_parser("watch", help="like ask, logging the events to Rerun as they arrive")
    add_episode_args(watch)
    add_sink_args(watch)
    rerun = sub.add_parser("rerun", help="convert an episode record directory to a Rerun .rrd")
    rerun.add_argument("episode", help="the episode's record directory (episodes/<id>)")
    add_sink_args(rerun)
    return p


def add_sink_args(p: argparse.ArgumentParser) -> None:
    sink = p.add_mutually_exclusive_group()
    sink.add_argument("-o", "--output", help="write the recording to this .rrd file")
    sink.add_argument("--connect", help="send to a running viewer (rerun+http://HOST:PORT/proxy)")


def add_episode_args(ask: argparse.ArgumentParser) -> None:
    ask.add_argument("question")
    ask.add_argument("--choices", default="", help="answer choices separated by ';'")
    ask.add_argument("--seed", type=int, default=0, help="simulator house seed")
    ask.add_argument("--answer-key", help="the correct answer letter, to report success")
    ask.add_argument("--max-steps", type=int, help="planning step budget (T_max)")
    ask.add_argument(
        "--url",
        "--orchestrator",
        dest="url",
        default=os.environ.get("GRAPHEQA_ORCHESTRATOR_URL", "http://127.0.0.1:50050"),
        help="the orchestrator (http:// or https://)",
    )
    ask.add_argument("--environment", help="address of an external EnvironmentService")
    ask.add_argument("--timeout", type=float, default=600.0, help="episode deadline, seconds")
    ask.add_argument(
        "--connect-timeout", type=float, default=10.0, help="connection deadline, seconds"
    )
    ask.add_argument("--ca", default=os.environ.get("GRAPHEQA_CA"), help="PEM CA (https)")
    ask.add_argument("--cert", help="PEM client certificate for mutual TLS (with --key)")
    ask.add_argument("--key", help="PEM private key of --cert")
    ask.add_argument("--domain", help="server name to verify instead of the URL's host")
    ask.add_argument(
        "--token-env", help="environment variable holding the bearer token (never the token)"
    )


def recording_stream(args: argparse.Namespace, recording_id: str | None) -> object:
    """The Rerun stream the sink flags ask for: a file, a running viewer, or a spawned one."""
    from grapheqa import rerun_record  # noqa: PLC0415 — rerun-sdk is an optional extra

    rr = rerun_record._rerun()
    rec = rr.RecordingStream("grapheqa", recording_id=recording_id)
    if args.output:
        rec.save(args.output)
    elif args.connect:
        rec.connect_grpc(args.connect)
    else:
        rec.spawn()
    return rec


def rerun_main(args: argparse.Namespace) -> int:
    from grapheqa import rerun_record  # noqa: PLC0415

    try:
        rec = recording_stream(args, pathlib.Path(args.episode).name)
        logged = rerun_record.record_episode(args.episode, rec)
        rec.flush()
    except (ImportError, rerun_record.RecordError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    where = args.output or args.connect or "the viewer"
    print(f"{args.episode}: {logged['steps']} planning steps, {logged['frames']} frames, "
          f"{logged['images']} images -> {where}")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    args = parser().parse_args(argv)
    if args.command == "rerun":
        return rerun_main(args)
    rec = None
    if args.command == "watch":
        try:
            rec = recording_stream(args, None)
        except ImportError as e:
            print(f"error: {e}", file=sys.stderr)
            return 1
    choices = [c for c in args.choices.split(";") if c] if args.choices else []
    token = None
    if args.token_env:
        token = os.environ.get(args.token_env)
        if not token:
            print(f"error: --token-env {args.token_env}: the variable is unset", file=sys.stderr)
            return 1
    try:
        security = Security(ca=args.ca, cert=args.cert, key=args.key, domain=args.domain)
        client = Client(
            args.url,
            timeout=args.timeout,
            tls=security,
            token=token,
            connect_timeout=args.connect_timeout,
        )
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    result = None
    with client:
        try:
            events = client.episodes(
                args.question,
                choices,
                args.seed,
                args.answer_key,
                args.max_steps,
                environment=args.environment,
            )
            if rec is not None:
                from grapheqa.rerun_record import logged_as_they_arrive  # noqa: PLC0415

                events = logged_as_they_arrive(events, rec)
            for event in events:
                if isinstance(event, PlannerDecided):
                    print(describe_decision(event), flush=True)
                elif isinstance(event, TrajectoryExecuted):
                    print(
                        f"         walked {event.length_m:.1f} m to {event.target_id} "
                        f"({event.frames} frames)",
                        flush=True,
                    )
                elif isinstance(event, Failed):
                    raise EpisodeError.of(event, [])
                elif isinstance(event, Finished):
                    result = event.result
        except EpisodeError as e:
            print(f"error: {e}", file=sys.stderr)
            return 1
        except ConnectionError as e:
            print(f"error: {e}", file=sys.stderr)
            return 1
        except grpc.RpcError as e:
            print(f"error: the orchestrator at {args.url}: {e.code().name}: {e.details()}",
                  file=sys.stderr)
            return 1
    if rec is not None:
        rec.flush()
    if result is None:
        print("error: the orchestrator ended the stream without a result", file=sys.stderr)
        return 1
    state = "confident" if result.confident else "not confident: step budget reached"
    print(
        f"answer: {result.answer}{answer_text(choices, result.answer)} ({state}) after "
        f"{result.planning_steps} planning steps, {result.trajectory_length_m:.1f} m"
    )
    if result.success is not None:
        print(f"correct: {'yes' if result.success else 'no'}")
    return 0 if result.confident else 2


if __name__ == "__main__":
    sys.exit(main())

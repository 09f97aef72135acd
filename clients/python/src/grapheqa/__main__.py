"""`python -m grapheqa ask`: the Rust `grapheqa ask --orchestrator URL` from Python.

Prints each planner decision and walk as it happens, then the answer. Exit status 0 when the
answer is confident, 2 when the step budget ran out first, 1 when the episode failed.
"""

from __future__ import annotations

import argparse
import os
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
    return p


def main(argv: Sequence[str] | None = None) -> int:
    args = parser().parse_args(argv)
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
            for event in client.episodes(
                args.question,
                choices,
                args.seed,
                args.answer_key,
                args.max_steps,
                environment=args.environment,
            ):
                if isinstance(event, PlannerDecided):
                    print(describe_decision(event), flush=True)
                elif isinstance(event, TrajectoryExecuted):
                    print(
                        f"         walked {event.length_m:.1f} m to {event.target_id} "
                        f"({event.frames} frames)",
                        flush=True,
                    )
                elif isinstance(event, Failed):
                    raise EpisodeError(
                        f"the episode failed in {event.stage}: {event.message}", [], event
                    )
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

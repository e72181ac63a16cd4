"""``semmem run`` and ``semmem shell``: instructions executed in one cell, with the
operator's questions asked on the terminal, read from a file or a pipe, or not at all."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

import click

from semmem.cli.conventions import epilog, progress_bar, stdin_is_piped
from semmem.cli.options import memory_options, memory_options_from


@click.command(epilog=epilog(
    'semmem run "YuMi, pick the screw!"',
    'semmem run "pick the green nut and put it in the box" --no-sim --json --explain',
    'echo "sprocket is a part" | semmem run "pick the new object" '
    "--scene tests/data/scenes/experiment3.yaml --no-sim"))
@click.argument("instructions", nargs=-1, required=True)
@click.option("--scene", type=click.Path(dir_okay=False, allow_dash=True),
              help="Scene file (YAML/JSON; '-': standard input) to load first; resets the "
                   "simulated cell.")
@memory_options
@click.option("--no-sim", is_flag=True, help="Plan on the knowledge graph only; execute nothing.")
@click.option("--yes", is_flag=True, help="Accept the first proposal of every question.")
@click.option("--no-input", is_flag=True,
              help="Ask nothing (and read no piped answers); stop where an answer is needed.")
@click.option("--answers", type=click.Path(dir_okay=False, allow_dash=True),
              help="Answers to the questions, in order, one per line ('-': standard input). "
                   "Without it, piped standard input is read the same way.")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object per instruction.")
@click.option("--explain", is_flag=True, help="Say how each decision was made.")
@click.option("--seed", type=int, default=0, show_default=True, help="Simulator seed.")
@click.option("--gui", is_flag=True, help="Show the simulated cell (needs a display).")
@click.option("--snapshot", type=click.Path(file_okay=False, path_type=Path),
              help="Keep before/after PNG images of every run's cell in this folder.")
@click.option("--ground-truth", is_flag=True,
              help="Observe the cell through the simulator's object states, not perception.")
def run(instructions: tuple[str, ...], scene: str | None, no_sim: bool, yes: bool,
        no_input: bool, answers: str | None, as_json: bool, explain: bool, seed: int,
        gui: bool, snapshot: Path | None, ground_truth: bool, **kw: Any) -> None:
    """Run INSTRUCTIONS in order, in one cell, each on the scene the previous one left.

    Instructions after one that does not end done are not run; they are reported with
    status skipped.
    """
    from semmem.cli.scene import read_scene_arg
    from semmem.runner import RunOptions, run_instructions

    scene_spec = read_scene_arg(scene) if scene is not None else None
    if answers is not None:
        answers_from: Path | str | None = answers if answers == "-" else Path(answers)
    elif not (yes or no_input) and scene != "-" and stdin_is_piped():
        answers_from = "-"  # piped answers: echo "sprocket is a part" | semmem run …
    else:
        answers_from = None
    options = memory_options_from(kw)
    results = run_instructions(RunOptions(
        memory=options, instructions=list(instructions), scene=scene_spec,
        simulate=not no_sim,
        yes=yes, no_input=no_input, answers=answers_from, seed=seed, gui=gui,
        snapshot_dir=snapshot, ground_truth=ground_truth,
        terminal=None if (as_json or yes or no_input or answers_from) else _terminal(),
        progress=progress_bar("building the perception template database (first run only)"),
    ))
    for result in results:
        if as_json:
            click.echo(json.dumps(result.to_json(explain=True)))
        else:
            click.echo(describe_result(result, explain))
    sys.exit(max((r.exit_code for r in results), default=0))


def _terminal() -> Any:
    from semmem.dialogue.channels import Terminal

    if stdin_is_piped():
        return None
    return Terminal(prompt=lambda text: click.prompt(text, default="", show_default=False),
                    echo=click.echo)


def describe_result(result: Any, explain: bool) -> str:
    """A run's result as text for the terminal."""
    lines = [f"{result.instruction}: {result.status}"]
    if result.corrected:
        lines.append("  read " + ", ".join(f"'{w}' as '{r}'" for w, r in result.corrected.items())
                     + " (spelling, abbreviations)")
    for s in result.steps:
        step = s.step
        where = f" -> {step.relation} {step.destination.name}" if step.destination else ""
        run_state = ("executed, " + ("success" if s.success else f"failed ({s.cause})")
                     if s.executed else "planned, not executed")
        lines.append(f"  {step.action} {step.target.name}{where} by {step.actor} "
                     f"[{step.action_individual}, skill {step.skill}]: {run_state}")
    if result.question is not None:
        lines.append(f"  {result.question.text}")
        for p in result.question.proposals:
            lines.append(f"    - {p.answer}: {p.reason}")
    if result.message:
        lines.append(f"  {result.message}")
    for fact in result.learned:
        lines.append(f"  learned: {fact}")
    if explain:
        lines.extend(f"  because: {e}" for e in result.explanation)
    return "\n".join(lines)


@click.command(epilog=epilog("semmem shell", "printf 'pick the new object\\nsprocket is a "
                             "part\\n' | semmem shell --no-sim"))
@memory_options
@click.option("--no-sim", is_flag=True, help="Plan only; execute nothing.")
@click.option("--seed", type=int, default=0, show_default=True)
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object per instruction.")
def shell(no_sim: bool, seed: int, as_json: bool, **kw: Any) -> None:
    """Type instructions one after another; questions are asked as they come.

    With piped standard input, each line is an instruction, and the line after a question is
    its answer. Exits 1 (2 for bad input) when any instruction did not end done.
    """
    from semmem.dialogue.channels import Lines
    from semmem.runner import InteractiveRunner

    piped = stdin_is_piped()
    lines = (Lines(sys.stdin, echo=None if as_json else click.echo)
             if piped else None)
    runner = InteractiveRunner(
        memory_options_from(kw), simulate=not no_sim, seed=seed,
        terminal=None if piped else _terminal(), dialogue=lines,
        progress=progress_bar("building the perception template database (first run only)"))
    worst = 0
    if not piped and not as_json:
        click.echo("semmem shell — type an instruction, or 'quit'.")
    try:
        while True:
            text = _next_instruction(lines)
            if text is None or text.strip().lower() in ("quit", "exit", "bye"):
                break
            if not text.strip():
                continue
            result = runner.run(text)
            worst = max(worst, result.exit_code)
            click.echo(json.dumps(result.to_json()) if as_json
                       else describe_result(result, explain=False))
    finally:
        runner.close()
    sys.exit(worst)


def _next_instruction(lines: Any) -> str | None:
    if lines is not None:
        line: str | None = lines.next_line()
        return line
    try:
        return str(click.prompt("semmem", prompt_suffix="> "))
    except EOFError:
        return None

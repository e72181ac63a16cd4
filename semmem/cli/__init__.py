"""The ``semmem`` command: a semantic memory for industrial robots.

Each subcommand is a thin shell over the library (``semmem.session``, ``semmem.memory``,
``semmem.export`` …) and lives in a module of this package; errors of the one hierarchy
``SemmemError`` are mapped to exit statuses in one place, ``SemmemGroup`` (2: bad usage or bad
input; 1: a valid run that did not succeed; 130: interrupted). Conventions shared by every
command (``-`` for standard input, ``--quiet``/``--verbose``, help epilogs, progress) are in
``semmem.cli.conventions``; they are documented in docs/cli.md.
"""

from __future__ import annotations

import click

from semmem import __version__
from semmem.cli.check import check
from semmem.cli.conventions import EXIT_STATUSES, configure_logging, verbosity_options
from semmem.cli.errors import SemmemGroup
from semmem.cli.export import export, show
from semmem.cli.history import forget, history
from semmem.cli.parse import parse_cmd
from semmem.cli.perception import perceive, perception
from semmem.cli.run import run, shell
from semmem.cli.scene import scene, validate
from semmem.cli.serve import serve
from semmem.cli.teach import teach
from semmem.cli.watch import watch


@click.group(cls=SemmemGroup, context_settings={"help_option_names": ["-h", "--help"]},
             epilog=f"\b\nExamples:\n  semmem run \"YuMi, pick the green nut!\"\n"
                    f"  semmem parse --json \"pick the big clip\"\n\n{EXIT_STATUSES}\n\n"
                    "Shell completion: eval \"$(_SEMMEM_COMPLETE=bash_source semmem)\" "
                    "(zsh_source, fish_source for zsh and fish). Documentation: docs/cli.md.")
@click.version_option(__version__, prog_name="semmem")
@verbosity_options
def main() -> None:
    """A semantic memory for industrial robots: understand "YuMi, pick the green nut!" in the
    context of what the robot sees and knows, and learn what it does not know."""
    ctx = click.get_current_context()
    if "semmem.verbosity" not in ctx.meta:
        configure_logging(0)


for _command in (run, shell, parse_cmd, scene, validate, export, show, teach, perceive,
                 perception, history, forget, watch, check, serve):
    main.add_command(_command)

__all__ = ["main"]

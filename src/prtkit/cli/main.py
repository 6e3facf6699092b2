"""Entry point of the `prtkit` command.

Every area registers its commands in a module of its own (cli/<area>_cmd.py exposing `COMMANDS`, a list of
click commands or groups). User mistakes (PrtkitError / ValueError from our code, click usage errors) end with a
one-line message on stderr and exit code 2; no traceback.
"""

from __future__ import annotations

import importlib
import sys

import click

from .. import __version__
from ..errors import PrtkitError

#: Modules whose COMMANDS are added to the top-level group, in help order.
COMMAND_MODULES = ("demo_cmd", "sh_cmd", "bake_cmd", "render_cmd", "compress_cmd", "view_cmd", "volume_cmd")


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="prtkit")
def cli() -> None:
    """prtkit: bake, compress and relight precomputed radiance transfer."""


for _name in COMMAND_MODULES:
    _mod = importlib.import_module(f"{__package__}.{_name}")
    for _cmd in _mod.COMMANDS:
        cli.add_command(_cmd)


def main(argv: list[str] | None = None) -> int:
    """Run the CLI; returns the exit code (0 ok, 2 bad input, 1 unexpected failure)."""
    try:
        cli.main(args=argv, prog_name="prtkit", standalone_mode=False)
    except click.exceptions.Abort:
        click.echo("prtkit: aborted", err=True)
        return 130
    except click.exceptions.ClickException as e:  # usage errors: bad option, missing argument, bad value
        click.echo(f"prtkit: error: {e.format_message()}", err=True)
        return 2
    except (PrtkitError, ValueError, FileNotFoundError, IsADirectoryError, PermissionError) as e:
        msg = str(e) if not isinstance(e, OSError) else f"{e.filename}: {e.strerror}"
        click.echo(f"prtkit: error: {msg}", err=True)
        return 2
    except KeyboardInterrupt:
        click.echo("prtkit: interrupted", err=True)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())

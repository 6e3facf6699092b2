"""Entry point of the `prtkit` command.

Every area registers its commands in a module of its own (cli/<area>_cmd.py exposing `COMMANDS`, a list of
click commands or groups). User mistakes (PrtkitError / ValueError from our code, click usage errors) end with a
one-line message on stderr and exit code 2; no traceback. Ctrl-C and SIGTERM stop the work (the thread pool
cancels what is queued; atomic writes remove their temporary files) and exit with 130. Any other exception is a
bug: one line and "please report" with exit code 1, or the full traceback when PRTKIT_DEBUG=1.
"""

from __future__ import annotations

import contextlib
import importlib
import os
import signal
import sys
import threading

import click

from .. import __version__
from ..errors import PrtkitError

#: Modules whose COMMANDS are added to the top-level group, in help order.
COMMAND_MODULES = ("demo_cmd", "sh_cmd", "bake_cmd", "render_cmd", "compress_cmd", "ldprt_cmd", "volume_cmd",
                   "lights_cmd", "params_cmd", "view_cmd")


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="prtkit")
def cli() -> None:
    """prtkit: bake, compress and relight precomputed radiance transfer."""


for _name in COMMAND_MODULES:
    _mod = importlib.import_module(f"{__package__}.{_name}")
    for _cmd in _mod.COMMANDS:
        cli.add_command(_cmd)


def _one_line(text: str) -> str:
    return " ".join(str(text).split())


def _raise_interrupt(signum, frame):
    raise KeyboardInterrupt(signal.Signals(signum).name)


@contextlib.contextmanager
def _sigterm_as_interrupt():
    """SIGTERM raises KeyboardInterrupt in the main thread (as SIGINT does), so cleanup runs the same way."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGTERM, _raise_interrupt)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def _interrupted(argv) -> int:
    """Exit code 130; as the `prtkit` command (argv None), exit at once: temporary files are already removed
    (during the unwinding), and worker threads still inside a ray-casting call need not be joined."""
    if argv is None and threading.active_count() > 1:
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(130)
    return 130


def main(argv: list[str] | None = None) -> int:
    """Run the CLI; returns the exit code (0 ok, 2 bad input, 1 unexpected failure, 130 interrupted)."""
    debug = os.environ.get("PRTKIT_DEBUG", "") not in ("", "0")
    try:
        with _sigterm_as_interrupt():
            cli.main(args=argv, prog_name="prtkit", standalone_mode=False)
    except click.exceptions.Abort:  # click's name for a KeyboardInterrupt inside a command
        click.echo("prtkit: interrupted", err=True)
        return _interrupted(argv)
    except click.exceptions.ClickException as e:  # usage errors: bad option, missing argument, bad value
        click.echo(f"prtkit: error: {_one_line(e.format_message())}", err=True)
        return 2
    except (PrtkitError, ValueError, FileNotFoundError, IsADirectoryError, NotADirectoryError, PermissionError,
            RecursionError, MemoryError) as e:
        if debug and not isinstance(e, PrtkitError):
            raise
        if isinstance(e, OSError):
            msg = f"{e.filename}: {e.strerror}"
        elif isinstance(e, RecursionError):
            msg = f"input nested too deeply ({e})"
        elif isinstance(e, MemoryError):
            msg = "out of memory (set PRTKIT_MAX_MEMORY lower to be refused earlier)"
        else:
            msg = str(e)
        click.echo(f"prtkit: error: {_one_line(msg)}", err=True)
        return 2
    except KeyboardInterrupt:
        click.echo("prtkit: interrupted", err=True)
        return _interrupted(argv)
    except Exception as e:  # a bug: one line, unless debugging
        if debug:
            raise
        click.echo(f"prtkit: internal error: {type(e).__name__}: {_one_line(e)} (a bug: please report "
                   "it with the command line; PRTKIT_DEBUG=1 shows the traceback)", err=True)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

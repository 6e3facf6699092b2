"""`--window`: the ringing window of every command that turns a probe into lighting (docs/lighting.md,
"Windowing for relighting")."""

from __future__ import annotations

import click

__all__ = ["window_option"]


def _check_window(ctx, param, value):
    from ..lighting.relighting import parse_window

    try:
        parse_window(value)
    except Exception as e:  # noqa: BLE001 (PrtkitError: shown as click's one-line usage error)
        raise click.BadParameter(str(e).split(": ", 1)[-1], param_hint="--window") from None
    return value


#: --window of every command that turns a probe into lighting (render, view, export, demo).
window_option = click.option(
    "--window", default="auto", show_default=True, callback=_check_window, metavar="auto|none|hanning:W|lanczos:W",
    help="Ringing window for probes (prtkit.lighting.relighting): auto = the gentlest Hanning window under "
         "which no relit sample of the bake goes negative; none = the raw projection.")

"""The `prtkit` command line (docs/cli.md)."""

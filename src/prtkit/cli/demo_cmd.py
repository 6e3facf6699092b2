"""CLI commands of this area (placeholder until the area lands)."""

COMMANDS: list = []

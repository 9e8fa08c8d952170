"""Closed-loop CNS programs that use observations (registered by name for scenario files)."""

from __future__ import annotations

CLOSED_LOOP: dict[str, type] = {}

"""Placeholder: filled by the chapter that owns it."""

__all__: list[str] = []

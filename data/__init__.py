"""The data files of this folder as the package ``cdpr.data``, so the wheel ships them (see pyproject.toml)."""

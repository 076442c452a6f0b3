"""The project's scripts as modules: the demo, the benchmarks and the sweep checks
(`python -m tora.tools.<name>`, or the console scripts python/pyproject.toml declares)."""

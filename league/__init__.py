"""League: match config, the match loop, the `legged` CLI."""

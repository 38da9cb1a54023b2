"""Built-in scenarios, shipped as TOML files beside this module."""

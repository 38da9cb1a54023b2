"""The `twin` command's exit codes, in one place (docs/getting-started.md's table says the same)."""

OK = 0
STOPPED = 1  # a run stopped early (outputs kept), or an output write failed
BAD_INPUT = 2  # checked before any work; nothing ran
STRICT = 3  # --strict and a solve failed
INTERNAL = 4  # a bug: one line, the traceback in a file
INTERRUPTED = 130  # Ctrl-C before anything ran
